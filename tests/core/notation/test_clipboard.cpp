// Copy and paste of symbols: relative times, replacing what lies under the paste, the same-side
// rule, cutting at the end of the motion, and the clipboard text.

#include "notation/scoreclipboard.h"

#include "testsupport.h"

using namespace kg::core;

namespace {

const ColumnKey kLeftArm{Side::Left, BodyPart::UpperArm};
const ColumnKey kLeftHand{Side::Left, BodyPart::Hand};
const ColumnKey kRightArm{Side::Right, BodyPart::UpperArm};
const SymbolValue kForwardHigh{Direction::Forward, Level::High};
const SymbolValue kLeftLow{Direction::Left, Level::Low};

// 8 beats (3840 ticks); the left arm has four one-beat symbols at beats 0, 2, 4, 6.
Score scoreWithSymbols() {
    Score score;
    score.source.frames = 480; // 60 frames per beat
    for (ColumnKey key : {kLeftArm, kLeftHand, kRightArm})
        score.columns.push_back({key, {}});
    for (int i = 0; i < 4; ++i)
        REQUIRE(applyEdit(score, InsertEdit{kLeftArm, {0, i * 960, 480, kForwardHigh, {}}}));
    return score;
}

} // namespace

TEST_CASE("copied symbols keep their times relative to the first", "[clipboard]") {
    Score score = scoreWithSymbols();
    const auto& arm = score.column(kLeftArm)->symbols;
    const std::vector<CopiedSymbol> copied =
        copySymbols(score, {{kLeftArm, arm[2].id}, {kLeftArm, arm[1].id}, {kLeftArm, 999}});
    REQUIRE(copied.size() == 2); // the missing id is left out, the others sorted by time
    CHECK(copied[0] == CopiedSymbol{kLeftArm, 0, 480, kForwardHigh});
    CHECK(copied[1] == CopiedSymbol{kLeftArm, 960, 480, kForwardHigh});
}

TEST_CASE("pasting replaces what lies under it and applies", "[clipboard]") {
    Score score = scoreWithSymbols();
    const std::vector<CopiedSymbol> copied{{kLeftArm, 0, 720, kLeftLow}};
    // At tick 240: the symbol at 0 is shortened to end at 240, the one at 960 is untouched.
    Result<std::vector<Edit>> edits = pasteEdits(score, copied, 240, std::nullopt);
    REQUIRE(edits);
    for (const Edit& e : *edits)
        REQUIRE(applyEdit(score, e));
    const auto& arm = score.column(kLeftArm)->symbols;
    REQUIRE(arm.size() == 5);
    CHECK((arm[0].start == 0 && arm[0].duration == 240));
    CHECK((arm[1].start == 240 && arm[1].duration == 720 && arm[1].value == kLeftLow));
    CHECK(arm[2].start == 960);
    // Over a symbol that reaches out after the paste: its later part stays.
    edits = pasteEdits(score, {{kLeftArm, 0, 240, kLeftLow}}, 1800, std::nullopt);
    REQUIRE(edits);
    for (const Edit& e : *edits)
        REQUIRE(applyEdit(score, e));
    const Symbol* after = symbolAt(*score.column(kLeftArm), 2100);
    REQUIRE(after);
    CHECK((after->start == 2040 && after->end() == 2400 && after->value == kForwardHigh));
}

TEST_CASE("pasting into another column takes the same side only", "[clipboard]") {
    Score score = scoreWithSymbols();
    const std::vector<CopiedSymbol> copied{{kLeftArm, 0, 480, kLeftLow},
                                           {kLeftArm, 960, 480, kLeftLow}};
    Result<std::vector<Edit>> intoHand = pasteEdits(score, copied, 0, kLeftHand);
    REQUIRE(intoHand);
    for (const Edit& e : *intoHand)
        REQUIRE(applyEdit(score, e));
    CHECK(score.column(kLeftHand)->symbols.size() == 2);
    CHECK(score.column(kLeftArm)->symbols.size() == 4);
    Result<std::vector<Edit>> acrossSides = pasteEdits(score, copied, 0, kRightArm);
    REQUIRE_FALSE(acrossSides);
    CHECK(acrossSides.error().message.find("same side") != std::string::npos);
}

TEST_CASE("a paste is cut off at the end of the motion", "[clipboard]") {
    Score score = scoreWithSymbols();
    Result<std::vector<Edit>> edits =
        pasteEdits(score, {{kLeftHand, 0, 960, kLeftLow}, {kLeftHand, 1200, 480, kLeftLow}}, 3500,
                   std::nullopt);
    REQUIRE(edits);
    REQUIRE(edits->size() == 1);
    for (const Edit& e : *edits)
        REQUIRE(applyEdit(score, e));
    CHECK(score.column(kLeftHand)->symbols.front().end() == score.endTick());
    CHECK_FALSE(pasteEdits(score, {{kLeftHand, 0, 960, kLeftLow}}, 4000, std::nullopt));
}

TEST_CASE("the clipboard text reads back and refuses other text", "[clipboard]") {
    const std::vector<CopiedSymbol> copied{{kLeftArm, 0, 480, kLeftLow},
                                           {kRightArm, 240, 120, kForwardHigh}};
    CHECK(parseCopiedText(copiedText(copied)) == copied);
    CHECK_FALSE(parseCopiedText("hello"));
    CHECK_FALSE(parseCopiedText(R"({"format":"kinetograph-symbols","symbols":[{"column":"x"}]})"));
    CHECK_FALSE(parseCopiedText(
        R"({"format":"kinetograph-symbols","symbols":[{"column":"L.arm","offset":0,"duration":0,"value":"forward/high"}]})"));
}
