#pragma once
// What the synthesis tests share: a real file notated with its suggested mapping and a
// synthesizer over it, the edited score as it must notate back, and every node's position.

#include "supportticks.h"

#include "bvh/bvhreader.h"
#include "bvh/skeleton.h"
#include "kinematics/forwardkinematics.h"
#include "mapping/mappingsuggest.h"
#include "notate/notator.h"
#include "notation/scoreedit.h"
#include "synthesis/synthesizer.h"

#include <cstring>
#include <functional>
#include <glm/vec3.hpp>
#include <memory>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace kg::test {
using namespace kg::core;

struct Fixture {
    Clip clip;
    Skeleton skeleton;
    JointMapping mapping;
    Score notation;
    std::vector<ColumnTrace> traces; // the source's per-frame directions and labels, per column
    std::unique_ptr<Synthesizer> synthesizer;

    // `adjust` changes the first notation's settings (a tempo map, say) from the clip's defaults.
    explicit Fixture(const std::string& path,
                     const std::function<void(NotationSettings&, const Clip&)>& adjust = {}) {
        clip = readBvhFile(path).value();
        skeleton = compileSkeleton(clip).value();
        mapping = suggestMapping(clip).mapping;
        NotationSettings first = NotationSettings::defaultsFor(clip.frameTime);
        if (adjust)
            adjust(first, clip);
        notation = notateWith(clip, first);
        FrameLabeller labeller =
            FrameLabeller::create(clip, skeleton, mapping, notation.settings, true).value();
        if (labeller.run({}).ok())
            traces = std::move(labeller.traces());
        synthesizer =
            Synthesizer::create({&clip, &skeleton, &notation, &ConversionTemplate::standard()})
                .value();
    }
    // The source's label of `key` in every frame; nullptr for a column not mapped.
    const std::vector<SymbolValue>* labels(const ColumnKey& key) const {
        for (const ColumnTrace& t : traces)
            if (t.column == key)
                return &t.label;
        return nullptr;
    }
    // With the settings the score keeps (the floor measured on the source among them), as the
    // editor notates an edited motion back.
    Score notate(const Clip& c) const { return notateWith(c, notation.settings); }
    Score notateWith(const Clip& c, const NotationSettings& settings) const {
        const Skeleton sk = compileSkeleton(c).value();
        NotatorJob job{&c, &sk, &mapping, settings, {}, {}};
        return job.run().value();
    }
};

using Expected = std::vector<std::tuple<std::int64_t, std::int64_t, SymbolValue>>;

// `line` less the ticks of `cut` (a leg's gesture columns are empty while it supports).
inline Expected without(const Expected& line,
                        const std::vector<std::pair<std::int64_t, std::int64_t>>& cut) {
    std::vector<char> covered;
    const std::int64_t end = line.empty() ? 0 : std::get<1>(line.back());
    covered.assign(static_cast<std::size_t>(end), 0);
    for (auto [a, b] : cut)
        for (std::int64_t t = a; t < b && t < end; ++t)
            covered[static_cast<std::size_t>(t)] = 1;
    Expected out;
    for (const auto& [a, b, v] : line)
        for (std::int64_t t = a; t < b; ++t) {
            if (covered[static_cast<std::size_t>(t)])
                continue;
            if (!out.empty() && std::get<1>(out.back()) == t && t != a)
                std::get<1>(out.back()) = t + 1;
            else
                out.push_back({t, t + 1, v});
        }
    return out;
}

// `line` where a gap of a leg's `column` follows a stretch on which the leg supports: from the
// stretch's end to the column's next symbol the leg stays as it stood, with the label the
// source's frame before the stretch's end has (`labels`, per frame).
inline Expected standingAfterSupports(const Expected& line, const Score& edited,
                                      const ScoreColumn& column,
                                      const std::vector<SymbolValue>& labels) {
    std::vector<SymbolValue> ticks;
    for (const auto& [a, b, v] : line)
        ticks.resize(static_cast<std::size_t>(b), v);
    const auto end = static_cast<std::int64_t>(ticks.size());
    const auto spans = kg::test::supportTicks(edited, column.key.side);
    std::vector<char> supported(ticks.size(), 0);
    for (const auto& [first, last] : spans)
        for (std::int64_t t = std::max<std::int64_t>(first, 0); t < std::min(last, end); ++t)
            supported[static_cast<std::size_t>(t)] = 1;
    for (const auto& [first, last] : spans) {
        // Only where the leg is freed (the stretch's end is no other support's), in a gap.
        if (last <= 0 || last >= end || supported[static_cast<std::size_t>(last)] ||
            symbolAt(column, last))
            continue;
        const std::int64_t frame = firstFrameAt(last, edited.settings) - 1;
        if (frame < 0 || frame >= static_cast<std::int64_t>(labels.size()))
            continue;
        for (std::int64_t t = last;
             t < end && !supported[static_cast<std::size_t>(t)] && !symbolAt(column, t); ++t)
            ticks[static_cast<std::size_t>(t)] = labels[static_cast<std::size_t>(frame)];
    }
    Expected out;
    for (std::int64_t t = 0; t < end; ++t)
        if (!out.empty() && std::get<2>(out.back()) == ticks[static_cast<std::size_t>(t)])
            std::get<1>(out.back()) = t + 1;
        else
            out.push_back({t, t + 1, ticks[static_cast<std::size_t>(t)]});
    return out;
}

