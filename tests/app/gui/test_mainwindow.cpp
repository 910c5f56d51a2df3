// The first window: the sample opens and plays, the preview changes over time, a bad file
// leaves the open clip alone, and without OpenGL a placeholder stands in.

#include "glskip.h"
#include "mainwindow.h"
#include "notation/suitescore.h"
#include "widgets/skeletonpreview.h"
#include "widgets/transportbar.h"

#include <QAction>
#include <QLabel>
#include <QMessageBox>
#include <QScrollBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QToolButton>
#include <cmath>

using kg::app::MainWindow;

namespace {

// What the preview shows once it has painted what it was last given (grabFramebuffer reads
// the window's framebuffer, so wait for the frame to be drawn first).
QImage shownFrame(kg::widgets::SkeletonPreview* preview) {
    QSignalSpy swapped(preview, &QOpenGLWindow::frameSwapped);
    preview->requestUpdate();
    swapped.wait(2000);
    return preview->grabFramebuffer();
}

} // namespace

TEST_CASE("the sample opens, plays, and the preview shows different poses over time", "[gui][gl]") {
    KG_REQUIRE_OPENGL();
    MainWindow window;
    window.show();
    REQUIRE(QTest::qWaitForWindowExposed(&window));
    REQUIRE(window.openSample());
    CHECK(window.document().clip().jointCount() == 31);
    CHECK(window.document().frameCount() == 1200);
    REQUIRE(window.preview() != nullptr);
    REQUIRE(QTest::qWaitForWindowExposed(window.preview())); // a native window of its own

    QImage first = shownFrame(window.preview());
    auto* play = window.findChild<QToolButton*>(QStringLiteral("playButton"));
    REQUIRE(play);
    QTest::mouseClick(play, Qt::LeftButton);
    CHECK(window.transport()->isPlaying());
    QTest::qWait(700); // the clip plays at 120 fps: about 84 frames later
    window.transport()->pause();
    const int reached = window.transport()->frame();
    CHECK(reached > 30);
    CHECK(reached < 200);
    QImage later = shownFrame(window.preview());
    REQUIRE(first.size() == later.size());
    CHECK(first != later);
    auto* counter = window.findChild<QLabel*>(QStringLiteral("frameCounter"));
    CHECK(counter->text().startsWith(QStringLiteral("frame %1 / 1200").arg(reached)));
    // The slider follows the transport and moves it back.
    auto* slider = window.findChild<QSlider*>(QStringLiteral("frameSlider"));
    CHECK(slider->value() == reached);
    slider->setValue(0);
    CHECK(window.transport()->frame() == 0);
    CHECK(shownFrame(window.preview()) == first);
}

TEST_CASE("opening a bad file shows an error and keeps the open clip", "[gui]") {
    MainWindow window;
    REQUIRE(window.openSample());
    const std::size_t frames = window.document().clip().frameCount;
    const QString bad =
        QString::fromStdString(kg::test::dataPath("bvh/bad/frame_glued_numbers.bvh"));
    CHECK_FALSE(window.openBvh(bad));
    REQUIRE(window.lastErrorDialog() != nullptr);
    CHECK(window.lastErrorDialog()->isVisible());
    CHECK(
        window.lastErrorDialog()->text() ==
        bad +
            QStringLiteral(
                ":20:10: numbers run together in '3.0-7.5': a blank is missing before column 10"));
    CHECK(window.document().clip().frameCount == frames);
    CHECK(window.document().path() == QStringLiteral("kinetograph_sample.bvh"));
}

TEST_CASE("a real file from the shared folder opens", "[gui][shared]") {
    std::string path = kg::test::sharedPath("bvh/cmu31_01_01_hops_zyx.bvh");
    if (path.empty())
        return;
    MainWindow window;
    REQUIRE(window.openBvh(QString::fromStdString(path)));
    CHECK(window.transport()->frameCount() == 2752);
    CHECK(window.windowTitle().remove(QStringLiteral("[*]")) ==
          QStringLiteral("cmu31_01_01_hops_zyx.bvh - Kinetograph"));
}

TEST_CASE("a Kinect capture opens as a motion with its rebuilt skeleton", "[gui][shared]") {
    std::string path = kg::test::sharedPath("labanotationsuite/kinect/Ges04_comehere.csv");
    if (path.empty())
        return;
    MainWindow window;
    window.show();
    REQUIRE(window.openBvh(QString::fromStdString(path)));
    CHECK(window.document().clip().nodes[0].name == "SpineBase");
    CHECK(static_cast<std::size_t>(window.transport()->frameCount()) ==
          window.document().clip().frameCount);
    // The Kinect preset is recognised, so the arms, legs and head all have columns.
    CHECK(window.score().column({kg::core::Side::Right, kg::core::BodyPart::UpperArm}));
    CHECK(window.score().column({kg::core::Side::Left, kg::core::BodyPart::LowerLeg}));
    CHECK(window.score().column({kg::core::Side::Centre, kg::core::BodyPart::Head}));
}

