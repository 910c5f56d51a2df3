// An edited turn turns the body (issue 13, docs/supports.md section 7 "Turns"): a turn sign of a
// real capture given another amount or sense, synthesized, turns the body by the change about
// its support, keeps it turned afterwards, and notates back.

#include "synthesisfixture.h"
#include "testsupport.h"
#include "weightfigures.h"
#include "weightgenerator.h"

#include "bvh/bvhwriter.h"

#include "notation/columns.h"
#include "notation/scoreedit.h"
#include "notation/supportedits.h"
#include "synthesis/weightsource.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <optional>
#include <sstream>

using namespace kg::core;
using kg::test::Fixture;

namespace {

std::string supportLines(const Score& score) {
    std::ostringstream t;
    for (const ColumnKey& key : supportColumns())
        if (const ScoreColumn* c = score.column(key))
            for (const Symbol& s : c->symbols)
                t << columnKeyText(key) << " " << s.start << "+" << s.duration << " "
                  << valueText(s.value) << "\n";
    return t.str();
}

bool turnDuring(const Score& score, std::int64_t from, std::int64_t to) {
    for (const ColumnKey& key : supportColumns())
        if (const ScoreColumn* c = score.column(key))
            for (const Symbol& s : c->symbols)
                if (s.value.sign == Sign::Turn && s.start < to && s.end() > from)
                    return true;
    return false;
}

bool hasLine(const Score& score, const ColumnKey& key, const Symbol& s) {
    const ScoreColumn* c = score.column(key);
    const Symbol* at = c ? symbolAt(*c, s.start) : nullptr;
    return at && sameWriting(*at, s);
}

// KG_TURN_DIAGNOSE: the support lines written (-) and notated back (+) that differ.
void printDifference(const std::string& what, const std::string& written, const std::string& back) {
    auto lines = [](const std::string& text) {
        std::vector<std::string> out;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
            out.push_back(line);
        return out;
    };
    const std::vector<std::string> a = lines(written), b = lines(back);
    std::printf("%s\n", what.c_str());
    for (const std::string& line : a)
        if (std::ranges::find(b, line) == b.end())
            std::printf("  - %s\n", line.c_str());
    for (const std::string& line : b)
        if (std::ranges::find(a, line) == a.end())
            std::printf("  + %s\n", line.c_str());
}

enum class TurnEdit { Values, Deletes, Inserts };

struct TurnFigures {
    int edits = 0, turnBack = 0, supportsBack = 0, facingAfter = 0, restAfter = 0;
    int sameUpdated = 0; // the editor's update (and its redo) gives a whole synthesis's channels
    int undone = 0;      // its undo gives the capture back bit for bit
    double drift = 0;    // legs: the most a foot on the floor through the turn moved beyond the
                         // source foot (the middle of the one it turns on, the ankle of another)
};

// What the drift of feet is measured on: the leg's length, and per foot its ankle and tip.
struct FeetOf {
    double leg = 0;
    std::array<int, 2> ankle{}, tip{};
};

FeetOf feetOf(const Clip& clip, const JointMapping& mapping) {
    const ResolvedMapping resolved = resolveMapping(mapping, clip).value();
    const kg::test::FootPoints points = kg::test::footPoints(clip, resolved);
    const auto rest = kg::test::positions(clip).front();
    FeetOf out;
    for (const ResolvedMapping::Segment& s : resolved.segments)
        if (s.column.side == Side::Left &&
            (s.column.part == BodyPart::Thigh || s.column.part == BodyPart::LowerLeg))
            out.leg += glm::length(rest[static_cast<std::size_t>(s.distal)] -
                                   rest[static_cast<std::size_t>(s.proximal)]);
    for (std::size_t side = 0; side < 2; ++side) {
        const std::vector<int>& p = points.points[side];
        out.ankle[side] = out.tip[side] = p.front();
        for (int n : p)
            if (glm::length(rest[static_cast<std::size_t>(n)] -
                            rest[static_cast<std::size_t>(p.front())]) >
                glm::length(rest[static_cast<std::size_t>(out.tip[side])] -
                            rest[static_cast<std::size_t>(p.front())]))
                out.tip[side] = n;
    }
    return out;
}

// How far (horizontally, in legs) the foot moves over frames [from, to) beyond how far the
// source's does: for the one a turn pivots on, the point between its ankle and tip that moves
// least (it swivels about a point of itself), else the ankle.
double driftBeyondSource(const kg::test::Positions& result, const kg::test::Positions& source,
                         const FeetOf& feet, std::size_t side, bool pivot, std::int64_t from,
                         std::int64_t to, const glm::dvec3& up) {
    auto drift = [&](const kg::test::Positions& p, double along) {
        auto point = [&](std::int64_t f) {
            const auto& frame = p[static_cast<std::size_t>(f)];
            const glm::dvec3 ankle = frame[static_cast<std::size_t>(feet.ankle[side])];
            return ankle + along * (frame[static_cast<std::size_t>(feet.tip[side])] - ankle);
        };
        double most = 0;
        for (std::int64_t f = from + 1; f < to; ++f) {
            const glm::dvec3 d = point(f) - point(from);
            most = std::max(most, glm::length(d - up * glm::dot(d, up)));
        }
        return most;
    };
    double least = 1e300;
    for (int k = 0; k <= (pivot ? 100 : 0); ++k)
        least = std::min(least, std::max(0.0, drift(result, k / 100.0) - drift(source, k / 100.0)));
    return least / feet.leg;
}

// Every turn sign of the notation given two other values (two eighths more, the other sense), or
// deleted, each synthesized and notated back.
TurnFigures changeEveryTurn(const std::string& name, const Clip& clip, const Score& notation,
                            Synthesizer& synthesizer,
                            const std::function<Score(const Clip&)>& notate, TurnEdit kind) {
    const bool diagnose = std::getenv("KG_TURN_DIAGNOSE") != nullptr;
    const FeetOf feet = feetOf(clip, notation.mapping);
    const kg::test::Positions source = kg::test::positions(clip);
    const glm::dvec3 up = RoomAxes(notation.mapping.up).up;
    TurnFigures figures;
    for (const ColumnKey& key : supportColumns()) {
        const ScoreColumn* column = notation.column(key);
        for (const Symbol& turn : column ? column->symbols : std::vector<Symbol>{}) {
            // Turns given other values or deleted; holds of half a beat or more on one foot given
            // a quarter turn (a turn inserted; where the other foot stands too, the turn is on
            // both and written across both columns).
            const bool inserts = kind == TurnEdit::Inserts;
            if (inserts ? turn.value.sign != Sign::Hold || key.side == Side::Centre ||
                              2 * turn.duration < kTicksPerBeat
                        : turn.value.sign != Sign::Turn)
                continue;
            const int n = turn.value.turnEighths;
            std::vector<std::optional<SymbolValue>> values = {std::nullopt};
            if (kind == TurnEdit::Values)
                values = {SymbolValue::turn(n + 2, turn.value.clockwise),
                          SymbolValue::turn(n, !turn.value.clockwise)};
            if (inserts)
                values = {SymbolValue::turn(2, true)};
            for (const std::optional<SymbolValue>& value : values) {
                const Edit edit = value ? Edit{SetValueEdit{key, turn.id, *value}}
                                        : Edit{DeleteEdit{key, turn.id}};
                Score edited = notation;
                // As the editor applies it (keeping the weight), updates the synthesis (one
                // column at a time, the supports first), and as a whole: the same channels.
                Result<std::vector<Edit>> expanded = editsKeepingWeight(edited, edit);
                if (!expanded)
                    continue; // a delete that would leave nothing to stand on
                std::map<ColumnKey, EditSpan> spans;
                for (const Edit& e : *expanded) {
                    const EditSpan span = editSpan(edited, e);
                    auto [it, fresh] = spans.try_emplace(span.column, span);
                    it->second.begin = std::min(it->second.begin, span.begin);
                    it->second.end = std::max(it->second.end, span.end);
                    REQUIRE(applyEdit(edited, e).ok());
                }
                REQUIRE(synthesizer.synthesize(notation).ok());
                for (bool supports : {true, false})
                    for (const auto& [spanned, span] : spans)
                        if ((spanned.part == BodyPart::Support) == supports)
                            REQUIRE(synthesizer.update(edited, spanned, span.begin, span.end).ok());
                const std::vector<double> updated = synthesizer.frames();
                // Undone and redone as the editor does it (the same updates back to the
                // source's score and forth): undone, every channel of the capture back, bit for
                // bit; redone, the edit's channels again.
                auto updateTo = [&](const Score& score) {
                    for (bool supports : {true, false})
                        for (const auto& [spanned, span] : spans)
                            if ((spanned.part == BodyPart::Support) == supports)
                                REQUIRE(
                                    synthesizer.update(score, spanned, span.begin, span.end).ok());
                };
                updateTo(notation);
                figures.undone += synthesizer.frames() == clip.frames ? 1 : 0;
                updateTo(edited);
                const bool redone = synthesizer.frames() == updated;
                synthesizer.forgetBlends();
                REQUIRE(synthesizer.synthesize(edited).ok());
                figures.sameUpdated += redone && updated == synthesizer.frames() ? 1 : 0;
                const Clip result = synthesizer.clip();
                const Score back = notate(result);
                ++figures.edits;
                Symbol wanted = turn;
                wanted.value = value.value_or(turn.value);
                // A deleted turn: no turn sign where it was.
                const bool turnBack =
                    value
                        ? hasLine(back, key, wanted) ||
                              (inserts && hasLine(back, {Side::Centre, BodyPart::Support}, wanted))
                        : !turnDuring(back, turn.start, turn.end());
                const bool supportsBack = supportLines(back) == supportLines(edited);
                figures.turnBack += turnBack ? 1 : 0;
                figures.supportsBack += supportsBack ? 1 : 0;
                // At the end, the source's facing turned by the change, and only the body's
                // position and turn (the root's channels) differ from the source.
                const int change =
                    (value ? (value->clockwise ? -value->turnEighths : value->turnEighths) : 0) -
                    (turn.value.clockwise ? -n : n); // a hold's n is 0
                const std::size_t last = back.facing.size() - 1;
                figures.facingAfter +=
                    (notation.facing[last] + change + 64) % 8 == back.facing[last] ? 1 : 0;
                const std::size_t stride = clip.channelCount();
                const std::size_t rootChannels = clip.nodes.front().channels.size();
                // (Where the clip ends within the frames the weight is planned over, 4 beats
                // after the turn or to the end of a support a foot stands in past them, the legs
                // may be solved there: not counted.)
                const bool planned =
                    turn.end() + 5 * kTicksPerBeat >= notation.endTick() ||
                    synthesizer.plannedUntil() >= static_cast<std::int64_t>(clip.frameCount);
                figures.restAfter +=
                    planned || std::equal(clip.frames.end() - static_cast<long>(stride) +
                                              static_cast<long>(rootChannels),
                                          clip.frames.end(),
                                          result.frames.end() - static_cast<long>(stride) +
                                              static_cast<long>(rootChannels))
                        ? 1
                        : 0;
                // Feet on the floor all through a turn on one foot stay there: that one swivels
                // about a point of itself, the other stands where it stood. (On both feet, the
                // body turns with them about the point between them: a sign across both, or an
                // inserted turn while both feet stand.)
                const kg::test::Positions moved = kg::test::positions(result);
                const std::int64_t from = firstFrameAt(turn.start, notation.settings);
                const std::int64_t to = firstFrameAt(turn.end(), notation.settings);
                std::array<bool, 2> through{};
                for (std::size_t side = 0; side < 2; ++side)
                    through[side] = std::ranges::any_of(
                        kg::test::supportTicks(edited, side == 0 ? Side::Left : Side::Right),
                        [&](const auto& t) {
                            return t.first <= turn.start && t.second >= turn.end();
                        });
                const bool together =
                    key.side == Side::Centre || (inserts && through[0] && through[1]);
                for (std::size_t side = 0; side < 2; ++side)
                    if (through[side] && !together)
                        figures.drift = std::max(
                            figures.drift,
                            driftBeyondSource(moved, source, feet, side,
                                              key.side == (side == 0 ? Side::Left : Side::Right),
                                              from, to, up));
                if (diagnose && !supportsBack)
                    printDifference(name + ": " + columnKeyText(key) + " " +
                                        std::to_string(turn.start) + " " + valueText(turn.value) +
                                        " -> " + (value ? valueText(*value) : "deleted") +
                                        (turnBack ? " (the turn back)" : ""),
                                    supportLines(edited), supportLines(back));
            }
        }
    }
    return figures;
}

// The figures summed over several choreographies.
TurnFigures& operator+=(TurnFigures& a, const TurnFigures& b) {
    a.edits += b.edits;
    a.turnBack += b.turnBack;
    a.supportsBack += b.supportsBack;
    a.facingAfter += b.facingAfter;
    a.restAfter += b.restAfter;
    a.sameUpdated += b.sameUpdated;
    a.undone += b.undone;
    a.drift = std::max(a.drift, b.drift);
    return a;
}

std::string report(const std::string& name, const TurnFigures& f, TurnEdit kind) {
    std::ostringstream t;
    t << name << ": " << f.edits
      << (kind == TurnEdit::Values    ? " turns given another amount or sense"
          : kind == TurnEdit::Deletes ? " turns deleted"
                                      : " holds given a quarter turn")
      << "; the turn (or for a deleted one, none) notated back there in " << f.turnBack
      << ", every support line back in " << f.supportsBack
      << ", the facing at the end turned by the change in " << f.facingAfter
      << ", only the root's channels changed at the end in " << f.restAfter
      << ", the editor's update (and redo) as a whole synthesis in " << f.sameUpdated
      << ", undone to the capture bit for bit in " << f.undone
      << "; a foot on the floor through a turn on one foot moved at most " << f.drift
      << " leg beyond the source's";
    return t.str();
}

// What holds for every turn edit: the facing, the later frames, the editor's update and undo.
void checkEveryEdit(const TurnFigures& f) {
    CHECK(f.edits > 0);
    CHECK(f.facingAfter == f.edits);
    CHECK(f.restAfter == f.edits);
    CHECK(f.sameUpdated == f.edits);
    CHECK(f.undone == f.edits);
}

void onRealCaptures(TurnEdit kind) {
    if (kg::test::sharedPath("bvh").empty())
        return;
    for (const std::string name : {"pymo_av8walk_xyz_120fps.bvh", "cmu31_01_01_hops_zyx.bvh",
                                   "bandai1_dance_short_allpos_sci.bvh",
                                   "mocapbank_19j_zxy_crlf.bvh", "video2bvh_cxk_zup_spaces.bvh"}) {
        Fixture fx(kg::test::sharedPath("bvh/" + name));
        const TurnFigures figures = changeEveryTurn(
            name, fx.clip, fx.notation, *fx.synthesizer,
            [&](const Clip& c) { return fx.notate(c); }, kind);
        WARN(report(name, figures, kind));
        checkEveryEdit(figures);
    }
}

} // namespace

