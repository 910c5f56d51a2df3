// Synthesis with planted feet (issue 13, docs/synthesis.md "Planted feet"): edits of the support
// columns on real captures re-plan the weight, and the motion stays physical and notates back.

#include "synthesisfixture.h"
#include "testsupport.h"
#include "weightfigures.h"

#include "notation/columns.h"
#include "notation/scoreedit.h"
#include "notation/supportedits.h"
#include "randomedits.h"

#include <cstring>
#include <map>
#include <random>
#include <sstream>

using namespace kg::core;
using kg::test::Fixture;

namespace {

kg::test::WeightRules rulesOf(const Fixture& fx) {
    const Result<ResolvedMapping> resolved = resolveMapping(fx.mapping, fx.clip);
    kg::test::WeightRules rules;
    rules.leg = 0;
    for (const ResolvedMapping::Segment& s : resolved->segments)
        if (s.column.part == BodyPart::Thigh || s.column.part == BodyPart::LowerLeg) {
            const glm::dvec3 d = [&] {
                std::vector<glm::dvec3> rest(fx.clip.nodes.size());
                for (std::size_t n = 0; n < rest.size(); ++n) {
                    const int p = fx.clip.nodes[n].parent;
                    rest[n] = (p < 0 ? glm::dvec3(0.0) : rest[static_cast<std::size_t>(p)]) +
                              fx.clip.nodes[n].offset;
                }
                return rest[static_cast<std::size_t>(s.distal)] -
                       rest[static_cast<std::size_t>(s.proximal)];
            }();
            rules.leg += glm::length(d) / 2;
        }
    rules.floor = *fx.notation.settings.supports.floorHeight;
    rules.contactHeight = fx.notation.settings.supports.contactHeight;
    rules.frameTime = fx.clip.frameTime;
    rules.up = RoomAxes(fx.mapping.up).up;
    rules.framesPerBeat = fx.notation.settings.framesPerBeat;
    return rules;
}

std::string lineOf(const ScoreColumn* c) {
    std::ostringstream t;
    for (const Symbol& s : c ? c->symbols : std::vector<Symbol>{})
        t << s.start << "+" << s.duration << " " << valueText(s.value) << ", ";
    return t.str();
}

} // namespace