TEST_CASE("a LabanotationSuite score imports as one undoable edit and exports", "[gui][shared]") {
    std::string path = kg::test::sharedPath("labanotationsuite/kinect/Ges01_wavehand.csv");
    if (path.empty())
        return;
    MainWindow window;
    REQUIRE(window.openBvh(QString::fromStdString(path)));
    const kg::core::Score before = window.score();
    const std::string suitePath =
        kg::test::sharedPath("labanotationsuite/scores/Ges01_wavehand.total.json");
    REQUIRE(window.importSuiteScore(QString::fromStdString(suitePath)));
    const kg::core::ColumnKey arm{kg::core::Side::Right, kg::core::BodyPart::UpperArm};
    const kg::core::SuiteScore suite = kg::core::readSuiteScoreFile(suitePath).value();
    const auto want = kg::core::suiteSymbols(suite, arm, window.score(), window.score().endTick());
    const auto& got = window.score().column(arm)->symbols;
    REQUIRE(got.size() == want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
        CHECK(got[i].start == want[i].start);
        CHECK(got[i].value == want[i].value);
    }
    CHECK(window.scoreDocument().undoStack().count() == 1);
    window.scoreDocument().undoStack().undo();
    CHECK(window.score().columns == before.columns);
    const std::string out = kg::test::tempPath(".json");
    REQUIRE(window.exportSuiteScore(QString::fromStdString(out)));
    const kg::core::SuiteScore written = kg::core::readSuiteScoreFile(out).value();
    CHECK_FALSE(written.keyframes.empty());
    CHECK(written.keyframes.front().values.size() == 5);
    std::filesystem::remove(out);
}

TEST_CASE("without OpenGL the window shows a placeholder", "[offscreen]") {
    REQUIRE(kg::widgets::openGlAvailable() == false);
    MainWindow window;
    window.show();
    REQUIRE(window.openSample());
    CHECK(window.preview() == nullptr);
    CHECK(window.findChild<QLabel*>(QStringLiteral("previewPlaceholder")) != nullptr);
    window.transport()->setFrame(600);
    CHECK(window.transport()->frame() == 600);
}

#include "widgets/staffscene.h"

#include <QGraphicsView>

TEST_CASE("the staff shows the sample's score, follows the playhead and seeks on a click",
          "[gui][staff]") {
    MainWindow window;
    window.show();
    REQUIRE(window.openSample());
    kg::widgets::StaffScene* staff = window.staff();
    REQUIRE(staff);
    CHECK(window.score().columns.size() == 17); // 14 gesture columns, 3 support columns
    // One item per symbol and per starting-position symbol, at least.
    CHECK(static_cast<std::size_t>(staff->items().size()) > window.score().symbolCount() + 14);
    auto* view = window.findChild<QGraphicsView*>(QStringLiteral("staffView"));
    REQUIRE(view);
    const kg::core::ColumnKey thigh{kg::core::Side::Left, kg::core::BodyPart::Thigh};
    const double x = kg::widgets::StaffScene::columnCentre(thigh);
    auto inView = [&](std::int64_t tick) {
        return view->mapToScene(view->viewport()->rect())
            .boundingRect()
            .contains(QPointF(x, staff->yOfTick(tick)));
    };
    // The transport moved (the slider, the frame keys) while not playing: the staff follows.
    for (int frame : {600, 1150, 60}) {
        window.transport()->setFrame(frame); // 60 frames a beat
        CHECK(staff->playheadTick() == frame * 8);
        CHECK(inView(frame * 8));
    }
    // A click at beat 2 on the staff, where no symbol is (the left thigh's column: the leg
    // supports there), moves the transport there, and the staff stays where it was clicked.
    REQUIRE_FALSE(kg::core::symbolAt(*window.score().column(thigh), 960));
    view->centerOn(x, staff->yOfTick(960));
    const int scrolled = view->verticalScrollBar()->value();
    const QPoint at = view->mapFromScene(QPointF(x, staff->yOfTick(960)));
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at);
    CHECK(std::abs(window.transport()->frame() - 120) <= 1);
    CHECK(view->verticalScrollBar()->value() == scrolled);
}