TEST_CASE("a turn given another amount or sense turns the body and notates back",
          "[synthesis][turns][shared]") {
    onRealCaptures(TurnEdit::Values);
}

TEST_CASE("a deleted turn leaves the body facing as before it", "[synthesis][turns][shared]") {
    onRealCaptures(TurnEdit::Deletes);
}

TEST_CASE("a hold given a turn turns the body", "[synthesis][turns][shared]") {
    onRealCaptures(TurnEdit::Inserts);
}

TEST_CASE("a generated pivot given another amount or sense, deleted or inserted, notates back",
          "[synthesis][turns][groundtruth]") {
    using kg::test::Family;
    const std::vector<kg::test::GeneratorSpec> specs = {
        {Family::Cmu, {2, 1, 0}, UpAxis::Y, 120, 4800, 0, 0, 21},
        {Family::Mixamo, {0, 1, 2}, UpAxis::Y, 30, 1200, 0, 0, 22},
        {Family::Bandai, {2, 0, 1}, UpAxis::Z, 120, 4800, 0, 0, 23},
    };
    std::array<TurnFigures, 3> all; // by kind
    const std::array<TurnEdit, 3> kinds = {TurnEdit::Values, TurnEdit::Deletes, TurnEdit::Inserts};
    for (std::uint64_t k = 0; k < 4; ++k)
        for (kg::test::GeneratorSpec spec : specs) {
            spec.seed += 100 * k;
            const NotationSettings settings = NotationSettings::defaultsFor(1.0 / spec.fps);
            Clip clip = kg::test::performWeight(spec, kg::test::randomWeight(spec, settings));
            clip = readBvhText(writeBvhText(clip), "generated.bvh").value();
            const Skeleton skeleton = compileSkeleton(clip).value();
            const JointMapping mapping = suggestMapping(clip).mapping;
            auto notate = [&](const Clip& c) {
                const Skeleton sk = compileSkeleton(c).value();
                return NotatorJob{&c, &sk, &mapping, settings, {}, {}}.run().value();
            };
            const Score notation = notate(clip);
            auto synthesizer =
                Synthesizer::create({&clip, &skeleton, &notation, &ConversionTemplate::standard()})
                    .value();
            for (std::size_t i = 0; i < kinds.size(); ++i)
                all[i] += changeEveryTurn("seed " + std::to_string(spec.seed), clip, notation,
                                          *synthesizer, notate, kinds[i]);
        }
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        WARN(report("generated", all[i], kinds[i]));
        checkEveryEdit(all[i]);
    }
    // A pivot on a generated body (the other foot free, or in the air), given another amount
    // or sense: written back as edited.
    CHECK(all[0].supportsBack * 100 >= 95 * all[0].edits);
    CHECK(all[0].drift < 0.01);
    // A hold given a turn: while both feet stand, each swivels in place (a foot that stands
    // through the turn went round the point between the feet by up to 0.26 leg when the body
    // turned on both with the feet).
    CHECK(all[2].drift < 0.02);
}