namespace {

// The figures of one file over many edits (issue 13's plausibility bar).
struct FileFigures {
    int edits = 0, exact = 0, supportEdits = 0;
    int checkedSupports = 0; // supports whose foot the synthesis moved other than with the body
    double slide = 0, offFloor = 0, below = 0;
    int skatier = 0;        // edits whose foot-skate ratio is above the source's
    int skatierSupport = 0; // ... of those, edits of a support column
    int sliding = 0, offTheFloor = 0, underTheFloor = 0; // edits that break each bar
    double worstSkate = 0, sourceSkate = 0, skateSum = 0;
    double sourceFastest = 0; // legs per second, the fastest any foot point moves in the source
    int faster = 0;           // edits in which a foot point moves faster than that
    double sink = 0;          // legs, the farthest the root goes below the capture's
    int sunk = 0;             // edits in which it goes 0.3 leg or more below (a level asks 0.2)
    double sourceJump = 0;    // degrees, a leg segment's largest one-frame jump in the source
    double jump = 0;          // ... in any edit
    int jumpy = 0;            // edits with a jump over 5 degrees and twice the source's
    int jumps = 0;            // frames x leg segments with such a jump, over all edits
    std::string worstSlideAt, worstFloorAt, worstBelowAt; // which edit, for the message
};

std::string describe(const Edit& edit) {
    const std::string symbol = std::visit(
        [](const auto& e) {
            std::string t = columnKeyText(e.column);
            if constexpr (requires { e.id; })
                t += " symbol " + std::to_string(e.id);
            return t;
        },
        edit);
    return symbol + kg::test::editText(edit);
}

// Whether the result's foot points move as the source's, shifted rigidly (a foot that goes with
// the body: its slide and height are the capture's own).
bool followsSource(const std::vector<std::vector<glm::dvec3>>& result,
                   const std::vector<std::vector<glm::dvec3>>& source,
                   const std::vector<int>& points, std::int64_t from, std::int64_t to, double leg) {
    for (int n : points) {
        const auto i = static_cast<std::size_t>(n);
        const glm::dvec3 d0 =
            result[static_cast<std::size_t>(from)][i] - source[static_cast<std::size_t>(from)][i];
        for (std::int64_t f = from; f < to; ++f)
            if (glm::length(result[static_cast<std::size_t>(f)][i] -
                            source[static_cast<std::size_t>(f)][i] - d0) > 1e-6 * leg)
                return false;
    }
    return true;
}

bool standsStill(const std::vector<std::vector<glm::dvec3>>& result, const std::vector<int>& points,
                 std::int64_t from, std::int64_t to, double leg) {
    for (int n : points)
        for (std::int64_t f = from + 1; f < to; ++f)
            if (glm::length(result[static_cast<std::size_t>(f)][static_cast<std::size_t>(n)] -
                            result[static_cast<std::size_t>(from)][static_cast<std::size_t>(n)]) >
                1e-6 * leg)
                return false;
    return true;
}

// The edited supports' figures where the synthesis placed the foot itself.
void measurePlaced(FileFigures& out, const std::vector<std::vector<glm::dvec3>>& result,
                   const std::vector<std::vector<glm::dvec3>>& source,
                   const kg::test::FootPoints& feet, const Score& edited,
                   const kg::test::WeightRules& rules) {
    const auto frames = static_cast<std::int64_t>(result.size());
    for (int side = 0; side < 2; ++side)
        for (auto [a, b] : kg::test::supportTicks(edited, side == 0 ? Side::Left : Side::Right)) {
            const std::int64_t from = firstFrameAt(a, edited.settings);
            const std::int64_t to = std::min(frames, firstFrameAt(b, edited.settings));
            if (to <= from ||
                followsSource(result, source, feet.points[static_cast<std::size_t>(side)], from, to,
                              rules.leg))
                continue;
            ++out.checkedSupports;
            // A foot the synthesis planted stands still: its figures are its own. Any other foot
            // it placed keeps the capture's own motion on the floor, offset: what counts is how
            // much more it slides, and how much farther from the floor it is, than the source.
            const auto& points = feet.points[static_cast<std::size_t>(side)];
            kg::test::WeightFigures f = kg::test::supportFigures(result, points, from, to, rules);
            if (!standsStill(result, points, from, to, rules.leg)) {
                const kg::test::WeightFigures s =
                    kg::test::supportFigures(source, points, from, to, rules);
                f.slide = std::max(0.0, f.slide - s.slide);
                f.offFloor = std::max(0.0, f.offFloor - s.offFloor);
            }
            if (f.slide > out.slide)
                out.worstSlideAt = "foot " + std::to_string(side) + " ticks " + std::to_string(a) +
                                   "-" + std::to_string(b);
            if (f.offFloor > out.offFloor)
                out.worstFloorAt = "foot " + std::to_string(side) + " ticks " + std::to_string(a) +
                                   "-" + std::to_string(b);
            out.slide = std::max(out.slide, f.slide);
            out.offFloor = std::max(out.offFloor, f.offFloor);
        }
}

// How far the root (the first node) goes below the source's, in legs, over all frames
// (KG_SINK_DIAGNOSE prints each edit that takes it 0.2 leg or more below).
double rootSink(const kg::test::Positions& result, const kg::test::Positions& source,
                const kg::test::WeightRules& rules) {
    double sink = 0;
    for (std::size_t f = 0; f < result.size(); ++f)
        sink = std::max(sink, glm::dot(source[f][0] - result[f][0], rules.up) / rules.leg);
    return sink;
}

// How much deeper than the source any foot goes below the floor, in legs, over all frames.
double deeperThanSource(const std::vector<std::vector<glm::dvec3>>& result,
                        const std::vector<std::vector<glm::dvec3>>& source,
                        const kg::test::FootPoints& feet, const kg::test::WeightRules& rules) {
    double worst = 0;
    for (std::size_t f = 0; f < result.size(); ++f)
        for (const auto& points : feet.points)
            for (int n : points) {
                const auto i = static_cast<std::size_t>(n);
                const double r = rules.floor - glm::dot(result[f][i], rules.up);
                const double s = rules.floor - glm::dot(source[f][i], rules.up);
                worst = std::max(worst, (r - std::max(0.0, s)) / rules.leg);
            }
    return worst;
}

// KG_SKATE_DIAGNOSE: where an edit skates more than the source (frames x feet the result skates
// and the source does not), and whether the edited score has that foot on the floor there.
void printSkates(const std::string& file, const std::string& edit,
                 const kg::test::Positions& result, const kg::test::Positions& source,
                 const kg::test::FootPoints& feet, const Score& edited,
                 const kg::test::WeightRules& rules) {
    std::ostringstream out;
    int more = 0, fewer = 0;
    for (int side = 0; side < 2; ++side) {
        const auto& points = feet.points[static_cast<std::size_t>(side)];
        const auto ticks = kg::test::supportTicks(edited, side == 0 ? Side::Left : Side::Right);
        int shown = 0;
        for (std::size_t f = 1; f < result.size(); ++f) {
            const bool r = kg::test::skatesAt(result, points, f, rules);
            const bool s = kg::test::skatesAt(source, points, f, rules);
            fewer += s && !r ? 1 : 0;
            if (!r || s)
                continue;
            ++more;
            const std::int64_t tick = frameTick(static_cast<std::int64_t>(f), edited.settings);
            const bool supports = std::ranges::any_of(
                ticks, [&](const auto& t) { return t.first <= tick && tick < t.second; });
            if (shown++ < 3)
                out << "\n   foot " << side << " frame " << f << (supports ? " supports" : " free")
                    << " height " << kg::test::lowestOf(result[f], points, rules) / rules.leg
                    << " (source " << kg::test::lowestOf(source[f], points, rules) / rules.leg
                    << ") speed " << kg::test::horizontalSpeed(result, points, f, rules)
                    << " (source " << kg::test::horizontalSpeed(source, points, f, rules) << ")";
        }
    }
    if (more > fewer)
        std::printf("%s: %s skates on %d more, %d fewer%s\n", file.c_str(), edit.c_str(), more,
                    fewer, out.str().c_str());
}

bool supportsNotateBack(const Score& edited, const Score& back) {
    for (const ColumnKey& key : supportColumns())
        if (lineOf(edited.column(key)) != lineOf(back.column(key)))
            return false;
    return true;
}

// KG_SYNTHESIS_DIAGNOSE: what of an edit does not notate back, the first difference of each
// column that differs (expected, then notated: start-end value).
void printMismatch(const std::string& file, const std::string& edit, const Score& edited,
                   const Score& back, const Fixture& fx) {
    std::ostringstream out;
    out << file << ": " << edit << " ->";
    auto text = [](const auto& e) {
        return std::to_string(std::get<0>(e)) + "-" + std::to_string(std::get<1>(e)) + " " +
               valueText(std::get<2>(e));
    };
    for (const ScoreColumn& column : edited.columns) {
        const auto expected =
            kg::test::expectedSymbols(edited, column, *fx.notation.column(column.key),
                                      edited.endTick(), fx.labels(column.key));
        const auto actual = kg::test::actualSymbols(*back.column(column.key));
        if (expected == actual)
            continue;
        std::size_t k = 0;
        while (k < expected.size() && k < actual.size() && expected[k] == actual[k])
            ++k;
        out << "\n   " << columnKeyText(column.key) << ": "
            << (k < expected.size() ? text(expected[k]) : "(end)") << " / "
            << (k < actual.size() ? text(actual[k]) : "(end)");
    }
    std::printf("%s\n", out.str().c_str());
}

// Adds one edit's plausibility figures (slide, floor, depth, sink, skate) to the file's.
void addPlausibility(FileFigures& figures, const kg::test::Positions& result,
                     const kg::test::Positions& source, const kg::test::FootPoints& feet,
                     const Score& edited, const kg::test::WeightRules& rules,
                     const std::string& name, const Edit& edit) {
    const double slideBefore = figures.slide, floorBefore = figures.offFloor;
    FileFigures one;
    measurePlaced(one, result, source, feet, edited, rules);
    figures.sliding += one.slide >= 0.01 ? 1 : 0;
    if (one.slide >= 0.01 && std::getenv("KG_SLIDE_DIAGNOSE"))
        std::printf("slide %s: %s %.3f leg at %s\n", name.c_str(), describe(edit).c_str(),
                    one.slide, one.worstSlideAt.c_str());
    figures.offTheFloor += one.offFloor >= 0.02 ? 1 : 0;
    figures.checkedSupports += one.checkedSupports;
    figures.slide = std::max(figures.slide, one.slide);
    figures.offFloor = std::max(figures.offFloor, one.offFloor);
    if (one.slide > slideBefore)
        figures.worstSlideAt = one.worstSlideAt;
    if (one.offFloor > floorBefore)
        figures.worstFloorAt = one.worstFloorAt;
    if (figures.slide > slideBefore)
        figures.worstSlideAt = describe(edit) + " at " + figures.worstSlideAt;
    if (figures.offFloor > floorBefore)
        figures.worstFloorAt = describe(edit) + " at " + figures.worstFloorAt;
    const double below = deeperThanSource(result, source, feet, rules);
    figures.underTheFloor += below >= 0.01 ? 1 : 0;
    if (below > figures.below)
        figures.worstBelowAt = describe(edit);
    figures.below = std::max(figures.below, below);
    const double sink = rootSink(result, source, rules);
    figures.sink = std::max(figures.sink, sink);
    figures.sunk += sink >= 0.3 ? 1 : 0;
    if (sink >= 0.2 && std::getenv("KG_SINK_DIAGNOSE"))
        std::printf("sink %s: %s %.3f leg\n", name.c_str(), describe(edit).c_str(), sink);
    const double skate = kg::test::skateRatio(result, feet, rules);
    figures.worstSkate = std::max(figures.worstSkate, skate);
    figures.skateSum += skate;
    const double fastest = kg::test::fastestFootPoint(result, feet, rules);
    figures.faster += fastest > figures.sourceFastest ? 1 : 0;
    figures.skatier += skate > figures.sourceSkate ? 1 : 0;
    figures.skatierSupport +=
        skate > figures.sourceSkate &&
                std::visit([](const auto& e) { return e.column.part == BodyPart::Support; }, edit)
            ? 1
            : 0;
    if (skate > figures.sourceSkate && std::getenv("KG_SKATE_DIAGNOSE"))
        printSkates(name, describe(edit), result, source, feet, edited, rules);
}

// Whether the editor's updates after `spans` of `edited` (one per column, over the union of its
// spans, the support columns first: synthesizer.h) give what a whole synthesis of `edited` does;
// the synthesizer holds the whole synthesis after.
bool updatesAsAWhole(Fixture& fx, const Score& edited, const std::vector<EditSpan>& spans) {
    REQUIRE(fx.synthesizer->synthesize(fx.notation).ok());
    std::map<ColumnKey, EditSpan> byColumn;
    for (const EditSpan& s : spans) {
        auto [it, fresh] = byColumn.try_emplace(s.column, s);
        it->second.begin = std::min(it->second.begin, s.begin);
        it->second.end = std::max(it->second.end, s.end);
    }
    for (bool supports : {true, false})
        for (const auto& [column, s] : byColumn)
            if ((column.part == BodyPart::Support) == supports)
                REQUIRE(fx.synthesizer->update(edited, column, s.begin, s.end).ok());
    const std::vector<double> incremental = fx.synthesizer->frames();
    fx.synthesizer->forgetBlends();
    REQUIRE(fx.synthesizer->synthesize(edited).ok());
    return incremental == fx.synthesizer->frames();
}

// A leg that jumps out and back in a single frame (docs/supports.md section 7, "A leg that
// jumps for a frame"): reported, not yet a bar.
void addJumps(FileFigures& figures, const kg::test::Positions& result,
              const std::vector<std::pair<int, int>>& legs, const std::string& name,
              const Edit& edit) {
    const double threshold = std::max(5.0, 2.0 * figures.sourceJump);
    const kg::test::LegJump jump = kg::test::largestLegJump(result, legs, threshold);
    figures.jump = std::max(figures.jump, jump.degrees);
    const bool jumpy = jump.degrees > threshold;
    figures.jumpy += jumpy ? 1 : 0;
    figures.jumps += jump.over;
    if (jumpy && std::getenv("KG_JUMP_DIAGNOSE"))
        std::printf("jump %s: %s %.1f degrees at frame %zu, the segment from node %d\n",
                    name.c_str(), describe(edit).c_str(), jump.degrees, jump.frame, jump.proximal);
}

// One file's figures, as the test reports them.
std::string report(const std::string& name, const FileFigures& figures) {
    std::ostringstream out;
    out << name << ": " << figures.edits << " edits (" << figures.supportEdits
        << " changing the supports); " << figures.exact << " notate back exactly in every column; "
        << figures.checkedSupports << " supports placed by the synthesis: largest slide "
        << figures.slide << " leg, largest distance from the floor " << figures.offFloor
        << " leg; deepest below the floor beyond the source " << figures.below
        << " leg; foot-skate ratio " << figures.skateSum / figures.edits
        << " over all edits (source " << figures.sourceSkate << "), at most " << figures.worstSkate
        << ", above the source's in " << figures.skatier << " edits (" << figures.skatierSupport
        << " of them of a support column); edits over the bars: slide " << figures.sliding
        << ", floor " << figures.offTheFloor << ", below " << figures.underTheFloor
        << "; a foot point faster than any in the source (" << figures.sourceFastest
        << " leg/s) in " << figures.faster << " edits; the root at most " << figures.sink
        << " leg below the capture's, 0.3 leg or more in " << figures.sunk
        << " edits; a leg segment jumping out and back in one frame by at most " << figures.jump
        << " degrees (source " << figures.sourceJump << "), by over 5 and twice the source's in "
        << figures.jumpy << " edits (" << figures.jumps
        << " frames of a segment)\n worst slide: " << figures.worstSlideAt
        << "\n worst floor: " << figures.worstFloorAt << "\n worst below: " << figures.worstBelowAt;
    return out.str();
}

// `edit` applied to `edited` as the editor applies it (keeping the weight), the span of each
// edit it makes in `spans`; false where it is refused or does not apply.
bool appliedAsTheEditor(Score& edited, const Edit& edit, std::vector<EditSpan>& spans) {
    Result<std::vector<Edit>> expanded = editsKeepingWeight(edited, edit);
    if (!expanded)
        return false;
    for (const Edit& e : *expanded) {
        spans.push_back(editSpan(edited, e));
        if (!applyEdit(edited, e).ok())
            return false;
    }
    return true;
}

// Whether `back` (the synthesis of `edited` notated) gives the edited score back, every column.
bool notatesBack(const Fixture& fx, const Score& edited, const Score& back) {
    if (!supportsNotateBack(edited, back))
        return false;
    return std::ranges::all_of(edited.columns, [&](const ScoreColumn& column) {
        return kg::test::expectedSymbols(edited, column, *fx.notation.column(column.key),
                                         edited.endTick(), fx.labels(column.key)) ==
               kg::test::actualSymbols(*back.column(column.key));
    });
}

} // namespace

