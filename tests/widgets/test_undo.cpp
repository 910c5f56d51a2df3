// The undo property: 10,000 random edits through the score document, then undo all gives back
// the original score and motion exactly, and redo all gives back the final ones.

#include "randomedits.h"
#include "testsupport.h"

#include "widgets/motiondocument.h"
#include "widgets/scoredocument.h"

#include "mapping/mappingsuggest.h"

#include <QFile>

#include <cstdlib>
#include <random>

using namespace kg::core;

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

    // 10,000; the sanitized CI run takes 1,000 (KG_UNDO_EDITS), at ten times the cost each.
    const int edits =
        std::getenv("KG_UNDO_EDITS") ? std::atoi(std::getenv("KG_UNDO_EDITS")) : 10000;
    std::mt19937 random(20261213);
    int applied = 0, refused = 0;
    while (applied < edits) {
        if (document.edit({kg::test::randomEdit(document.score(), random)}, QStringLiteral("edit")))
            ++applied;
        else
            ++refused;
    }
    CHECK(document.undoStack().count() == edits);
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