TEST_CASE("a turn on a foot goes round the point the capture's foot swivelled about",
          "[synthesis][turns]") {
    // A foot 0.25 long lying along z, turning 90 degrees about the point 0.7 of the way from its
    // ankle to its tip over 30 frames (a swivel on the ball), with 10 still frames either side.
    const glm::dvec3 up(0, 1, 0);
    const double share = 0.7;
    const glm::dvec3 pivot(0.3, 0.0, 0.7 * 0.25);
    FootTrack foot;
    for (int f = 0; f < 50; ++f) {
        const double turned = std::clamp(f - 10, 0, 30) / 30.0 * 90.0;
        const glm::dmat3 r = glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(turned), up));
        foot.ankle.emplace_back(pivot + r * (glm::dvec3(0.3, 0.0, 0.0) - pivot));
        foot.toe.emplace_back(pivot + r * (glm::dvec3(0.3, 0.0, 0.25) - pivot));
    }
    std::vector<char> contact(50, 1);
    const FootSwivel swivel = footSwivel(foot, contact, 0, 50, up);
    CHECK(swivel.pivot == Approx(share).margin(1e-4));
    CHECK(swivel.degrees == Approx(90.0).margin(1e-3));
    // Over the still frames alone there is no turn to tell the point by: the foot's middle.
    CHECK(footSwivel(foot, contact, 40, 50, up).pivot == 0.5f);
    // Frames off the floor do not count: turning in the air, the foot has no pivot.
    std::fill(contact.begin() + 5, contact.begin() + 45, 0);
    CHECK(footSwivel(foot, contact, 0, 50, up).pivot == 0.5f);
}