TEST_CASE("random edits of gestures and supports keep the weight physical", "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    const char* seed = std::getenv("KG_SYNTHESIS_SEED"); // other edits than the recorded ones
    std::mt19937 random(seed ? static_cast<unsigned>(std::strtoul(seed, nullptr, 10)) : 20261215u);
    int total = 0;
    for (const std::string name :
         {"pymo_av8walk_xyz_120fps.bvh", "bandai2_walk_elderly_004_allpos.bvh",
          "cmu31_01_01_hops_zyx.bvh", "mocapbank_19j_zxy_crlf.bvh"}) {
        Fixture fx(kg::test::sharedPath("bvh/" + name));
        const kg::test::WeightRules rules = rulesOf(fx);
        const Result<ResolvedMapping> resolved = resolveMapping(fx.mapping, fx.clip);
        const kg::test::FootPoints feet = kg::test::footPoints(fx.clip, *resolved);
        const auto source = kg::test::positions(fx.clip);
        FileFigures figures;
        figures.sourceSkate = kg::test::skateRatio(source, feet, rules);
        figures.sourceFastest = kg::test::fastestFootPoint(source, feet, rules);
        const auto legs = kg::test::legSegments(*resolved);
        figures.sourceJump = kg::test::largestLegJump(source, legs).degrees;
        while (figures.edits < 250) {
            Score edited = fx.notation;
            const Edit edit = kg::test::randomEdit(edited, random);
            std::vector<EditSpan> spans;
            if (!appliedAsTheEditor(edited, edit, spans))
                continue; // refused (out of the score, or nothing would carry the weight)
            INFO(name << " edit " << figures.edits << " of column "
                      << columnKeyText(spans.front().column));
            ++figures.edits;
            const bool support = std::ranges::any_of(
                spans, [](const EditSpan& s) { return s.column.part == BodyPart::Support; });
            figures.supportEdits += support ? 1 : 0;
            // The incremental path (the editor's, one update per column) computes what a whole
            // synthesis does.
            CHECK(updatesAsAWhole(fx, edited, spans));
            const Clip clip = fx.synthesizer->clip();
            const auto result = kg::test::positions(clip);
            addPlausibility(figures, result, source, feet, edited, rules, name, edit);
            addJumps(figures, result, legs, name, edit);
            const Score back = fx.notate(clip);
            const bool exact = notatesBack(fx, edited, back);
            figures.exact += exact ? 1 : 0;
            if (!exact && std::getenv("KG_SYNTHESIS_DIAGNOSE"))
                printMismatch(name, describe(edit), edited, back, fx);
        }
        WARN(report(name, figures));
        // The bars of issue 13 as far as they hold today (docs/supports.md section 7 names the
        // edits that still break them): no supporting foot placed more than 0.02 leg from the
        // floor, none takes a foot 0.01 leg deeper under the floor than the capture's, none lets
        // a foot slide 0.01 leg more than the capture's; at least 2 edits in 3 notate back
        // exactly in every column; the foot-skate ratio over all edits no higher than the
        // source's.
        CHECK(figures.offTheFloor == 0);
        CHECK(figures.sliding == 0);
        CHECK(figures.underTheFloor == 0);
        CHECK(figures.exact * 3 >= figures.edits * 2);
        CHECK(figures.skateSum / figures.edits <= figures.sourceSkate);
        total += figures.edits;
    }
    CHECK(total >= 1000);
}

namespace {

// How much deeper under the floor than the capture's any foot goes (legs) after the step of
// `column` at `tick` of `file` is given `value`, as the editor applies it; `check` looks at the
// notated score first.
double deepestAfterStepChange(const char* file, const ColumnKey& column, std::int64_t tick,
                              const SymbolValue& value,
                              const std::function<void(const Score&, const Symbol&)>& check) {
    Fixture fx(kg::test::sharedPath(std::string("bvh/") + file));
    const kg::test::WeightRules rules = rulesOf(fx);
    const Result<ResolvedMapping> resolved = resolveMapping(fx.mapping, fx.clip);
    Score edited = fx.notation;
    const Symbol* step = symbolAt(*edited.column(column), tick);
    REQUIRE(step);
    REQUIRE(step->value.isDirection());
    check(edited, *step);
    const std::vector<Edit> edits =
        editsKeepingWeight(edited, SetValueEdit{column, step->id, value}).value();
    for (const Edit& e : edits)
        REQUIRE(applyEdit(edited, e).ok());
    REQUIRE(fx.synthesizer->synthesize(edited).ok());
    return deeperThanSource(kg::test::positions(fx.synthesizer->clip()),
                            kg::test::positions(fx.clip), kg::test::footPoints(fx.clip, *resolved),
                            rules);
}

} // namespace

