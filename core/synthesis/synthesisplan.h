#pragma once
// What the synthesizer does to one column, frame by frame (docs/rules.md sections 5 and 7):
// copy the source where the edited score keeps the source's symbol, follow the template where a
// symbol was changed or inserted, hold the last direction reached in a gap, and blend across
// each boundary between those. Built from the edited score and the source's notation.

#include "notation/score.h"
#include "notation/supportspans.h"

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

namespace kg::core {

class ConversionTemplate;
struct NotationSettings;

// Whether `d` (performer frame, unit) lies in the sector of `value` with more than `margin`
// degrees to each of its boundaries, so that hysteresis cannot keep an earlier label there.
bool wellInside(const glm::dvec3& d, const SymbolValue& value, const NotationSettings& settings,
                double margin);

// `d` (performer frame, unit) moved toward the template direction of `value` just far enough to
// sit well inside its sector, hysteresis and 2 degrees from its boundaries (a direction on a
// boundary would let hysteresis keep whatever label came before); `d` without a template.
glm::dvec3 intoSector(const glm::dvec3& d, const ColumnKey& key, const SymbolValue& value,
                      const ConversionTemplate& conversion, const NotationSettings& settings);
// `d` moved toward the template direction of `value`, a `steps`-th of the way at a time, until
// it lies `margin` degrees inside the sector (a negative margin: at most that far outside, where
// hysteresis keeps the label once it is read); the template direction if no step does.
glm::dvec3 intoSectorBy(const glm::dvec3& d, const ColumnKey& key, const SymbolValue& value,
                        const ConversionTemplate& conversion, const NotationSettings& settings,
                        double margin, int steps);

// A stretch of frames [first, end) of one column that is treated one way.
struct PlanPiece {
    enum class Kind { Source, Target, Hold } kind = Kind::Source;
    std::int64_t first = 0;
    std::int64_t end = 0;
    SymbolValue value;    // Target: the symbol's value; Hold: the value held
    glm::dmat3 turn{1.0}; // Target: turns the source's own movement into the new sector
    glm::dvec3 direction{0, 0,
                         1}; // Target: template direction; Hold: the held one (performer frame)
    // The blend into this piece from the one before: frames [blendFirst, blendEnd) around
    // `first` (empty when none). `viaCentre`: by way of `centre`, the centre of the source label
    // the blend lands on (into a Source piece only).
    std::int64_t blendFirst = 0;
    std::int64_t blendEnd = 0;
    bool viaCentre = false;
    glm::dvec3 centre{0, 0, 1};
    double blendMiddle = 0.5; // where in the blend (0..1) it is half way
    int blendSharpness = 1;   // how many times the smoothstep is applied (see blendShare)

    friend bool operator==(const PlanPiece&, const PlanPiece&) = default;
};

// The per-frame inputs of a column: its source directions in the performer frame (unit vectors).
struct ColumnSource {
    ColumnKey key;
    std::vector<glm::dvec3> performerDirection; // per frame
    std::vector<SymbolValue> label;             // per frame: the source's label (with hysteresis)
    // Per frame, for a leg's gesture column: whether the source's leg supports there (its
    // notation's support column or a sign across both); empty for other columns.
    std::vector<char> legStands;
    // The source's own largest change of angular velocity from one frame to the next (second
    // difference of the direction): a blend whose ends stay below it moves off as gently as the
    // capture itself does.
    double largestChange = 0;
};

struct ColumnPlan {
    std::vector<PlanPiece> pieces; // cover every frame, in order
    std::int64_t reach = 0;        // how far a blend may reach from its boundary, at most
    const ConversionTemplate* conversion = nullptr;

    // The direction wanted at `frame` in the performer frame, or nullopt where the source is
    // copied. `source` gives the source's directions.
    std::optional<glm::dvec3> wanted(std::int64_t frame, const ColumnSource& source) const;
    // What `piece` alone wants at `frame` (a Source piece: the source's direction).
    glm::dvec3 pieceDirection(const PlanPiece& piece, std::int64_t frame,
                              const ColumnSource& source) const;
    // The direction inside the blend into pieces[after], at `frame`.
    glm::dvec3 blendDirection(std::size_t after, std::int64_t frame,
                              const ColumnSource& source) const;
    // Frames [first, end) where wanted() may give a direction (the pieces that are not Source
    // and the blends around them); empty when none.
    std::vector<std::pair<std::int64_t, std::int64_t>> touchedRanges() const;
};

class BlendMemo;

// The plan of one column. `sourceSymbols` are the source notation's symbols of that column,
// `edited` the edited score's (or null when the column is absent from it: then all Source).
// `memo`, when given, keeps the blends chosen and gives back those whose surroundings are as
// they were (the plan is the same either way, only faster). `supported`: for a leg's gesture
// column, the ticks at which that leg supports in the edited score (its gaps there copy the
// source instead of holding).
ColumnPlan planColumn(const ColumnSource& source, const std::vector<Symbol>& sourceSymbols,
                      const ScoreColumn* edited, const Score& sourceNotation,
                      const ConversionTemplate& conversion, BlendMemo* memo = nullptr,
                      const std::vector<TickSpan>& supported = {});

// The frames [first, end) where two plans of the same column may want different directions
// (nullopt when they want the same everywhere): the touched ranges one of them has and the
// other has not, or has over other pieces.
std::optional<std::pair<std::int64_t, std::int64_t>> framesThatDiffer(const ColumnPlan& a,
                                                                      const ColumnPlan& b);

} // namespace kg::core