// `symbols` with every `place/middle` replaced by the source's symbols over its ticks: a gesture
// written place/middle keeps the source's direction (conventions.md section 8), so the capture's
// labels come back there.
inline std::vector<Symbol> sourceForPlaceMiddle(const std::vector<Symbol>& symbols,
                                                const ScoreColumn& source) {
    const SymbolValue placeMiddle{Direction::Place, Level::Middle};
    std::vector<Symbol> out;
    for (const Symbol& s : symbols) {
        if (s.value != placeMiddle) {
            out.push_back(s);
            continue;
        }
        for (const Symbol& from : source.symbols) {
            const std::int64_t a = std::max(s.start, from.start), b = std::min(s.end(), from.end());
            if (a < b)
                out.push_back(Symbol{0, a, b - a, from.value, std::nullopt});
        }
    }
    return out;
}

// The edited score as it must notate back: a gap reads as the symbol before it held longer, but
// a gap of a leg's column right after the leg supported as the leg stood (with `labels`, the
// source's label of the column in every frame); a gap at the very start holds
// the starting position (the source's first symbol); a supporting leg's gesture columns stay
// empty; place/middle as the source's symbols there; support columns as they are.
inline Expected expectedSymbols(const Score& edited, const ScoreColumn& column,
                                const ScoreColumn& source, std::int64_t end,
                                const std::vector<SymbolValue>* labels = nullptr) {
    Expected out;
    if (column.key.part == BodyPart::Support) {
        for (const Symbol& s : column.symbols)
            out.push_back({s.start, s.end(), s.value});
        return out;
    }
    const SymbolValue first = source.symbols.empty() ? SymbolValue{} : source.symbols.front().value;
    auto append = [&](std::int64_t a, std::int64_t b, const SymbolValue& v) {
        if (!out.empty() && std::get<2>(out.back()) == v)
            std::get<1>(out.back()) = b;
        else
            out.push_back({a, b, v});
    };
    std::int64_t cursor = 0;
    for (const Symbol& s : sourceForPlaceMiddle(column.symbols, source)) {
        if (s.start > cursor) {
            if (out.empty())
                append(0, s.start, first);
            else
                std::get<1>(out.back()) = s.start;
        }
        append(s.start, s.end(), s.value);
        cursor = s.end();
    }
    if (out.empty())
        append(0, end, first);
    std::get<1>(out.back()) = end;
    const bool leg = column.key.part == BodyPart::Thigh || column.key.part == BodyPart::LowerLeg ||
                     column.key.part == BodyPart::Foot;
    if (leg && labels)
        out = standingAfterSupports(out, edited, column, *labels);
    return leg ? without(out, kg::test::supportTicks(edited, column.key.side)) : out;
}

inline Expected actualSymbols(const ScoreColumn& column) {
    Expected out;
    for (const Symbol& s : column.symbols)
        out.push_back({s.start, s.end(), s.value});
    return out;
}

// Whether every frame outside what `synthesizer` touched holds the source's channels, bit for
// bit (the locality of an edit).
inline bool sourceOutsideTouched(const Synthesizer& synthesizer, const Clip& source) {
    const std::size_t stride = source.channelCount();
    std::vector<bool> inside(source.frameCount, false);
    for (const auto& [first, end] : synthesizer.touched())
        for (std::int64_t f = first; f < end && f < static_cast<std::int64_t>(source.frameCount);
             ++f)
            inside[static_cast<std::size_t>(f)] = true;
    for (std::size_t f = 0; f < source.frameCount; ++f)
        if (!inside[f] && std::memcmp(synthesizer.frames().data() + f * stride, source.frame(f),
                                      stride * sizeof(double)) != 0)
            return false;
    return true;
}

// What an edit does, for a test's message: " set V", " move N", " resize A+D", " insert A+D V".
inline std::string editText(const Edit& edit) {
    return std::visit(
        [](const auto& e) {
            std::ostringstream t;
            if constexpr (requires { e.value; })
                t << " set " << valueText(e.value);
            if constexpr (requires { e.delta; })
                t << " move " << e.delta;
            if constexpr (requires { e.duration; })
                t << " resize " << e.start << "+" << e.duration;
            if constexpr (requires { e.symbol; })
                t << " insert " << e.symbol.start << "+" << e.symbol.duration << " "
                  << valueText(e.symbol.value);
            return t.str();
        },
        edit);
}

inline std::vector<std::vector<glm::dvec3>> positions(const Clip& clip) {
    const Skeleton s = compileSkeleton(clip).value();
    std::vector<std::vector<glm::dvec3>> out(clip.frameCount, std::vector<glm::dvec3>(s.size()));
    std::vector<glm::dmat3> r(s.size());
    for (std::size_t f = 0; f < clip.frameCount; ++f)
        (void)ForwardKinematicsJob{&s, {clip.frame(f), clip.channelCount()}, out[f], r}.run();
    return out;
}

} // namespace kg::test