TEST_CASE("a planted foot keeps its toes as in its pose: bent at a push-off they would go under",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The CMU hops' right step from beat 8 to 10 given another direction and level: a plant,
    // where the source foot pushes off with its toes bent at the end (0.044 leg under the floor
    // when the toes kept the source's bend).
    CHECK(deepestAfterStepChange("cmu31_01_01_hops_zyx.bvh", {Side::Right, BodyPart::Support}, 3840,
                                 {Direction::LeftBackward, Level::Low},
                                 [](const Score&, const Symbol&) {}) < 0.01);
}

TEST_CASE("a changed step followed by a turn on the foot lands within the legs' reach",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The PyMO walk's left step from beat 9.75 to 10.75, with a turn on that foot after it, made a
    // step to the right on the ball of the foot: planted under the middle of the hip's path over
    // the step and the turn, the foot was 1.5 legs from the hip, and the pelvis went down through
    // the floor trying to reach it (0.2 leg under it).
    const ColumnKey left{Side::Left, BodyPart::Support};
    CHECK(deepestAfterStepChange("pymo_av8walk_xyz_120fps.bvh", left, 4680,
                                 {Direction::Right, Level::High},
                                 [&](const Score& score, const Symbol& step) {
                                     const Symbol* turn = symbolAt(*score.column(left), step.end());
                                     REQUIRE(turn);
                                     REQUIRE(turn->value.sign == Sign::Turn);
                                 }) < 0.01);
}

TEST_CASE(
    "a free foot a gesture takes into the floor is raised by the edited column, in its sector",
    "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The PyMO walk's right lower leg at beat 4 (backward/low for half a beat) shortened to a
    // quarter beat: the gap after it holds backward/low, which takes the foot into the floor as
    // the leg comes forward. Lifted by solving the leg, the thigh turned from backward/low to
    // place/low; raised within its own sector first, every column notates back as written.
    Fixture fx(kg::test::sharedPath("bvh/pymo_av8walk_xyz_120fps.bvh"));
    const ColumnKey lowerLeg{Side::Right, BodyPart::LowerLeg};
    Score edited = fx.notation;
    const Symbol* symbol = symbolAt(*edited.column(lowerLeg), 1920);
    REQUIRE(symbol);
    REQUIRE(symbol->start == 1920);
    REQUIRE(symbol->duration == 240);
    const std::vector<Edit> edits =
        editsKeepingWeight(edited, ResizeEdit{lowerLeg, symbol->id, 1920, 120}).value();
    for (const Edit& e : edits)
        REQUIRE(applyEdit(edited, e).ok());
    REQUIRE(fx.synthesizer->synthesize(edited).ok());
    const Clip clip = fx.synthesizer->clip();
    const Score back = fx.notate(clip);
    for (const ScoreColumn& column : edited.columns) {
        INFO(columnKeyText(column.key));
        CHECK(kg::test::expectedSymbols(edited, column, *fx.notation.column(column.key),
                                        edited.endTick()) ==
              kg::test::actualSymbols(*back.column(column.key)));
    }
    const Result<ResolvedMapping> resolved = resolveMapping(fx.mapping, fx.clip);
    CHECK(deeperThanSource(kg::test::positions(clip), kg::test::positions(fx.clip),
                           kg::test::footPoints(fx.clip, *resolved), rulesOf(fx)) < 0.01);
}

namespace {

// The fixture's notation with `edit` applied as the editor applies it (keeping the weight), or
// as it stands (`asTheEditor` false: what a score file may hold), and synthesized.
Score synthesizedAfter(Fixture& fx, const Edit& edit, bool asTheEditor = true) {
    Score edited = fx.notation;
    const std::vector<Edit> edits =
        asTheEditor ? editsKeepingWeight(edited, edit).value() : std::vector<Edit>{edit};
    for (const Edit& e : edits)
        REQUIRE(applyEdit(edited, e).ok());
    REQUIRE(fx.synthesizer->synthesize(edited).ok());
    return edited;
}

// The symbol of a support column at `tick` (of sign `sign`) given `value`, or deleted.
Edit supportEditAt(const Score& score, const ColumnKey& key, std::int64_t tick, Sign sign,
                   std::optional<SymbolValue> value) {
    const Symbol* symbol = symbolAt(*score.column(key), tick);
    REQUIRE(symbol);
    REQUIRE(symbol->value.sign == sign);
    return value ? Edit{SetValueEdit{key, symbol->id, *value}} : Edit{DeleteEdit{key, symbol->id}};
}

// How far one foot at the floor slides over ticks [from, to) of `file` after `edit` (made from
// the notation) is applied as the editor applies it, and how far the capture's does (legs).
std::pair<double, double> slideAfterEdit(const char* file,
                                         const std::function<Edit(const Score&)>& edit, int side,
                                         std::int64_t fromTick, std::int64_t toTick,
                                         bool asTheEditor = true) {
    Fixture fx(kg::test::sharedPath(std::string("bvh/") + file));
    const Score edited = synthesizedAfter(fx, edit(fx.notation), asTheEditor);
    const Result<ResolvedMapping> resolved = resolveMapping(fx.mapping, fx.clip);
    const std::vector<int> foot =
        kg::test::footPoints(fx.clip, *resolved).points[static_cast<std::size_t>(side)];
    const kg::test::WeightRules rules = rulesOf(fx);
    const std::int64_t from = firstFrameAt(fromTick, edited.settings);
    const std::int64_t to = firstFrameAt(toTick, edited.settings);
    auto slide = [&](const Clip& clip) {
        return kg::test::supportFigures(kg::test::positions(clip), foot, from, to, rules).slide;
    };
    return {slide(fx.synthesizer->clip()), slide(fx.clip)};
}

} // namespace

TEST_CASE("a foot the capture turned above stays where it stands when the turn is undone",
          "[synthesis][turns][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The CMU hops' half turn across both support columns from beat 32.75 (in the air, then on
    // the right foot's landing at beat 33.75, ticks 16200 to 16560) deleted.
    auto slideOf = [](int side, std::int64_t from, std::int64_t to) {
        return slideAfterEdit(
            "cmu31_01_01_hops_zyx.bvh",
            [](const Score& score) {
                return supportEditAt(score, {Side::Centre, BodyPart::Support}, 15720, Sign::Turn,
                                     std::nullopt);
            },
            side, from, to);
    };
    // The capture's right foot hardly swivels as it lands while the body goes on turning above
    // it; turned back with the body, the foot went round with it (0.088 leg). Staying where it
    // lands, the leg takes the turn back.
    const auto [landing, source] = slideOf(1, 16200, 16560);
    CHECK(landing <= source + 0.01);
    // Before the sign both feet hold while the capture's body starts to turn; turning that back
    // too swivelled them round the point between them: the left one slid 0.0104 leg beyond the
    // capture's. A deleted turn is widened after its sign only.
    const auto [holding, held] = slideOf(0, 15360, 15720);
    CHECK(holding <= held + 0.01);
}

