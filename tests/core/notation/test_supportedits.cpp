// Edits keep the weight consistent (docs/supports.md): a gesture freeing a supporting leg cuts
// its supports, or is refused when nothing else would carry the weight; a support written over
// a leg's gestures empties them.

#include "testsupport.h"

#include "bvh/bvhreader.h"
#include "bvh/skeleton.h"
#include "mapping/mappingsuggest.h"
#include "notate/notator.h"
#include "notation/supportedits.h"
#include "notation/supportspans.h"

#include <algorithm>

using namespace kg::core;

namespace {

Score notated(const std::string& path) {
    const Clip clip = readBvhFile(path).value();
    const Skeleton skeleton = compileSkeleton(clip).value();
    const JointMapping mapping = suggestMapping(clip).mapping;
    return NotatorJob{.clip = &clip,
                      .skeleton = &skeleton,
                      .mapping = &mapping,
                      .settings = NotationSettings::defaultsFor(clip.frameTime)}
        .run()
        .value();
}

const ColumnKey kLeftThigh{Side::Left, BodyPart::Thigh};
const ColumnKey kLeftSupport{Side::Left, BodyPart::Support};

// No leg gesture overlaps a tick at which its leg supports.
bool weightConsistent(const Score& score) {
    for (Side side : {Side::Left, Side::Right}) {
        const std::vector<TickSpan> spans = supportedSpans(score, side);
        for (const ScoreColumn& column : score.columns)
            if (column.key.side == side && isLegGesture(column.key))
                for (const Symbol& s : column.symbols)
                    if (coversAny(spans, s.start, s.end()))
                        return false;
    }
    return true;
}

} // namespace

TEST_CASE("a gesture written where a leg supports frees it while the other foot stands",
          "[supports][edit]") {
    Score score = notated(std::string(KG_SOURCE_DIR) + "/resources/sample/kinetograph_sample.bvh");
    const Score before = score;
    REQUIRE(weightConsistent(score));
    // The sample stands on both feet (holds) through its first bars.
    REQUIRE(coversAll(supportedSpans(score, Side::Right), 480, 960));
    REQUIRE_FALSE(symbolAt(*score.column(kLeftThigh), 480));
    const Edit lift =
        InsertEdit{kLeftThigh, {0, 480, 480, {Direction::Forward, Level::Middle}, std::nullopt}};
    Result<std::vector<Edit>> inverses = applyKeepingWeight(score, lift);
    REQUIRE(inverses.ok());
    CHECK(weightConsistent(score));
    // The left foot's hold is cut around the gesture: before it, and after it again.
    CHECK(symbolAt(*score.column(kLeftSupport), 479));
    CHECK_FALSE(symbolAt(*score.column(kLeftSupport), 480));
    CHECK_FALSE(symbolAt(*score.column(kLeftSupport), 959));
    CHECK(symbolAt(*score.column(kLeftSupport), 960));
    CHECK(symbolAt(*score.column(kLeftThigh), 480)->value ==
          SymbolValue{Direction::Forward, Level::Middle});
    // Undone in order, the score is as it was.
    for (const Edit& inverse : *inverses)
        REQUIRE(applyEdit(score, inverse).ok());
    score.nextId = before.nextId;
    CHECK(score == before);
}

TEST_CASE("a gesture that would leave no foot on the floor is refused and changes nothing",
          "[supports][edit]") {
    const std::string path = kg::test::sharedPath("bvh/pymo_av8walk_xyz_120fps.bvh");
    if (path.empty())
        return;
    Score score = notated(path);
    const Score before = score;
    // Beat 2.5 of the walk: the left leg supports, the right one swings.
    REQUIRE(coversAny(supportedSpans(score, Side::Left), 1200, 1320));
    REQUIRE_FALSE(coversAll(supportedSpans(score, Side::Right), 1200, 1320));
    Result<std::vector<Edit>> refused = applyKeepingWeight(
        score,
        InsertEdit{kLeftThigh, {0, 1200, 120, {Direction::Forward, Level::Middle}, std::nullopt}});
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error().message ==
          "a gesture of the left leg from beat 2.5 to 2.75 frees it, but the right foot is not on "
          "the floor all that time: nothing would carry the weight (write a step or a hold for "
          "the right foot first)");
    CHECK(score == before);
}

TEST_CASE("a support written over a leg's gestures empties them", "[supports][edit]") {
    const std::string path = kg::test::sharedPath("bvh/pymo_av8walk_xyz_120fps.bvh");
    if (path.empty())
        return;
    Score score = notated(path);
    // Somewhere the left leg swings: a hold written there puts the foot down.
    const Symbol swing = score.column(kLeftThigh)->symbols.at(1);
    REQUIRE(applyKeepingWeight(score, InsertEdit{kLeftSupport,
                                                 {0, swing.start, swing.duration,
                                                  SymbolValue::hold(), std::nullopt}})
                .ok());
    CHECK(weightConsistent(score));
    CHECK_FALSE(symbolAt(*score.column(kLeftThigh), swing.start));
    CHECK(symbolAt(*score.column(kLeftSupport), swing.start)->value == SymbolValue::hold());
}