TEST_CASE("a hold given a turn on a swaying capture notates back as that turn",
          "[synthesis][turns][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // The CMU hops stand on both feet for the first 3.75 beats, swaying. The right foot's hold
    // given a quarter turn clockwise turns the body on both feet: written back across both
    // columns over the hold's ticks. (When the inserted turn crossed the notator's 5-degree band
    // about its end direction as slowly as elsewhere, the sway ended it a grid step early.)
    Fixture fx(kg::test::sharedPath("bvh/cmu31_01_01_hops_zyx.bvh"));
    const ColumnKey right{Side::Right, BodyPart::Support};
    Score edited = fx.notation;
    const Symbol* hold = symbolAt(*edited.column(right), 0);
    REQUIRE(hold);
    REQUIRE(hold->value.sign == Sign::Hold);
    const std::int64_t end = hold->end();
    const std::vector<Edit> edits =
        editsKeepingWeight(edited, SetValueEdit{right, hold->id, SymbolValue::turn(2, true)})
            .value();
    for (const Edit& e : edits)
        REQUIRE(applyEdit(edited, e).ok());
    REQUIRE(fx.synthesizer->synthesize(edited).ok());
    const Score back = fx.notate(fx.synthesizer->clip());
    const Symbol* turn = symbolAt(*back.column({Side::Centre, BodyPart::Support}), 0);
    REQUIRE(turn);
    CHECK(valueText(turn->value) == "turn/cw/2");
    CHECK(turn->start == 0);
    CHECK(turn->end() == end);
}