TEST_CASE("a foot standing past the frames the weight's plan takes stays where it stands to the "
          "end of its support",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The CMU hops' left foot is on the floor (in the score) from beat 30.5 to 37: a step, a
    // hold, a turn across both that the score writes on the feet and the next step at beat 34.5,
    // though the capture's foot hops 0.37 leg inside it. The plan's frames ended four beats after
    // an edited step, where the foot went back to the capture's with the body's offset: it jumped
    // there. The plan now takes in the whole support the foot stands in.
    auto slideOfLeftFoot = [](Side side, std::int64_t tick, SymbolValue value) {
        return slideAfterEdit(
            "cmu31_01_01_hops_zyx.bvh",
            [=](const Score& score) {
                return supportEditAt(
                    score, {side, BodyPart::Support}, tick,
                    symbolAt(*score.column({side, BodyPart::Support}), tick)->value.sign, value);
            },
            0, 16560, 17760);
    };
    // The left step at beat 30.5 given right_backward/middle: the foot, planted where the
    // re-planned step put it, jumped 0.49 leg.
    const auto [planted, source] =
        slideOfLeftFoot(Side::Left, 14640, {Direction::RightBackward, Level::Middle});
    CHECK(planted <= source + 0.01);
    // The right foot's hold at beat 32 given left_backward/low: the left foot, going with the
    // body as it was where it landed, jumped to the body's new offset (0.26 leg).
    const auto [following, same] =
        slideOfLeftFoot(Side::Right, 15360, {Direction::LeftBackward, Level::Low});
    CHECK(following <= same + 0.01);
}

TEST_CASE("a foot standing to the end of the clip past the plan's frames does not jump",
          "[synthesis][turns][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // Mocapbank's first hold on the left foot (beats 0 to 7.5) given a quarter turn: the body
    // stays turned, and a foot the turn planted stands (in the score) until the clip's end. The
    // plan's frames ended four beats after the turn (frame 173), where that foot went back to the
    // capture's with the body turned and jumped 58 units in one frame. The plan now runs on to
    // the clip's end: no foot point moves faster from one frame to the next than the capture's
    // fastest.
    Fixture fx(kg::test::sharedPath("bvh/mocapbank_19j_zxy_crlf.bvh"));
    synthesizedAfter(fx, supportEditAt(fx.notation, {Side::Left, BodyPart::Support}, 0, Sign::Hold,
                                       SymbolValue::turn(2, true)));
    const Result<ResolvedMapping> resolved = resolveMapping(fx.mapping, fx.clip);
    const kg::test::FootPoints feet = kg::test::footPoints(fx.clip, *resolved);
    const kg::test::WeightRules rules = rulesOf(fx);
    CHECK(kg::test::fastestFootPoint(kg::test::positions(fx.synthesizer->clip()), feet, rules) <=
          kg::test::fastestFootPoint(kg::test::positions(fx.clip), feet, rules));
}

TEST_CASE("a place step at the start keeps the capture's lean over the standing foot",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // Mocapbank's first hold on the right foot (beats 0 to 7.5) given place/low. The capture's
    // pelvis moves 1.7 legs over it while both feet stay (the performer goes down to kneel);
    // taken for travel and cancelled, it offset the body for the rest of the clip, and the right
    // foot, on the floor from the hold to the long stand at beats 11.25 to 22.75, slid 0.48 leg
    // there to catch up with it. The editor now refuses a step at the start (no touch-down is
    // read there), but a score file may still hold one: applied as it stands.
    const auto [slide, source] = slideAfterEdit(
        "mocapbank_19j_zxy_crlf.bvh",
        [](const Score& score) {
            return supportEditAt(score, {Side::Right, BodyPart::Support}, 0, Sign::Hold,
                                 SymbolValue{Direction::Place, Level::Low});
        },
        1, 5400, 10920, false);
    CHECK(slide <= source + 0.01);
}

TEST_CASE("a foot the capture did not turn beside a turn sign stays on its step",
          "[synthesis][turns][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The PyMO walk's eighth turn on the left foot at beat 3 (ticks 1440 to 1560, the quarter
    // beat the foot is on the floor after its step) given a step left/low, as a score file may
    // hold it (the editor now refuses a step where the foot stays down from its step before).
    // The capture turned the body over frames on either side of the sign, while the left foot
    // stood on its step before it without turning; the turn undone there took the foot round
    // with the body (0.107 leg beyond the capture's slide). Standing on its step, the leg takes
    // the turn back.
    const auto [slide, source] = slideAfterEdit(
        "pymo_av8walk_xyz_120fps.bvh",
        [](const Score& score) {
            return supportEditAt(score, {Side::Left, BodyPart::Support}, 1440, Sign::Turn,
                                 SymbolValue{Direction::Left, Level::Low});
        },
        0, 840, 1440, false);
    CHECK(slide <= source + 0.01);
}

namespace {

// The motion of `file` after `edit` (made from its notation) is applied as the editor applies
// it: the result's positions, the source's, the points of foot `side`, the rules of the weight
// figures, the edited score and the result notated back.
struct FootAfterEdit {
    kg::test::Positions result, source;
    std::vector<int> foot;
    std::vector<std::pair<int, int>> legs; // the legs' segments
    kg::test::WeightRules rules;
    Score edited, back;
    std::int64_t frameAt(std::int64_t tick) const { return firstFrameAt(tick, edited.settings); }
};

FootAfterEdit footAfter(const char* file, const std::function<Edit(const Score&)>& edit, int side) {
    Fixture fx(kg::test::sharedPath(std::string("bvh/") + file));
    FootAfterEdit out;
    out.edited = synthesizedAfter(fx, edit(fx.notation));
    out.back = fx.notate(fx.synthesizer->clip());
    const Result<ResolvedMapping> resolved = resolveMapping(fx.mapping, fx.clip);
    out.foot = kg::test::footPoints(fx.clip, *resolved).points[static_cast<std::size_t>(side)];
    out.legs = kg::test::legSegments(*resolved);
    out.rules = rulesOf(fx);
    out.result = kg::test::positions(fx.synthesizer->clip());
    out.source = kg::test::positions(fx.clip);
    return out;
}

// The motion of `file` after an edit of the notation's symbol of `key` covering `tick`.
FootAfterEdit footAfterEditOf(const char* file, const ColumnKey& key, std::int64_t tick,
                              const std::function<Edit(const ColumnKey&, const Symbol&)>& edit,
                              int side) {
    return footAfter(
        file,
        [&](const Score& score) {
            const Symbol* symbol = symbolAt(*score.column(key), tick);
            REQUIRE(symbol);
            return edit(key, *symbol);
        },
        side);
}

// The motion of `file` after its symbol of `key` at `tick` is given `value` (the foot of `key`'s
// side).
FootAfterEdit footAfterSetting(const char* file, const ColumnKey& key, std::int64_t tick,
                               const SymbolValue& value) {
    return footAfterEditOf(
        file, key, tick,
        [&](const ColumnKey& column, const Symbol& symbol) {
            return Edit{SetValueEdit{column, symbol.id, value}};
        },
        key.side == Side::Left ? 0 : 1);
}

// Whether `side`'s step of `file` at `tick`, given `value`, notates back as a step from there
// with that value.
bool stepReadsBackAsSet(const char* file, Side side, std::int64_t tick, const SymbolValue& value) {
    const ColumnKey key{side, BodyPart::Support};
    const FootAfterEdit after = footAfterSetting(file, key, tick, value);
    const Symbol* step = symbolAt(*after.back.column(key), tick);
    return step && step->start == tick && step->value == value;
}

// Whether `key` of `back` reads one symbol over ticks [from, to), covering them all, with
// `value`: a held or unedited leg column that the synthesis left in its sector.
bool readsAsOne(const Score& back, const ColumnKey& key, std::int64_t from, std::int64_t to,
                const SymbolValue& value) {
    const auto read = symbolsOver(*back.column(key), from, to);
    return read.size() == 1 && read.front().start <= from && read.front().end() >= to &&
           read.front().value == value;
}

// How far the root of `file` goes below the capture's (rootSink) after its step of `side`'s
// support column at `tick` is moved by `delta` ticks.
double sinkAfterStepMoved(const char* file, Side side, std::int64_t tick, std::int64_t delta) {
    const FootAfterEdit after = footAfterEditOf(
        file, {side, BodyPart::Support}, tick,
        [&](const ColumnKey& key, const Symbol& step) {
            return Edit{MoveEdit{key, step.id, delta}};
        },
        side == Side::Left ? 0 : 1);
    return rootSink(after.result, after.source, after.rules);
}

// Mocapbank's, after `edit`.
FootAfterEdit footAfter(const Edit& edit, int side) {
    return footAfter(
        "mocapbank_19j_zxy_crlf.bvh", [&](const Score&) { return edit; }, side);
}

// The lowest any point of mocapbank's foot `side` comes over ticks [from, to) after `edit`, in
// legs above the floor; and the contact height.
std::pair<double, double> lowestAfter(const Edit& edit, int side, std::int64_t from,
                                      std::int64_t to) {
    const FootAfterEdit after = footAfter(edit, side);
    double lowest = 1e300;
    for (std::int64_t f = after.frameAt(from); f < after.frameAt(to); ++f)
        lowest = std::min(lowest, kg::test::lowestOf(after.result[static_cast<std::size_t>(f)],
                                                     after.foot, after.rules) /
                                      after.rules.leg);
    return {lowest, after.rules.contactHeight};
}

} // namespace