#include <QDialog>

TEST_CASE("Help shows the legend of all symbols", "[gui]") {
    MainWindow window;
    window.show();
    QAction* legend = nullptr;
    for (QAction* action : window.findChildren<QAction*>())
        if (action->text() == QStringLiteral("&Legend of Symbols"))
            legend = action;
    REQUIRE(legend);
    legend->trigger();
    auto* dialog = window.findChild<QDialog*>(QStringLiteral("legendDialog"));
    REQUIRE(dialog);
    CHECK(dialog->isVisible());
    const QImage shot = dialog->grab().toImage();
    if (const char* out = std::getenv("KG_LEGEND_SHOT"))
        shot.save(QString::fromLocal8Bit(out));
    CHECK(shot.width() > 600);
}

TEST_CASE("the preview's floor is the measured one, and it marks the feet that carry weight",
          "[gui][gl][supports]") {
    KG_REQUIRE_OPENGL();
    MainWindow window;
    window.show();
    REQUIRE(QTest::qWaitForWindowExposed(&window));
    REQUIRE(window.openSample());
    REQUIRE(window.preview() != nullptr);
    const kg::core::Score& score = window.score();
    REQUIRE(score.settings.supports.floorHeight);
    CHECK(window.preview()->floor() ==
          Approx(static_cast<float>(*score.settings.supports.floorHeight)));
    // Frame 0: the sample stands on both feet (holds): both ankles and both toes are marked.
    window.transport()->setFrame(0);
    CHECK(window.preview()->contacts().size() == 4);
    for (const glm::vec3& p : window.preview()->contacts())
        CHECK(p.y == Approx(window.preview()->floor()));
    // In its jump-turn (bar 4) neither foot carries weight: nothing is marked.
    const std::int64_t jump = 5880; // inside the turn across both columns, in no support column
    REQUIRE_FALSE(kg::core::symbolAt(
        *score.column({kg::core::Side::Left, kg::core::BodyPart::Support}), jump));
    REQUIRE_FALSE(kg::core::symbolAt(
        *score.column({kg::core::Side::Right, kg::core::BodyPart::Support}), jump));
    REQUIRE(kg::core::symbolAt(*score.column({kg::core::Side::Centre, kg::core::BodyPart::Support}),
                               jump));
    // A turn across both columns that no step or hold touches is a turn in the air.
    window.transport()->setFrame(static_cast<int>(kg::core::firstFrameAt(jump, score.settings)));
    CHECK(window.preview()->contacts().empty());
    window.transport()->setFrame(static_cast<int>(kg::core::firstFrameAt(5760, score.settings)));
    CHECK(window.preview()->contacts().empty());
}

TEST_CASE("the preview's camera follows a walking figure, and can be told not to",
          "[gui][gl][shared]") {
    KG_REQUIRE_OPENGL();
    if (kg::test::sharedPath("bvh").empty())
        return;
    QSettings().remove(QStringLiteral("view/cameraFollows"));
    MainWindow window;
    window.show();
    REQUIRE(QTest::qWaitForWindowExposed(&window));
    REQUIRE(window.openFile(
        QString::fromStdString(kg::test::sharedPath("bvh/pymo_av8walk_xyz_120fps.bvh"))));
    kg::widgets::SkeletonPreview* preview = window.preview();
    REQUIRE(preview);
    auto* follow = window.findChild<QAction*>(QStringLiteral("cameraFollowsAction"));
    REQUIRE(follow);
    CHECK(follow->isChecked());
    const glm::vec3 target = preview->camera().target();
    const glm::vec3 root = preview->joints().front();
    // The walker has gone some way by frame 900: the camera went with it, along the floor.
    window.transport()->setFrame(900);
    const glm::vec3 walked = preview->joints().front() - root;
    REQUIRE(std::hypot(walked.x, walked.z) > 0.5f * preview->camera().distance());
    const glm::vec3 moved = preview->camera().target() - target;
    CHECK(std::abs(moved.x - walked.x) < 1e-3f * std::abs(walked.x) + 1e-4f);
    CHECK(std::abs(moved.z - walked.z) < 1e-3f * std::abs(walked.z) + 1e-4f);
    CHECK(moved.y == 0.0f);
    // Told not to, it stays where it is.
    follow->toggle();
    CHECK_FALSE(preview->followsFigure());
    const glm::vec3 still = preview->camera().target();
    window.transport()->setFrame(0);
    CHECK(preview->camera().target() == still);
    QSettings().remove(QStringLiteral("view/cameraFollows"));
}