namespace {

// A step (a direction symbol) of one foot that lasts past a step of the other or lands inside
// one: what the notation never writes.
bool stepsOverlap(const Score& score) {
    const ScoreColumn* left = score.column({Side::Left, BodyPart::Support});
    const ScoreColumn* right = score.column({Side::Right, BodyPart::Support});
    if (!left || !right)
        return false;
    for (const Symbol& a : left->symbols)
        for (const Symbol& b : right->symbols)
            if (a.value.isDirection() && b.value.isDirection() && a.start != b.start &&
                a.start < b.end() && b.start < a.end())
                return true;
    return false;
}

} // namespace

TEST_CASE("a step never lasts past the other foot's next step: the edit is refused",
          "[supports][edit]") {
    // Notated captures never hold such a pair (a step ends at the next touch-down of either
    // foot), so the rule refuses no edit of a score as notated.
    for (const char* file :
         {"bvh/pymo_av8walk_xyz_120fps.bvh", "bvh/bandai2_walk_elderly_004_allpos.bvh",
          "bvh/cmu31_01_01_hops_zyx.bvh", "bvh/mocapbank_19j_zxy_crlf.bvh"}) {
        INFO(file);
        const std::string path = kg::test::sharedPath(file);
        if (path.empty())
            return;
        CHECK_FALSE(stepsOverlap(notated(path)));
    }
    const std::string walk = kg::test::sharedPath("bvh/pymo_av8walk_xyz_120fps.bvh");
    if (walk.empty())
        return;
    Score score = notated(walk);
    const Score before = score;
    // The left foot's first step after the start, and the right foot's next one.
    const ColumnKey rightSupport{Side::Right, BodyPart::Support};
    const Symbol* step = nullptr;
    for (const Symbol& s : score.column(kLeftSupport)->symbols)
        if (!step && s.start > 0 && s.value.isDirection())
            step = &s;
    REQUIRE(step);
    const Symbol* next = nullptr;
    for (const Symbol& s : score.column(rightSupport)->symbols)
        if (!next && s.start >= step->end() && s.value.isDirection())
            next = &s;
    REQUIRE(next);
    REQUIRE(next->start == step->end()); // a walk: the right foot lands as the left step ends
    // Stretched over the right foot's step: refused, saying where it must end.
    Result<std::vector<Edit>> stretched = applyKeepingWeight(
        score, ResizeEdit{kLeftSupport, step->id, step->start, step->duration + 120});
    REQUIRE_FALSE(stretched.ok());
    CHECK(stretched.error().message.find("would last past the right foot's step at beat") !=
          std::string::npos);
    CHECK(score == before);
    // Moved to land inside it: refused too.
    Result<std::vector<Edit>> moved =
        applyKeepingWeight(score, MoveEdit{kLeftSupport, step->id, next->start + 60 - step->start});
    REQUIRE_FALSE(moved.ok());
    CHECK(score == before);
    // Shortened, or both feet landing together: written as they will notate back.
    CHECK(applyKeepingWeight(score,
                             ResizeEdit{kLeftSupport, step->id, step->start, step->duration - 120})
              .ok());
}

namespace {

// The ticks of [from, to) at which no foot supports (a jump, for the notation).
std::int64_t ticksInTheAir(const Score& score, std::int64_t from, std::int64_t to) {
    std::int64_t air = 0;
    const std::vector<TickSpan> left = supportedSpans(score, Side::Left);
    const std::vector<TickSpan> right = supportedSpans(score, Side::Right);
    for (std::int64_t t = from; t < to; t += 8)
        air += coversAny(left, t, t + 1) || coversAny(right, t, t + 1) ? 0 : 8;
    return air;
}

} // namespace

