// Golden images: the 27 symbols in both mirrorings, rendered offscreen and compared with the
// reviewed image in tests/data/golden/symbols.png.

#include "golden.h"
#include "notation/lndfile.h"
#include "testsupport.h"
#include "widgets/staffexport.h"
#include "widgets/symbolpainter.h"
#include "widgets/symbolsheet.h"

#include <QImage>
#include <cstdlib>

TEST_CASE("the 27 symbols in both mirrorings match the reviewed golden image", "[staff][golden]") {
    checkGolden(kg::widgets::renderSymbolSheet(), "symbols.png", 0.002);
}

TEST_CASE("symbol outlines follow the shapes of section 9", "[staff]") {
    using kg::core::Direction;
    const QRectF r(0, 0, 30, 90);
    // Forward: the notch W/2 wide and H/3 deep at the top, outer side (right in a right column).
    const QPolygonF forward = kg::widgets::symbolOutline(r, Direction::Forward, false);
    CHECK(forward.containsPoint(QPointF(7, 10), Qt::OddEvenFill));
    CHECK_FALSE(forward.containsPoint(QPointF(22, 10), Qt::OddEvenFill));
    const QPolygonF mirrored = kg::widgets::symbolOutline(r, Direction::Forward, true);
    CHECK(mirrored.containsPoint(QPointF(22, 10), Qt::OddEvenFill));
    CHECK_FALSE(mirrored.containsPoint(QPointF(7, 10), Qt::OddEvenFill));
    // Right points right in every column; the notch depth never exceeds W for long symbols.
    CHECK(kg::widgets::symbolOutline(r, Direction::Right, true).boundingRect().width() ==
          Approx(30));
    CHECK(kg::widgets::symbolOutline(r, Direction::Right, true)
              .containsPoint(QPointF(28, 45), Qt::OddEvenFill));
    const QPolygonF tall =
        kg::widgets::symbolOutline(QRectF(0, 0, 30, 600), Direction::Backward, false);
    CHECK(tall.containsPoint(QPointF(22, 600 - 31), Qt::OddEvenFill));
    CHECK_FALSE(tall.containsPoint(QPointF(22, 600 - 29), Qt::OddEvenFill));
}

TEST_CASE("the sample's staff matches the reviewed reference image", "[staff][golden]") {
    // The golden score of the sample, exported as PNG exactly as File > Export and the
    // command-line tool's render do.
    const kg::core::Score score =
        kg::core::loadScoreFile(kg::test::dataPath("golden/kinetograph_sample.lnd")).value();
    const QString rendered = QString::fromStdString(kg::test::tempPath("staff.png"));
    REQUIRE(kg::widgets::exportStaff(score, rendered));
    checkGolden(QImage(rendered).convertToFormat(QImage::Format_RGB32), "staff-sample.png", 0.005);
}
