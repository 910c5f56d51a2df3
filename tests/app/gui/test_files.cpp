// The editor's dialogs and files: the joint-mapping dialog's choices reach the score (and it
// opens by itself when a suggestion is not sure), notation settings re-notate, Export BVH from
// the menu writes a file that reads back, a saved score opens again as it was.

#include "eventloopticks.h"
#include "glskip.h"
#include "mainwindow.h"
#include "testsupport.h"
#include "tiledsample.h"

#include "bvh/bvhreader.h"
#include "bvh/bvhwriter.h"
#include "mapping/mappingsuggest.h"
#include "notation/lndfile.h"
#include "widgets/mappingdialog.h"
#include "widgets/settingsdialog.h"
#include "widgets/skeletonpreview.h"
#include "widgets/staffscene.h"
#include "widgets/symbolitem.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDropEvent>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QUrl>

using kg::app::MainWindow;
using namespace kg::core;

namespace {

QAction* action(MainWindow& window, const char* name) {
    auto* found = window.findChild<QAction*>(QString::fromLatin1(name));
    REQUIRE(found);
    return found;
}

// Answers the next file dialog with `path` (the dialogs are Qt's own under Xvfb): polls until
// one is up, since the static QFileDialog functions block in their own event loop.
void answerFileDialog(const QString& path) {
    auto* poll = new QTimer;
    QObject::connect(poll, &QTimer::timeout, poll, [poll, path] {
        for (QWidget* top : QApplication::topLevelWidgets()) {
            if (auto* dialog = qobject_cast<QFileDialog*>(top); dialog && dialog->isVisible()) {
                // The name field, typed in (selectFile() waits for the folder listing too).
                if (auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit")))
                    name->setText(path);
                QMetaObject::invokeMethod(dialog, "done", Qt::QueuedConnection,
                                          Q_ARG(int, QDialog::Accepted));
                poll->deleteLater();
                return;
            }
        }
    });
    poll->start(50);
}

} // namespace

TEST_CASE("the mapping dialog explains wrong choices and its choices reach the score",
          "[gui][mapping]") {
    MainWindow window;
    window.show();
    REQUIRE(window.openSample());
    REQUIRE(window.score().column({Side::Centre, BodyPart::Head}));
    action(window, "mappingAction")->trigger();
    auto* dialog = window.findChild<kg::widgets::MappingDialog*>();
    REQUIRE(dialog);
    CHECK(dialog->isVisible());
    CHECK(dialog->mapping() == window.score().mapping);
    const int head = dialog->rowOf({Side::Centre, BodyPart::Head});
    QComboBox* proximal = dialog->proximalChooser(head);
    QComboBox* distal = dialog->distalChooser(head);
    auto* ok = dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    // A distal joint above the proximal one is explained on its row; OK waits.
    const QString headJoint = distal->currentText(), neckJoint = proximal->currentText();
    proximal->setCurrentText(headJoint);
    distal->setCurrentText(neckJoint);
    CHECK(dialog->rowProblem(head).contains(QStringLiteral("below the proximal")));
    CHECK_FALSE(ok->isEnabled());
    // Only one of the two chosen: explained too.
    distal->setCurrentIndex(0);
    CHECK(dialog->rowProblem(head).contains(QStringLiteral("both joints")));
    CHECK_FALSE(ok->isEnabled());
    // Neither: the head is left out, which is fine.
    proximal->setCurrentIndex(0);
    CHECK(dialog->rowProblem(head).isEmpty());
    CHECK(ok->isEnabled());
    QTest::mouseClick(ok, Qt::LeftButton);
    CHECK(window.score().column({Side::Centre, BodyPart::Head}) == nullptr);
    CHECK(window.score().mapping.columns.count({Side::Centre, BodyPart::Head}) == 0);
    CHECK(window.score().column({Side::Left, BodyPart::UpperArm}));
}

TEST_CASE("the mapping dialog loads built-in presets and saves them", "[gui][mapping]") {
    MainWindow window;
    REQUIRE(window.openSample());
    action(window, "mappingAction")->trigger();
    auto* dialog = window.findChild<kg::widgets::MappingDialog*>();
    REQUIRE(dialog);
    const QStringList presets = kg::widgets::MappingDialog::builtInPresets();
    CHECK(presets.size() == 8);
    REQUIRE(presets.contains(QStringLiteral(":/mappings/cmu-cgspeed.json")));
    REQUIRE(dialog->loadPreset(QStringLiteral(":/mappings/cmu-cgspeed.json")));
    CHECK(dialog->mapping().name == "CMU / cgspeed");
    const QString saved = QString::fromStdString(kg::test::tempPath("preset.json"));
    REQUIRE(dialog->savePreset(saved));
    CHECK(loadMappingFile(saved.toStdString()).value() == dialog->mapping());
    CHECK_FALSE(dialog->loadPreset(QStringLiteral("/nonexistent/preset.json")));
    CHECK(dialog->problem().contains(QStringLiteral("/nonexistent/preset.json")));
}

TEST_CASE("a file whose suggested mapping is not sure opens the mapping dialog",
          "[gui][mapping][shared]") {
    const std::string path = kg::test::sharedPath("bvh/secondlife_stiffneck_partial.bvh");
    if (path.empty())
        return;
    MainWindow window;
    REQUIRE(window.openBvh(QString::fromStdString(path)));
    auto* dialog = window.findChild<kg::widgets::MappingDialog*>();
    REQUIRE(dialog);
    CHECK(dialog->isVisible());
    CHECK(dialog->findChild<QLabel*>(QStringLiteral("mappingSureness"))
              ->text()
              .contains(QStringLiteral("Not sure")));
    // The rows in doubt come first, in bold, each saying why on hover; then the others.
    const std::vector<ColumnEvidence> doubts = suggestMapping(readBvhFile(path).value()).doubts();
    REQUIRE_FALSE(doubts.empty());
    auto* table = dialog->findChild<QTableWidget*>(QStringLiteral("mappingTable"));
    REQUIRE(table);
    const int count = static_cast<int>(doubts.size());
    REQUIRE(table->rowCount() > count);
    for (int row = 0; row < count; ++row) {
        const QTableWidgetItem* part = table->item(row, 0);
        CHECK(part->text().toStdString() ==
              columnKeyText(doubts[static_cast<std::size_t>(row)].column));
        CHECK(part->font().bold());
        CHECK(part->toolTip().contains(
            QString::fromStdString(doubts[static_cast<std::size_t>(row)].why)));
    }
    CHECK_FALSE(table->item(count, 0)->font().bold());
}

TEST_CASE("changing the notation settings re-notates", "[gui][settings]") {
    MainWindow window;
    REQUIRE(window.openSample());
    const Score before = window.score();
    action(window, "settingsAction")->trigger();
    auto* dialog = window.findChild<kg::widgets::SettingsDialog*>();
    REQUIRE(dialog);
    NotationSettings settings = dialog->settings();
    CHECK(settings == before.settings);
    settings.subdivision = 7; // does not divide 480
    dialog->setSettings(settings);
    CHECK(dialog->problem().contains(QStringLiteral("subdivision")));
    settings.subdivision = 2;
    settings.beatsPerBar = 3;
    dialog->setSettings(settings);
    CHECK(dialog->problem().isEmpty());
    dialog->accept();
    CHECK(window.score().settings == settings);
    CHECK(window.score().columns != before.columns); // a coarser grid moves boundaries
    for (const ScoreColumn& column : window.score().columns)
        for (const Symbol& s : column.symbols)
            CHECK(s.start % 240 == 0);
}

TEST_CASE("the settings dialog switches directions to the torso frame", "[gui][settings]") {
    MainWindow window;
    REQUIRE(window.openSample());
    action(window, "settingsAction")->trigger();
    auto* dialog = window.findChild<kg::widgets::SettingsDialog*>();
    REQUIRE(dialog);
    auto* frame = dialog->findChild<QComboBox*>(QStringLiteral("directionFrame"));
    REQUIRE(frame);
    CHECK(frame->currentIndex() == 0);
    frame->setCurrentIndex(1);
    CHECK(dialog->settings().directionFrame == kg::core::DirectionFrame::Torso);
    dialog->accept();
    CHECK(window.score().settings.directionFrame == kg::core::DirectionFrame::Torso);
    CHECK_FALSE(window.score().columns.empty());
}

TEST_CASE("Export BVH from the menu writes the edited motion, and a saved score reopens",
          "[gui][files]") {
    MainWindow window;
    window.show();
    REQUIRE(QTest::qWaitForWindowExposed(&window));
    REQUIRE(window.openSample());
    const ColumnKey arm{Side::Left, BodyPart::UpperArm};
    const Symbol first = window.score().column(arm)->symbols.at(1);
    REQUIRE(window.scoreDocument().edit(
        {SetValueEdit{arm, first.id, {Direction::Backward, Level::High}}}, QStringLiteral("set")));
    CHECK(window.isWindowModified());

    const QString bvh = QString::fromStdString(kg::test::tempPath("exported.bvh"));
    answerFileDialog(bvh);
    action(window, "exportBvhAction")->trigger();
    Result<Clip> exported = readBvhFile(bvh.toStdString());
    INFO((exported ? std::string() : exported.error().format()));
    REQUIRE(exported);
    const Clip edited = window.scoreDocument().editedClip();
    REQUIRE(exported->frames.size() == edited.frames.size());
    double largest = 0;
    for (std::size_t i = 0; i < edited.frames.size(); ++i)
        largest = std::max(largest, std::abs(exported->frames[i] - edited.frames[i]));
    CHECK(largest < 1e-4); // the writer's six decimals
    CHECK(exported->frames != window.document().clip().frames);

    // Saved beside a copy of the sample, the score opens in a new window with the same motion.
    const std::string folder = kg::test::tempPath("scorefolder");
    std::filesystem::create_directories(folder);
    std::filesystem::copy_file(
        std::string(KG_SOURCE_DIR) + "/resources/sample/kinetograph_sample.bvh",
        folder + "/kinetograph_sample.bvh", std::filesystem::copy_options::overwrite_existing);
    const QString lnd = QString::fromStdString(folder + "/edited.lnd");
    REQUIRE(window.saveScore(lnd));
    CHECK_FALSE(window.isWindowModified());
    MainWindow reopened;
    REQUIRE(reopened.openScore(lnd));
    CHECK(reopened.score() == window.score());
    CHECK(reopened.scoreDocument().frames() == window.scoreDocument().frames());
    CHECK(reopened.scoreDocument().undoStack().count() == 0);
    CHECK(reopened.recentFiles().contains(QFileInfo(lnd).absoluteFilePath()));
}

TEST_CASE("choosing a mapping row highlights its joints in the preview", "[gui][mapping][gl]") {
    KG_REQUIRE_OPENGL();
    MainWindow window;
    window.show();
    REQUIRE(window.openSample());
    action(window, "mappingAction")->trigger();
    auto* dialog = window.findChild<kg::widgets::MappingDialog*>();
    REQUIRE(dialog);
    REQUIRE(window.preview());
    const int row = dialog->rowOf({Side::Left, BodyPart::UpperArm});
    dialog->findChild<QTableWidget*>(QStringLiteral("mappingTable"))->setCurrentCell(row, 0);
    const JointMapping& mapping = window.score().mapping;
    const SegmentJoints& arm = mapping.columns.at({Side::Left, BodyPart::UpperArm});
    const Clip& clip = window.document().clip();
    CHECK(window.preview()->highlighted() ==
          std::vector<int>{findNode(clip, arm.proximal), findNode(clip, arm.distal)});
    dialog->reject();
    CHECK(window.preview()->highlighted().empty());
}

TEST_CASE("a file dropped on the window opens, and notating can be cancelled", "[gui][files]") {
    MainWindow window;
    window.show();
    REQUIRE(window.openSample());
    const std::string path = kg::test::sharedPath("bvh/pymo_av8walk_xyz_120fps.bvh");
    if (!path.empty()) {
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(QString::fromStdString(path))});
        QDragEnterEvent enter(QPoint(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, {});
        QApplication::sendEvent(&window, &enter);
        CHECK(enter.isAccepted());
        QDropEvent drop(QPointF(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, {});
        QApplication::sendEvent(&window, &drop);
        const QString dropped = QFileInfo(QString::fromStdString(path)).canonicalFilePath();
        CHECK(QFileInfo(window.document().path()).canonicalFilePath() == dropped);
        CHECK(window.scoreDocument().hasScore());
        CHECK(QFileInfo(window.recentFiles().value(0)).canonicalFilePath() == dropped);
    }
    // A progress callback that says stop: the notation is refused and the score stays.
    const Score before = window.score();
    double reported = -1;
    const Status cancelled =
        window.scoreDocument().notate(before.mapping, before.settings, [&](double share) {
            reported = share;
            return false;
        });
    REQUIRE_FALSE(cancelled);
    CHECK(cancelled.error().message.find("cancelled") != std::string::npos);
    CHECK(reported >= 0);
    CHECK(window.score() == before);
}

TEST_CASE("opening never changes a file, and exporting over the source BVH asks first",
          "[gui][files]") {
    // A copy of the sample and a score of it, as a user's files.
    const std::string folder = kg::test::tempPath("untouched");
    std::filesystem::create_directories(folder);
    const std::string bvh = folder + "/motion.bvh";
    std::filesystem::copy_file(
        std::string(KG_SOURCE_DIR) + "/resources/sample/kinetograph_sample.bvh", bvh);
    const std::string lnd = folder + "/motion.lnd";
    {
        MainWindow window;
        REQUIRE(window.openBvh(QString::fromStdString(bvh)));
        REQUIRE(window.saveScore(QString::fromStdString(lnd)));
    }
    const std::string bvhBytes = kg::test::slurp(bvh), lndBytes = kg::test::slurp(lnd);
    const auto bvhTime = std::filesystem::last_write_time(bvh);
    const auto lndTime = std::filesystem::last_write_time(lnd);

    MainWindow window;
    window.show();
    REQUIRE(window.openScore(QString::fromStdString(lnd)));
    REQUIRE(
        window.scoreDocument().edit({SetValueEdit{window.score().columns.front().key,
                                                  window.score().columns.front().symbols.front().id,
                                                  {Direction::Left, Level::Low}}},
                                    QStringLiteral("set")));
    // Export BVH onto the source: the question comes, "No" keeps the file.
    QTimer::singleShot(200, [] {
        for (QWidget* top : QApplication::topLevelWidgets())
            if (auto* box = qobject_cast<QMessageBox*>(top); box && box->isVisible())
                box->button(QMessageBox::No)->click();
    });
    CHECK_FALSE(window.exportBvh(QString::fromStdString(bvh)));
    CHECK(kg::test::slurp(bvh) == bvhBytes);
    CHECK(kg::test::slurp(lnd) == lndBytes);
    CHECK(std::filesystem::last_write_time(bvh) == bvhTime);
    CHECK(std::filesystem::last_write_time(lnd) == lndTime);
    // "Yes" writes it.
    QTimer::singleShot(200, [] {
        for (QWidget* top : QApplication::topLevelWidgets())
            if (auto* box = qobject_cast<QMessageBox*>(top); box && box->isVisible())
                box->button(QMessageBox::Yes)->click();
    });
    CHECK(window.exportBvh(QString::fromStdString(bvh)));
    CHECK(kg::test::slurp(bvh) != bvhBytes);
}

TEST_CASE("a long capture opens with the window answering, and its staff is whole once it is "
          "looked at",
          "[gui][files]") {
    // The sample tiled to ten minutes (72,000 frames): long enough that reading, notating and
    // setting synthesis up take a good part of a second.
    const std::string path = kg::test::tempPath("ten-minutes.bvh");
    REQUIRE(kg::test::writeTiledSample(60, path));
    MainWindow window;
    window.show();
    kg::test::EventLoopTicks ticks;
    REQUIRE(window.openBvh(QString::fromStdString(path)));
    CHECK(ticks.count > 0); // the event loop ran while the file was read and notated
    CHECK(window.document().frameCount() == 72000);
    REQUIRE(window.scoreDocument().hasScore());
    // Every symbol has its item at once when asked for, though the staff makes them over a few
    // turns of the event loop.
    const Score& score = window.score();
    REQUIRE(score.symbolCount() > 4000); // more than the staff makes in one turn
    const ScoreColumn& last = score.columns.back();
    REQUIRE_FALSE(last.symbols.empty());
    CHECK_FALSE(window.staff()->symbolRect({last.key, last.symbols.back().id}).isNull());
    int symbolItems = 0;
    for (QGraphicsItem* item : window.staff()->items())
        symbolItems += item->type() == kg::widgets::SymbolItem::Type &&
                       (item->flags() & QGraphicsItem::ItemIsSelectable);
    CHECK(symbolItems == static_cast<int>(score.symbolCount()));
}