TEST_CASE("a gesture written into a standing leg lifts its foot off the floor",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // Mocapbank's left foot stands from the start (a hold to beat 7.5); a foot gesture
    // right/middle inserted at beat 0.75 for half a beat frees the leg (the editor cuts the hold
    // there). The capture's foot stays on the floor, with the right foot standing too: read as a
    // push-off, the plan kept the foot on the floor, and the gesture dragged its tip along it.
    // Away from the gesture's ends (an eighth of a beat in from either, where it leaves and
    // comes back to the floor), the foot is clear of it: its lowest point at contact height or
    // more. (Kept on the floor as a push-off, its lowest point was down to 0.04 leg up there.)
    const auto [lowest, contact] =
        lowestAfter(InsertEdit{{Side::Left, BodyPart::Foot},
                               {0, 360, 240, {Direction::Right, Level::Middle}, std::nullopt}},
                    0, 420, 540);
    CHECK(lowest >= contact);
}

TEST_CASE("a gesture that takes a crouching leg's foot into the floor lifts it clear",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // Mocapbank crouches on both feet at beat 17.75. The right lower leg given backward/low for
    // half a beat there frees the leg; from the crouching thigh the template's shin points the
    // ankle 20 units into the floor, so the lift the plan gives a freed foot (planned on the
    // source foot's height) left it at the floor, and the foot slid along it through the gesture
    // (its toe at the capture's height, 0.011 leg, moving at 3 legs a second).
    const auto [lowest, contact] =
        lowestAfter(InsertEdit{{Side::Right, BodyPart::LowerLeg},
                               {0, 8520, 240, {Direction::Backward, Level::Low}, std::nullopt}},
                    1, 8580, 8700);
    CHECK(lowest >= contact);
}

TEST_CASE("a foot a gesture carries away comes down onto its spot rather than sweeping in",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // Mocapbank's right leg stands from beat 11.25 to 22.75. A lower leg gesture left_forward/low
    // inserted at beat 14.25 for half a beat frees it; the foot stands again from the gesture's
    // end (frame 222). The gesture's last frame had the foot half a leg away, so it swept onto
    // its spot along the floor in one frame (18 legs a second within contact height). It now
    // waits over the spot, clear of the floor, in the gesture's last frame: neither that frame
    // nor the landing skates.
    const FootAfterEdit after =
        footAfter(InsertEdit{{Side::Right, BodyPart::LowerLeg},
                             {0, 6840, 240, {Direction::LeftForward, Level::Low}, std::nullopt}},
                  1);
    const std::int64_t landing = after.frameAt(7080);
    for (std::int64_t f = landing - 1; f <= landing + 1; ++f) {
        INFO("frame " << f);
        CHECK_FALSE(
            kg::test::skatesAt(after.result, after.foot, static_cast<std::size_t>(f), after.rules));
    }
    // The landing is the capture's standing foot, as it was.
    CHECK(kg::test::lowestOf(after.result[static_cast<std::size_t>(landing)], after.foot,
                             after.rules) ==
          Approx(kg::test::lowestOf(after.source[static_cast<std::size_t>(landing)], after.foot,
                                    after.rules)));
}

TEST_CASE("a foot that comes down while the body stands still holds, as it did in the capture",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // Mocapbank's left leg pushes off from beat 9.75 (its gesture columns written, the foot on
    // the floor) until the body stands still at beat 11.25, where both feet hold to beat 22.75.
    // The thigh's gesture given left_forward/high lifts the foot, which comes down as the stand
    // begins, a frame into its still run. Read as a place step that the still run did not end,
    // it lasted to the next touch-down at beat 24.5 and took the travel of the kneel after the
    // stand (forward/low); the notation now holds a foot that comes down in stillness.
    Fixture fx(kg::test::sharedPath("bvh/mocapbank_19j_zxy_crlf.bvh"));
    const ColumnKey thigh{Side::Left, BodyPart::Thigh};
    const Symbol* symbol = symbolAt(*fx.notation.column(thigh), 4800);
    REQUIRE(symbol);
    const Score edited = synthesizedAfter(
        fx, SetValueEdit{thigh, symbol->id, {Direction::LeftForward, Level::High}});
    const Score back = fx.notate(fx.synthesizer->clip());
    for (Side side : {Side::Left, Side::Right}) {
        const ColumnKey key{side, BodyPart::Support};
        INFO(columnKeyText(key));
        CHECK(kg::test::expectedSymbols(edited, *edited.column(key), *fx.notation.column(key),
                                        edited.endTick()) ==
              kg::test::actualSymbols(*back.column(key)));
    }
}

TEST_CASE("a gesture written into one column of a standing leg leaves its other columns as they "
          "stood",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // Mocapbank stands on both feet from beat 11.25 to 22.75. A foot gesture backward/low
    // inserted at beat 15.25 frees the left leg for half a beat; its thigh and lower leg columns
    // are empty there. They held the symbols written before the stand (the thigh forward/middle
    // at beat 9.75), so the knee swung up in front; a leg that stood stays as it stood.
    Fixture fx(kg::test::sharedPath("bvh/mocapbank_19j_zxy_crlf.bvh"));
    const Score edited = synthesizedAfter(
        fx, InsertEdit{{Side::Left, BodyPart::Foot},
                       {0, 7320, 240, {Direction::Backward, Level::Low}, std::nullopt}});
    const Score back = fx.notate(fx.synthesizer->clip());
    for (BodyPart part : {BodyPart::Thigh, BodyPart::LowerLeg, BodyPart::Foot}) {
        const ColumnKey key{Side::Left, part};
        INFO(columnKeyText(key));
        const auto expected =
            kg::test::expectedSymbols(edited, *edited.column(key), *fx.notation.column(key),
                                      edited.endTick(), fx.labels(key));
        CHECK(expected == kg::test::actualSymbols(*back.column(key)));
        // The thigh and lower leg over the gesture read as the capture's standing leg did.
        const Symbol* during = symbolAt(*back.column(key), 7440);
        REQUIRE(during);
        if (part != BodyPart::Foot)
            CHECK(during->value ==
                  (*fx.labels(key))[static_cast<std::size_t>(firstFrameAt(7320, edited.settings))]);
    }
}

TEST_CASE("a free foot the weight's plan leaves where the capture had it moves as captured",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The PyMO walk's right step at beat 10.75 shortened to three quarters of a beat: the plan's
    // frames start four beats before it, at beat 6.75, where the right foot swings down to its
    // landing at beat 7, low and slow as the capture's was. It was lifted clear there as a foot
    // that would touch the floor, though nothing moved it from the capture's: its thigh read
    // `right_forward/low` a quarter beat early. A foot the plan leaves exactly where the capture
    // had it is left as it was.
    const FootAfterEdit after = footAfterEditOf(
        "pymo_av8walk_xyz_120fps.bvh", {Side::Right, BodyPart::Support}, 5160,
        [](const ColumnKey& key, const Symbol& step) {
            return Edit{ResizeEdit{key, step.id, step.start, step.duration * 3 / 4}};
        },
        1);
    for (std::int64_t f = after.frameAt(3240); f < after.frameAt(3360); ++f)
        for (int point : after.foot)
            CHECK(after.result[static_cast<std::size_t>(f)][static_cast<std::size_t>(point)] ==
                  after.source[static_cast<std::size_t>(f)][static_cast<std::size_t>(point)]);
    const Symbol* thigh = symbolAt(*after.back.column({Side::Right, BodyPart::Thigh}), 3240);
    REQUIRE(thigh);
    CHECK(thigh->start == 3000);
    CHECK(thigh->end() == 3360);
}

