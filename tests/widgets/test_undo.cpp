// The undo property: 10,000 random edits through the score document, then undo all gives back
// the original score and motion exactly, and redo all gives back the final ones.

#include "testsupport.h"

#include "widgets/motiondocument.h"
#include "widgets/scoredocument.h"

#include "translate/mappingsuggest.h"

#include <QFile>

#include <random>

using namespace kg::core;

namespace {

// A random edit of the score as it is now (it may be refused: a move onto the end, say).
Edit randomEdit(const Score& score, std::mt19937& random) {
    auto pick = [&](std::size_t n) {
        return std::uniform_int_distribution<std::size_t>(0, n - 1)(random);
    };
    const ScoreColumn& column = score.columns[pick(score.columns.size())];
    const SymbolValue value{static_cast<Direction>(pick(9)), static_cast<Level>(pick(3))};
    const std::int64_t grid = score.settings.gridTicks();
    if (column.symbols.empty() || pick(6) == 0) { // insert into a gap, if there is one
        const std::int64_t at =
            static_cast<std::int64_t>(pick(static_cast<std::size_t>(score.endTick() / grid))) *
            grid;
        std::int64_t end = std::min(at + 2 * grid, score.endTick());
        for (const Symbol& s : column.symbols)
            if (s.start >= at)
                end = std::min(end, s.start);
        return InsertEdit{column.key,
                          Symbol{0, at, std::max<std::int64_t>(end - at, 1), value, {}}};
    }
    const Symbol& s = column.symbols[pick(column.symbols.size())];
    switch (pick(5)) {
    case 0:
        return SetValueEdit{column.key, s.id, value};
    case 1:
        return MoveEdit{column.key, s.id, (static_cast<std::int64_t>(pick(5)) - 2) * grid};
    case 2:
        return ResizeEdit{column.key, s.id, s.start,
                          std::max<std::int64_t>(grid, s.duration - grid)};
    case 3:
        return DeleteEdit{column.key, s.id};
    default:
        return SetValueEdit{column.key, s.id, SymbolValue{s.value.direction, value.level}};
    }
}

} // namespace

TEST_CASE("10,000 random edits: undo all restores the original, redo all the final",
          "[undo][property]") {
    kg::widgets::MotionDocument motion;
    QFile sample(QString::fromStdString(std::string(KG_SOURCE_DIR) +
                                        "/resources/sample/kinetograph_sample.bvh"));
    REQUIRE(sample.open(QIODevice::ReadOnly));
    REQUIRE(motion.openBvhText(sample.readAll(), QStringLiteral("kinetograph_sample.bvh")));
    kg::widgets::ScoreDocument document(motion);
    REQUIRE(document.notate(suggestMapping(motion.clip()).mapping,
                            NotationSettings::defaultsFor(motion.frameTime())));
    const Score original = document.score();
    const std::vector<double> originalFrames = document.frames();

    std::mt19937 random(20261213);
    int applied = 0, refused = 0;
    while (applied < 10000) {
        if (document.edit({randomEdit(document.score(), random)}, QStringLiteral("edit")))
            ++applied;
        else
            ++refused;
    }
    CHECK(document.undoStack().count() == 10000);
    CHECK(refused > 0); // the generator does try edits that must be refused
    const Score final = document.score();
    const std::vector<double> finalFrames = document.frames();
    CHECK(final != original);

    document.undoStack().setIndex(0);
    CHECK(document.score() == original);
    CHECK(document.frames() == originalFrames);
    document.undoStack().setIndex(document.undoStack().count());
    CHECK(document.score() == final);
    CHECK(document.frames() == finalFrames);
}