TEST_CASE("a step of a walk moved moves its touch-down and keeps the weight on a foot",
          "[supports][edit]") {
    const std::string walk = kg::test::sharedPath("bvh/pymo_av8walk_xyz_120fps.bvh");
    if (walk.empty())
        return;
    const Score notatedWalk = notated(walk);
    const ColumnKey rightSupport{Side::Right, BodyPart::Support};
    // A left step in the middle of the walk, the right steps before and after it.
    const std::vector<Symbol>& left = notatedWalk.column(kLeftSupport)->symbols;
    const Symbol step =
        *std::find_if(left.begin() + static_cast<std::ptrdiff_t>(left.size() / 2), left.end(),
                      [](const Symbol& s) { return s.value.isDirection() && s.duration >= 240; });
    const Symbol* before = nullptr;
    const Symbol* after = nullptr;
    for (const Symbol& s : notatedWalk.column(rightSupport)->symbols) {
        if (s.value.isDirection() && s.end() == step.start)
            before = &s;
        if (s.value.isDirection() && s.start == step.end())
            after = &s;
    }
    REQUIRE(before); // a walk: the weight goes from the right foot to the left and back
    REQUIRE(after);
    // The right foot's turn after its step (the walker turning on it as it pushes off): held
    // longer, the step takes that time, and the turn moves on with the step's end.
    const Symbol* pivot = symbolAt(*notatedWalk.column(rightSupport), before->end());
    REQUIRE(pivot);
    REQUIRE(pivot->value.sign == Sign::Turn);
    const std::int64_t air = ticksInTheAir(notatedWalk, before->start, after->end());
    for (std::int64_t delta : {-120, -60, 60, 120}) {
        INFO("moved by " << delta << " ticks");
        Score score = notatedWalk;
        Result<std::vector<Edit>> inverses =
            applyKeepingWeight(score, MoveEdit{kLeftSupport, step.id, delta});
        REQUIRE(inverses.ok());
        const Symbol* moved = findSymbol(*score.column(kLeftSupport), step.id);
        REQUIRE(moved);
        // It lands later or earlier, and still ends where the right foot lands next.
        CHECK(moved->start == step.start + delta);
        CHECK(moved->end() == after->start);
        // The right foot's step before it ends where it lands now: shortened, or held longer.
        const Symbol* handed = findSymbol(*score.column(rightSupport), before->id);
        REQUIRE(handed);
        CHECK(handed->end() == moved->start);
        const Symbol* turned = findSymbol(*score.column(rightSupport), pivot->id);
        REQUIRE(turned); // not lost
        CHECK(turned->value == pivot->value);
        CHECK(turned->start == std::max(pivot->start, handed->end()));
        CHECK_FALSE(stepsOverlap(score));
        CHECK(weightConsistent(score));
        CHECK(ticksInTheAir(score, before->start, after->end()) == air);
        // One undo step gives the walk back.
        for (const Edit& inverse : *inverses)
            REQUIRE(applyEdit(score, inverse).ok());
        CHECK(score == notatedWalk);
    }
    // Dragging its start is the same retiming; its end stays.
    Score dragged = notatedWalk;
    REQUIRE(applyKeepingWeight(
                dragged, ResizeEdit{kLeftSupport, step.id, step.start + 120, step.duration - 120})
                .ok());
    CHECK(findSymbol(*dragged.column(rightSupport), before->id)->end() == step.start + 120);
    // A touch-down moved past the other foot's is refused, saying so, and nothing changes.
    Score past = notatedWalk;
    Result<std::vector<Edit>> refused =
        applyKeepingWeight(past, MoveEdit{kLeftSupport, step.id, before->start - step.start - 60});
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error().message.find("would pass the right foot's step at beat") !=
          std::string::npos);
    CHECK(past == notatedWalk);
}

TEST_CASE("across both support columns only a turn is written: a step or hold there is refused",
          "[supports][edit]") {
    Score score = notated(std::string(KG_SOURCE_DIR) + "/resources/sample/kinetograph_sample.bvh");
    const Score before = score;
    const ColumnKey both{Side::Centre, BodyPart::Support};
    for (const SymbolValue value :
         {SymbolValue{Direction::Forward, Level::Middle}, SymbolValue::hold()}) {
        const Edit step = InsertEdit{both, {0, 960, 240, value, std::nullopt}};
        Result<std::vector<Edit>> refused = applyKeepingWeight(score, step);
        REQUIRE_FALSE(refused.ok());
        CHECK(refused.error().message.find("in each foot's column") != std::string::npos);
        CHECK(score == before);
    }
    // A turn on both feet is written there as before.
    const Edit turn = InsertEdit{both, {0, 960, 240, SymbolValue::turn(2, true), std::nullopt}};
    REQUIRE(applyKeepingWeight(score, turn).ok());
    const Symbol* written = symbolAt(*score.column(both), 960);
    REQUIRE(written);
    // And a turn there cannot be made a step.
    const Score withTurn = score;
    CHECK_FALSE(
        applyKeepingWeight(score, SetValueEdit{both, written->id, {Direction::Left, Level::Low}})
            .ok());
    CHECK(score == withTurn);
}