TEST_CASE("a gesture given another length that the capture already shows moves nothing",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // Mocapbank's left lower leg reads place/low from beat 24.5 to 26.5 while its foot rests on
    // the floor beside the right one's step. Shortened by a quarter beat, the symbol was made
    // anew from the sector's centre: the resting shin turned onto it and the foot skated along
    // the floor at up to 2 leg/s through the whole symbol. The capture's frames there already
    // read as the symbol (and as the gap after it, held), so they stay the capture's.
    const FootAfterEdit after = footAfterEditOf(
        "mocapbank_19j_zxy_crlf.bvh", {Side::Left, BodyPart::LowerLeg}, 11760,
        [](const ColumnKey& key, const Symbol& shin) {
            REQUIRE(shin.value == SymbolValue{Direction::Place, Level::Low});
            return Edit{ResizeEdit{key, shin.id, shin.start, shin.duration - 120}};
        },
        0);
    CHECK(after.result == after.source);
}

TEST_CASE("a step moved earlier lands where the leg reaches it rather than sinking the body",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The PyMO walk's last right step (beat 16.5) moved half a beat earlier: the foot is down a
    // beat and a half while the hip goes on as captured. Planted where the capture's foot stood
    // half a beat later, it was 0.9 leg from the hip as the weight arrived, and the pelvis sank
    // a whole leg to reach it; landed under the middle of the hip's path over the step, 0.47 leg,
    // and 0.34 rolling onto its tip as the capture's did. Since 2026-12-25 the body is re-timed
    // to the step (retiming.h): it comes to the foot as the capture's came, 0.21 leg below the
    // capture's at most (the capture's own rise and fall of the pelvis, shifted in time).
    CHECK(sinkAfterStepMoved("pymo_av8walk_xyz_120fps.bvh", Side::Right, 7920, -240) < 0.3);
}

TEST_CASE("a turn the editor carries past its old ticks keeps the capture's turn",
          "[synthesis][turns][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The PyMO walk's left step at beat 9.75 moved a quarter beat later: the editor carries the
    // right foot's quarter turn before it along, just clear of its old ticks. Read as a turn
    // deleted there and another inserted on the landing, the body turned back and round again
    // on the left foot as it came down, which slid 0.14 leg beyond the capture's. A turn moved
    // keeps the capture's turn, as one that still overlaps its ticks does.
    const auto [slide, source] = slideAfterEdit(
        "pymo_av8walk_xyz_120fps.bvh",
        [](const Score& score) {
            const ColumnKey left{Side::Left, BodyPart::Support};
            return Edit{MoveEdit{left, symbolAt(*score.column(left), 4680)->id, 120}};
        },
        0, 4800, 5160);
    CHECK(slide <= source + 0.01);
}

TEST_CASE("a gesture that carries away a foot the capture rests on the floor lifts it",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // Mocapbank's left thigh from beat 9.75, forward/middle, given left_forward/middle: the
    // capture's foot still rests on the floor there (the weight on the right foot, the leg
    // written as a gesture), and the edit swept it sideways along the floor at up to 9 legs a
    // second. A foot the edited leg carries away from where the capture's rests is lifted clear.
    const FootAfterEdit after =
        footAfterSetting("mocapbank_19j_zxy_crlf.bvh", {Side::Left, BodyPart::Thigh}, 4680,
                         {Direction::LeftForward, Level::Middle});
    int skating = 0, captured = 0;
    for (std::int64_t f = after.frameAt(4680); f < after.frameAt(5400); ++f) {
        const auto frame = static_cast<std::size_t>(f);
        skating += kg::test::skatesAt(after.result, after.foot, frame, after.rules) ? 1 : 0;
        captured += kg::test::skatesAt(after.source, after.foot, frame, after.rules) ? 1 : 0;
    }
    CHECK(skating <= captured);
}

TEST_CASE("a foot a gesture brings down to the floor is pointed up before the leg is solved",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The Bandai dance's left shin from beat 4.5, backward/low, given left_backward/low: the
    // foot, pointing down as the capture's did, would touch the floor at the end of the swing.
    // Solving the leg to lift it turned the thigh the edit left alone to forward/low for the
    // last quarter beat; the foot's own column, pointed up within its sector, lifts it instead.
    const FootAfterEdit after =
        footAfterSetting("bandai2_walk_elderly_004_allpos.bvh", {Side::Left, BodyPart::LowerLeg},
                         2160, {Direction::LeftBackward, Level::Low});
    const ColumnKey thigh{Side::Left, BodyPart::Thigh};
    const auto written = symbolsOver(*after.edited.column(thigh), 2160, 2640);
    const auto read = symbolsOver(*after.back.column(thigh), 2160, 2640);
    REQUIRE(read.size() == written.size());
    for (std::size_t k = 0; k < read.size(); ++k)
        CHECK(sameWriting(read[k], written[k]));
    // And the foot stays off the floor, as the capture's did.
    for (std::int64_t f = after.frameAt(2160); f < after.frameAt(2640); ++f)
        CHECK(kg::test::lowestOf(after.result[static_cast<std::size_t>(f)], after.foot,
                                 after.rules) >= -0.01 * after.rules.leg);
}

TEST_CASE("a planted foot rolls onto its toe as the capture's did, so the pelvis need not sink",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The PyMO walk's right step at beat 7 moved a quarter beat earlier: planted flat to the end
    // of its support, the foot kept its ankle down where the capture's heel rose toward the
    // push-off, and the pelvis sank to reach it (0.17 leg). The plant rolls onto its tip as far
    // as the capture's heel rose (0.04 leg; 0.08 with the body re-timed to the step since).
    CHECK(sinkAfterStepMoved("pymo_av8walk_xyz_120fps.bvh", Side::Right, 3360, -120) < 0.1);
}

TEST_CASE("a gesture deleted after a stand leaves the leg as captured where the capture reads so",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // Mocapbank's left thigh, free from beat 24.5 after the leg stood, reads place/low for two
    // beats. Deleted, its gap holds the leg as it stood; held still while the capture's leg moved
    // on, the foot came down a quarter beat in and read as a support. The capture's frames there
    // read as the held value with its leg free, so they are the capture's.
    const ColumnKey thigh{Side::Left, BodyPart::Thigh};
    const FootAfterEdit after = footAfterEditOf(
        "mocapbank_19j_zxy_crlf.bvh", thigh, 11760,
        [](const ColumnKey& key, const Symbol& symbol) {
            REQUIRE(symbol.value == SymbolValue{Direction::Place, Level::Low});
            return Edit{DeleteEdit{key, symbol.id}};
        },
        0);
    for (const ColumnKey& key : {thigh, ColumnKey{Side::Left, BodyPart::LowerLeg}})
        CHECK(readsAsOne(after.back, key, 11760, 12720, {Direction::Place, Level::Low}));
    CHECK(after.result == after.source);
}

TEST_CASE("a step made middle where the capture's foot stood pitched steeply reads middle",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The Bandai walk's foot points 35 to 50 degrees down even when it stands flat (its foot
    // joint is high above its toes), so all its steps read high. Its right step at beat 10.75
    // given left/middle kept the capture's pose and read left/high; planted turned about its tip
    // to 7 degrees under the raised foot's threshold, it reads as written.
    CHECK(stepReadsBackAsSet("bandai2_walk_elderly_004_allpos.bvh", Side::Right, 5160,
                             {Direction::Left, Level::Middle}));
}

