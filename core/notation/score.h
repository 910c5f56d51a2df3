#pragma once
// The score (LND, docs/rules.md section 6): where the motion came from, the mapping and the
// settings it was notated with, the facing per frame, and per column the symbols in time order.
// A passive model: the editor's document wraps it; edits go through applyEdit (scoreedit.h).

#include "notation/columns.h"
#include "notation/jointmapping.h"
#include "notation/settings.h"
#include "notation/symbolvalue.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace kg::core {

// Frames [first, end) of the source motion.
struct FrameRange {
    std::int64_t first = 0;
    std::int64_t end = 0;
    friend bool operator==(const FrameRange&, const FrameRange&) = default;
};

struct Symbol {
    std::uint64_t id = 0;      // stable within the score, never reused
    std::int64_t start = 0;    // ticks from the start of the motion
    std::int64_t duration = 0; // ticks, above zero
    SymbolValue value;
    std::optional<FrameRange> source; // the frames it was notated from; none when inserted
    std::int64_t end() const { return start + duration; }
    friend bool operator==(const Symbol&, const Symbol&) = default;
};

struct ScoreColumn {
    ColumnKey key;
    std::vector<Symbol> symbols; // sorted by start, never overlapping
    friend bool operator==(const ScoreColumn&, const ScoreColumn&) = default;
};

struct SourceMotion {
    std::string path; // as given when notating
    std::string hash; // "fnv1a64:<16 hex digits>" of the file's bytes
    std::int64_t frames = 0;
    std::string frameTimeText; // as in the file
    double frameTime = 0.0;
    friend bool operator==(const SourceMotion&, const SourceMotion&) = default;
};

// The dance's music (docs/music.md): its file and how it lines up with the motion. Music time
// is motion time plus `offset`.
struct MusicTrack {
    std::string path;               // as given when it was loaded
    std::string hash;               // "fnv1a64:<16 hex digits>" of the file's bytes
    double offset = 0.0;            // seconds: the music's time at the motion's frame 0
    std::vector<double> beats;      // seconds of music time, rising: the beats found (or edited)
    std::optional<double> downbeat; // seconds of music time: the first bar's first beat
    friend bool operator==(const MusicTrack&, const MusicTrack&) = default;
};

struct Score {
    SourceMotion source;
    JointMapping mapping;
    NotationSettings settings;
    std::string conversionTemplate = "default"; // the template synthesis uses (issue 4)
    std::string title; // printed in the title block (docs/printing.md); empty: the file's name
    std::optional<MusicTrack> music;  // none: the dance has no music recorded
    std::vector<std::uint8_t> facing; // per frame: k, facing k*45 degrees left of the room's front
    std::vector<ScoreColumn> columns; // the mapped columns, in staff order
    std::uint64_t nextId = 1;
    friend bool operator==(const Score&, const Score&) = default;

    // The tick where the motion ends (that of frame `frames`).
    std::int64_t endTick() const { return frameTick(source.frames, settings); }
    ScoreColumn* column(const ColumnKey& key);
    const ScoreColumn* column(const ColumnKey& key) const;
    std::size_t symbolCount() const;
};

// Whether two symbols say the same (start, duration and value), wherever they came from: a
// symbol of an edited score that says what the source notation's does is unchanged.
inline bool sameWriting(const Symbol& a, const Symbol& b) {
    return a.start == b.start && a.duration == b.duration && a.value == b.value;
}

// The symbol of `column` covering `tick` (start <= tick < end); null where there is none.
const Symbol* symbolAt(const ScoreColumn& column, std::int64_t tick);
const Symbol* findSymbol(const ScoreColumn& column, std::uint64_t id);
// The symbols of `column` over ticks [from, to), found by halving (a column's symbols are in time
// order and do not overlap, so their ends are in order too; a score may be long).
std::span<const Symbol> symbolsOver(const ScoreColumn& column, std::int64_t from, std::int64_t to);

// `notated` (an edited motion notated afresh) with each symbol that equals one of `source`'s in
// the same column (start, duration and value) taken from `source`, its id and frames with it;
// the others get new ids after the source's and no source frames, as inserted ones. What tells
// the edits from the source again (docs/music.md, "Editing the tempo map").
Score withSourceSymbols(Score notated, const Score& source);

} // namespace kg::core