TEST_CASE("a step needs its foot to come down: at the start or right after its hold or step, "
          "refused",
          "[supports][edit]") {
    // The sample stands on both feet from the start (holds to beat 11.75), turns on both, steps
    // in place at beat 13.75, and turns on the left foot at beat 18.5 before holding on it.
    Score score = notated(std::string(KG_SOURCE_DIR) + "/resources/sample/kinetograph_sample.bvh");
    const ScoreColumn& left = *score.column(kLeftSupport);
    auto idAt = [&](std::int64_t tick) { return symbolAt(left, tick)->id; };
    REQUIRE(symbolAt(left, 0)->value == SymbolValue::hold());
    REQUIRE(symbolAt(left, 8880)->value.sign == Sign::Turn);
    REQUIRE(symbolAt(left, 9000)->value == SymbolValue::hold());
    const Score before = score;
    const SymbolValue step{Direction::Forward, Level::Middle};
    // The first hold given a step: the starting position shows the weight at frame 0, and no
    // step is read there.
    Result<std::vector<Edit>> first =
        applyKeepingWeight(score, SetValueEdit{kLeftSupport, idAt(0), step});
    REQUIRE_FALSE(first);
    CHECK_THAT(first.error().message, Catch::Matchers::Contains("starting position"));
    // The hold after the turn on the left foot given a step: the foot is on the floor already.
    Result<std::vector<Edit>> afterTurn =
        applyKeepingWeight(score, SetValueEdit{kLeftSupport, idAt(9000), step});
    REQUIRE_FALSE(afterTurn);
    CHECK_THAT(afterTurn.error().message, Catch::Matchers::Contains("follows its turn"));
    // The turn itself, right after the left foot's place step, given a step: the foot stays down
    // from that step through the turn, so no step is read there either.
    REQUIRE(symbolAt(left, 8640)->value.isDirection());
    Result<std::vector<Edit>> turnToStep =
        applyKeepingWeight(score, SetValueEdit{kLeftSupport, idAt(8880), step});
    REQUIRE_FALSE(turnToStep);
    CHECK_THAT(turnToStep.error().message, Catch::Matchers::Contains("follows its step") &&
                                               Catch::Matchers::Contains("keep the turn"));
    CHECK(score.columns == before.columns);
    // The first hold shortened to beat 11.25: a step inserted where it ends is refused, one a
    // quarter beat later (the foot in the air between) is written.
    REQUIRE(applyKeepingWeight(score, ResizeEdit{kLeftSupport, idAt(0), 0, 5400}));
    Result<std::vector<Edit>> atHoldEnd =
        applyKeepingWeight(score, InsertEdit{kLeftSupport, {0, 5400, 240, step, std::nullopt}});
    REQUIRE_FALSE(atHoldEnd);
    CHECK_THAT(atHoldEnd.error().message, Catch::Matchers::Contains("follows its hold"));
    CHECK(applyKeepingWeight(score, InsertEdit{kLeftSupport, {0, 5520, 120, step, std::nullopt}}));
    CHECK(symbolAt(*score.column(kLeftSupport), 5520)->value == step);
    // Another step right after that one: the foot is still down, so no touch-down is read there.
    const Score withStep = score;
    Result<std::vector<Edit>> afterStep =
        applyKeepingWeight(score, InsertEdit{kLeftSupport, {0, 5640, 120, step, std::nullopt}});
    REQUIRE_FALSE(afterStep);
    CHECK_THAT(afterStep.error().message, Catch::Matchers::Contains("follows its step") &&
                                              Catch::Matchers::Contains("let the step before"));
    CHECK(score.columns == withStep.columns);
}

TEST_CASE("a hold never stands where a turn on both feet does: refused inside it, cut under one",
          "[supports][edit][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    // Mocapbank holds on both feet from the start to beat 7.5, where it turns on both feet.
    Score score = notated(kg::test::sharedPath("bvh/mocapbank_19j_zxy_crlf.bvh"));
    const ColumnKey both{Side::Centre, BodyPart::Support};
    const Symbol* hold = symbolAt(*score.column(kLeftSupport), 0);
    const Symbol* turn = symbolAt(*score.column(both), 3600);
    REQUIRE(hold);
    REQUIRE(hold->value.sign == Sign::Hold);
    REQUIRE(hold->end() == 3600);
    REQUIRE(turn);
    REQUIRE(turn->value.sign == Sign::Turn);
    // The hold moved half a beat later would stand inside the turn: refused, nothing changed (it
    // read back as ending where the turn starts).
    const Score before = score;
    Result<std::vector<Edit>> refused =
        applyKeepingWeight(score, MoveEdit{kLeftSupport, hold->id, 240});
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error().message.find("cannot hold inside it") != std::string::npos);
    CHECK(score == before);
    // The turn moved half a beat earlier: both feet's holds end where it now starts.
    REQUIRE(applyKeepingWeight(score, MoveEdit{both, turn->id, -240}).ok());
    for (Side side : {Side::Left, Side::Right}) {
        const Symbol* cut = symbolAt(*score.column({side, BodyPart::Support}), 0);
        REQUIRE(cut);
        CHECK(cut->end() == 3360);
    }
}