TEST_CASE("a foot that comes back down to its hold takes no weight: it reads as a hold again",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // Mocapbank stands on both feet to beat 7.5 while its pelvis sways (0.25 leg/s). A gesture
    // of the right foot from beat 4.75 for half a beat frees the leg there; the foot then comes
    // back down to the rest of its hold. Landing while the body moved on, it read as a step
    // (left/middle), and the left foot's hold ended there as its weight went over. The pelvis
    // stands still as the foot lands, for half a beat, and both holds read back.
    const ColumnKey foot{Side::Right, BodyPart::Foot};
    const FootAfterEdit after = footAfter(
        "mocapbank_19j_zxy_crlf.bvh",
        [&](const Score&) {
            return Edit{InsertEdit{foot, Symbol{0, 2280, 240,
                                                SymbolValue{Direction::LeftForward, Level::Middle},
                                                std::nullopt}}};
        },
        1);
    for (const Side side : {Side::Left, Side::Right}) {
        const ColumnKey support{side, BodyPart::Support};
        const Symbol* written = symbolAt(*after.edited.column(support), 3000);
        const Symbol* read = symbolAt(*after.back.column(support), 3000);
        REQUIRE(written);
        REQUIRE(read);
        CHECK(written->value == SymbolValue::hold());
        CHECK(sameWriting(*read, *written));
    }
}

TEST_CASE("a step re-planned to travel elsewhere keeps its level where the knee would bend past it",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The PyMO walk's right step at beat 10.75, right_forward/middle, given right/middle: it
    // travels anew and is planted under the hip's path, nearer the hip than the capture's foot
    // was, and the knee bent past 35 degrees for most of it (read right/low). The capture's
    // frames read middle too, so no level was planned; the pelvis now rises as for a step made
    // middle wherever the plan's own knee bend would read another level.
    CHECK(stepReadsBackAsSet("pymo_av8walk_xyz_120fps.bvh", Side::Right, 5160,
                             {Direction::Right, Level::Middle}));
}

TEST_CASE("a foot a gesture carries off a push-off rises over a thirtieth of a second, not a frame",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The PyMO walk (120 fps): the left shin given left_forward/low at beat 12.75, where the
    // capture's foot still pushes off the floor. The foot must not read as on the floor once the
    // gesture moves it; lifted clear of the contact band at once, it rose 0.076 leg in one frame.
    const FootAfterEdit after =
        footAfterSetting("pymo_av8walk_xyz_120fps.bvh", {Side::Left, BodyPart::LowerLeg}, 6120,
                         {Direction::LeftForward, Level::Low});
    double steepest = 0.0;
    for (std::int64_t f = after.frameAt(6120) - 2; f < after.frameAt(6120) + 10; ++f) {
        const auto i = static_cast<std::size_t>(f);
        steepest =
            std::max(steepest, kg::test::lowestOf(after.result[i + 1], after.foot, after.rules) -
                                   kg::test::lowestOf(after.result[i], after.foot, after.rules));
    }
    CHECK(steepest < 0.04 * after.rules.leg);
}

TEST_CASE("a step deleted into a jump leaves the free leg in the sector its gap holds",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The Bandai walk's left step at beat 18.5 deleted: neither foot is on the floor for that
    // beat, a jump, and the pelvis rises on its arc. The left leg's columns are gaps there, the
    // thigh holding place/low. The foot was kept out of the floor's band as if the body had not
    // risen (the rise is added after the legs where no leg is solved): the knee bent for 0.1 leg
    // more and the thigh read forward/low.
    const FootAfterEdit after = footAfterEditOf(
        "bandai2_walk_elderly_004_allpos.bvh", {Side::Left, BodyPart::Support}, 8880,
        [](const ColumnKey& key, const Symbol& step) {
            return Edit{DeleteEdit{key, step.id}};
        },
        0);
    CHECK(readsAsOne(after.back, {Side::Left, BodyPart::Thigh}, 8880, 9360,
                     {Direction::Place, Level::Low}));
}

TEST_CASE("a shin lifted high keeps the unedited thigh in its sector where the foot is lifted",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The Bandai walk's left shin from beat 10.75 given forward/high: the foot comes near the
    // floor at the end of the swing, and solving the leg to lift it out of the contact band
    // turned the thigh the score holds at place/low out of that sector for the symbol's last
    // quarter beat. Turned back (the foot still clear of the band), it reads place/low.
    const ColumnKey thigh{Side::Left, BodyPart::Thigh};
    const FootAfterEdit after =
        footAfterSetting("bandai2_walk_elderly_004_allpos.bvh", {Side::Left, BodyPart::LowerLeg},
                         5160, {Direction::Forward, Level::High});
    CHECK(readsAsOne(after.back, thigh, 5160, 5640, {Direction::Place, Level::Low}));
}

namespace {

// The largest jump of a leg out and back in one frame after the edit (degrees), its frame told.
double legJumpOf(const FootAfterEdit& after) {
    const kg::test::LegJump jump = kg::test::largestLegJump(after.result, after.legs);
    UNSCOPED_INFO("the largest jump: " << jump.degrees << " degrees at frame " << jump.frame);
    return jump.degrees;
}

} // namespace

TEST_CASE("a leg solved to lift its foot for a frame turns back into its sector without a jump",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The PyMO walk's left shin from beat 12.75 given left_forward/low: at frame 799 the foot
    // dips into the contact band, the leg is solved to lift it, and the thigh the solve turned
    // out of its sector was turned well inside it for that frame alone: the leg jumped out and
    // back by 67 degrees. Turned only as far as its label needs, it moves as the capture does
    // (under a degree out of line in any frame).
    const ColumnKey shin{Side::Left, BodyPart::LowerLeg};
    const FootAfterEdit after = footAfterSetting("pymo_av8walk_xyz_120fps.bvh", shin, 6120,
                                                 {Direction::LeftForward, Level::Low});
    CHECK(legJumpOf(after) < 5.0);
    CHECK(kg::test::largestLegJump(after.source, after.legs).degrees < 1.0);
    CHECK(readsAsOne(after.back, shin, 6120, 6360, {Direction::LeftForward, Level::Low}));
}

TEST_CASE("a foot the edited leg carries off the floor is lifted from the first frame it moves",
          "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The PyMO walk's left thigh symbol at beat 9.25 deleted: its gap holds place/low, and the
    // blend into it starts at frame 526 while the capture's foot still rests on the floor. The
    // lift that keeps a carried foot off the floor counted the blend's first frames, still on the
    // capture's direction, as carrying it, and lifted the foot all the way at frame 530 alone
    // (the thigh jumped 25 degrees out and back, and read left/low for a quarter beat). Now a
    // quarter of the way there; what is left (8 degrees) is the lift ending a frame later, when
    // the capture's foot leaves the floor (docs/supports.md, "A leg that jumps for a frame").
    const ColumnKey thigh{Side::Left, BodyPart::Thigh};
    const FootAfterEdit after = footAfterEditOf(
        "pymo_av8walk_xyz_120fps.bvh", thigh, 4440,
        [](const ColumnKey& key, const Symbol& s) -> Edit {
            return DeleteEdit{key, s.id};
        },
        0);
    CHECK(legJumpOf(after) < 10.0);
}

TEST_CASE("a foot over its landing spot comes down from where it is", "[synthesis][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The PyMO walk's right foot from beat 6.5, before its step at frame 420, given
    // left_forward/low: the gesture takes the foot off the capture's path, but at frame 419 it
    // is over its landing spot already (within a frame's travel at the skating speed). It was
    // still raised to the top of the contact band for that frame alone, to come straight down
    // (the leg jumped 13 degrees up and down again); it now lands from where it is.
    const ColumnKey foot{Side::Right, BodyPart::Foot};
    const FootAfterEdit after = footAfterSetting("pymo_av8walk_xyz_120fps.bvh", foot, 3120,
                                                 {Direction::LeftForward, Level::Low});
    CHECK(legJumpOf(after) < 5.0);
}
