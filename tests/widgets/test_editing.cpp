// Editing on the staff with the mouse, the palette, the keyboard and the clipboard: each time
// the score, the motion and the undo stack change as they must, and undo gives back the
// original exactly.

#include "glskip.h"
#include "mainwindow.h"
#include "testsupport.h"

#include "bvh/bvhreader.h"
#include "synthesis/synthesissetup.h"
#include "widgets/staffscene.h"
#include "widgets/staffview.h"
#include "widgets/symbolpalette.h"
#include "widgets/transportbar.h"

#include <QApplication>
#include <QGraphicsSceneDragDropEvent>
#include <QMimeData>
#include <QStatusBar>
#include <QTest>

using kg::app::MainWindow;
using namespace kg::core;

namespace {

const ColumnKey kLeftArm{Side::Left, BodyPart::UpperArm};

// The left upper arm's symbol starting at `start` in the sample's score.
Symbol symbolStartingAt(const Score& score, std::int64_t start) {
    for (const Symbol& s : score.column(kLeftArm)->symbols)
        if (s.start == start)
            return s;
    FAIL("no symbol starts at " << start);
    return {};
}

const Symbol* byId(const Score& score, std::uint64_t id) {
    return findSymbol(*score.column(kLeftArm), id);
}

struct Editor {
    MainWindow window;
    QWidget* viewport = nullptr;
    Score original;
    std::vector<double> originalFrames;

    Editor() {
        window.show();
        REQUIRE(QTest::qWaitForWindowExposed(&window));
        REQUIRE(window.openSample());
        viewport = window.staffView()->viewport();
        original = window.score();
        originalFrames = window.scoreDocument().frames();
        REQUIRE(original.column(kLeftArm));
    }
    // The viewport point of a scene point, scrolling it into view first.
    QPoint at(const QPointF& scenePoint) {
        window.staffView()->centerOn(scenePoint);
        return window.staffView()->mapFromScene(scenePoint);
    }
    // Drags with the left button from `from` by `dy` viewport pixels, in small steps.
    void drag(QPoint from, int dy, Qt::KeyboardModifiers modifiers = {}) {
        QTest::mousePress(viewport, Qt::LeftButton, modifiers, from);
        for (int step = 1; step <= 6; ++step)
            QTest::mouseMove(viewport, from + QPoint(0, dy * step / 6));
        QTest::mouseRelease(viewport, Qt::LeftButton, modifiers, from + QPoint(0, dy));
    }
    const Score& score() { return window.score(); }
    const std::vector<double>& frames() { return window.scoreDocument().frames(); }
    QUndoStack& undo() { return window.scoreDocument().undoStack(); }
    void checkUndoRestores() {
        undo().undo();
        CHECK(score() == original);
        CHECK(frames() == originalFrames);
    }
};

// Frames whose channels differ between two motions.
int framesThatDiffer(const std::vector<double>& a, const std::vector<double>& b,
                     std::size_t stride) {
    int differ = 0;
    for (std::size_t f = 0; f * stride < a.size(); ++f)
        differ += !std::equal(a.begin() + f * stride, a.begin() + (f + 1) * stride,
                              b.begin() + f * stride);
    return differ;
}

} // namespace

TEST_CASE("dragging a symbol moves it in time as one undo step", "[gui][editing]") {
    Editor e;
    const Symbol moved = symbolStartingAt(e.original, 840);
    const QRectF rect = e.window.staff()->symbolRect({kLeftArm, moved.id});
    REQUIRE_FALSE(rect.isEmpty());
    // Up by half a beat (time runs upward; 48 pixels per beat).
    e.drag(e.at(rect.center()), -24);
    const Symbol* now = byId(e.score(), moved.id);
    REQUIRE(now);
    CHECK(now->start == moved.start + 240);
    CHECK(now->duration == moved.duration);
    CHECK(now->value == moved.value);
    // The symbol before it now reaches only to its old start: a hold fills the gap.
    CHECK(symbolAt(*e.score().column(kLeftArm), moved.start + 100) == nullptr);
    CHECK(e.undo().count() == 1);
    CHECK(e.undo().undoText() == QStringLiteral("Move symbol"));
    // The motion changed in some frames and not in others.
    const int differ =
        framesThatDiffer(e.frames(), e.originalFrames, e.window.document().clip().channelCount());
    CHECK(differ > 0);
    CHECK(differ < 1200);
    // The preview shows the edited motion: at a frame inside the shifted span the pose differs.
    e.window.transport()->setFrame(static_cast<int>(moved.start / 4 + 40));
    const std::vector<glm::dvec3> edited =
        e.window.scoreDocument().positionsAt(e.window.transport()->frame());
    const std::vector<glm::dvec3> source =
        e.window.document().sourcePositionsAt(e.window.transport()->frame());
    CHECK(edited != source);
    e.checkUndoRestores();
    e.undo().redo();
    CHECK(byId(e.score(), moved.id)->start == moved.start + 240);
}

TEST_CASE("dragging a symbol's end stretches it over its neighbour", "[gui][editing]") {
    Editor e;
    const Symbol stretched = symbolStartingAt(e.original, 840);
    const Symbol next = symbolStartingAt(e.original, stretched.end());
    const QRectF rect = e.window.staff()->symbolRect({kLeftArm, stretched.id});
    e.drag(e.at(QPointF(rect.center().x(), rect.top() + 1)), -24); // the top edge: the end
    const Symbol* now = byId(e.score(), stretched.id);
    REQUIRE(now);
    CHECK(now->start == stretched.start);
    CHECK(now->duration == stretched.duration + 240);
    const Symbol* neighbour = byId(e.score(), next.id);
    REQUIRE(neighbour);
    CHECK(neighbour->start == next.start + 240);
    CHECK(neighbour->end() == next.end());
    CHECK(e.undo().count() == 1);
    e.checkUndoRestores();
}

TEST_CASE("the palette sets a symbol's value and inserts into a gap", "[gui][editing]") {
    Editor e;
    const Symbol target = symbolStartingAt(e.original, 840);
    const QRectF rect = e.window.staff()->symbolRect({kLeftArm, target.id});
    QTest::mouseClick(e.viewport, Qt::LeftButton, {}, e.at(rect.center()));
    REQUIRE(e.window.staff()->selection() == std::vector<SymbolRef>{{kLeftArm, target.id}});
    // A click on the palette's "right / low" entry (row 2, column 5).
    kg::widgets::SymbolPalette* palette = e.window.palette();
    const int row = 2 * 9 + static_cast<int>(Direction::Right);
    REQUIRE(kg::widgets::SymbolPalette::valueOfRow(row) ==
            SymbolValue{Direction::Right, Level::Low});
    const QRect entry = palette->visualItemRect(palette->item(row));
    QTest::mouseClick(palette->viewport(), Qt::LeftButton, {}, entry.center());
    CHECK(byId(e.score(), target.id)->value == SymbolValue{Direction::Right, Level::Low});
    CHECK(e.frames() != e.originalFrames);
    e.checkUndoRestores();

    // Dropping a palette symbol onto a symbol sets it; into a gap inserts one.
    auto drop = [&](QPointF scenePos, const char* value) {
        QMimeData mime;
        mime.setData(kg::widgets::StaffScene::kValueMimeType, value);
        QGraphicsSceneDragDropEvent event(QEvent::GraphicsSceneDrop);
        event.setScenePos(scenePos);
        event.setMimeData(&mime);
        event.setProposedAction(Qt::CopyAction);
        QApplication::sendEvent(e.window.staff(), &event);
    };
    drop(rect.center(), "backward/high");
    CHECK(byId(e.score(), target.id)->value == SymbolValue{Direction::Backward, Level::High});
    e.checkUndoRestores();
    // Delete the symbol to open a gap, then drop into it.
    e.window.staff()->select({{kLeftArm, target.id}});
    e.window.staff()->deleteSelection();
    REQUIRE(byId(e.score(), target.id) == nullptr);
    drop(QPointF(rect.center().x(), e.window.staff()->yOfTick(900)), "left/high");
    const Symbol* inserted = symbolAt(*e.score().column(kLeftArm), 900);
    REQUIRE(inserted);
    CHECK(inserted->start == 840);
    CHECK(inserted->duration == 480); // a beat, which the gap holds
    CHECK(inserted->value == SymbolValue{Direction::Left, Level::High});
    CHECK_FALSE(inserted->source.has_value());
    CHECK(e.undo().count() == 2);
    e.undo().undo();
    e.checkUndoRestores();
}

TEST_CASE("keys change direction and level, Delete removes, paste copies at the playhead",
          "[gui][editing]") {
    Editor e;
    const Symbol target = symbolStartingAt(e.original, 840);
    const QRectF rect = e.window.staff()->symbolRect({kLeftArm, target.id});
    QTest::mouseClick(e.viewport, Qt::LeftButton, {}, e.at(rect.center()));
    QTest::keyClick(e.viewport, Qt::Key_8, Qt::KeypadModifier);
    CHECK(byId(e.score(), target.id)->value.direction == Direction::Forward);
    QTest::keyClick(e.viewport, Qt::Key_Minus);
    CHECK(byId(e.score(), target.id)->value ==
          SymbolValue{Direction::Forward,
                      target.value.level == Level::High ? Level::Middle : Level::Low});
    CHECK(e.undo().count() == 2);
    e.undo().undo();
    e.checkUndoRestores();

    // Copy, move the playhead to beat 10, paste: the same value lands there.
    e.window.staff()->copySelection();
    e.window.transport()->setFrame(600); // 60 frames per beat: tick 4800
    e.window.staff()->paste();
    const Symbol* pasted = symbolAt(*e.score().column(kLeftArm), 4800);
    REQUIRE(pasted);
    CHECK(pasted->start == 4800);
    CHECK(pasted->duration == target.duration);
    CHECK(pasted->value == target.value);
    e.checkUndoRestores();

    QTest::keyClick(e.viewport, Qt::Key_Delete);
    CHECK(byId(e.score(), target.id) == nullptr);
    e.checkUndoRestores();
}

TEST_CASE("a rubber band selects the symbols it touches, and Shift+click adds and removes",
          "[gui][editing]") {
    Editor e;
    const Symbol first = symbolStartingAt(e.original, 840);
    const Symbol second = symbolStartingAt(e.original, first.end());
    kg::widgets::StaffScene* staff = e.window.staff();
    const QRectF a = staff->symbolRect({kLeftArm, first.id});
    const QRectF b = staff->symbolRect({kLeftArm, second.id});
    // From empty staff left of the columns, across the left arm's column over both symbols.
    const QPoint from = e.at(QPointF(a.left() - 60, (a.center().y() + b.center().y()) / 2));
    const QPoint to = from + QPoint(static_cast<int>(a.width() + 64),
                                    static_cast<int>(std::abs(b.center().y() - a.center().y())));
    QTest::mousePress(e.viewport, Qt::LeftButton, {}, from);
    QTest::mouseMove(e.viewport, from + QPoint(10, 5));
    QTest::mouseMove(e.viewport, to);
    QTest::mouseRelease(e.viewport, Qt::LeftButton, {}, to);
    const std::vector<SymbolRef> band = staff->selection();
    CHECK(std::count(band.begin(), band.end(), SymbolRef{kLeftArm, first.id}) == 1);
    // Shift+click on the first removes it, again adds it.
    QTest::mouseClick(e.viewport, Qt::LeftButton, Qt::ShiftModifier, e.at(a.center()));
    std::vector<SymbolRef> now = staff->selection();
    CHECK(std::count(now.begin(), now.end(), SymbolRef{kLeftArm, first.id}) == 0);
    QTest::mouseClick(e.viewport, Qt::LeftButton, Qt::ShiftModifier, e.at(a.center()));
    now = staff->selection();
    CHECK(std::count(now.begin(), now.end(), SymbolRef{kLeftArm, first.id}) == 1);
    // Hovering tells column, value, start and duration.
    CHECK(staff->toolTipAt(a.center()).startsWith(QStringLiteral("L.upper_arm: ")));
    CHECK(staff->toolTipAt(a.center()).contains(QStringLiteral("from beat 1.75 for 2 beats")));
}

TEST_CASE("the support columns edit as the others, and an edit that leaves no weight is refused",
          "[gui][editing][supports]") {
    Editor e;
    const ColumnKey leftSupport{Side::Left, BodyPart::Support};
    const ColumnKey rightSupport{Side::Right, BodyPart::Support};
    const ColumnKey leftThigh{Side::Left, BodyPart::Thigh};
    kg::widgets::StaffScene* staff = e.window.staff();
    const Symbol hold = *symbolAt(*e.original.column(leftSupport), 0);
    REQUIRE(hold.value == SymbolValue::hold());
    const QRectF rect = staff->symbolRect({leftSupport, hold.id});
    CHECK(staff->toolTipAt(rect.center()) ==
          QStringLiteral("L.support: hold, from beat 0 for 11.75 beats"));
    // The palette's turns: "turn clockwise 1/4" on the selected hold.
    QTest::mouseClick(e.viewport, Qt::LeftButton, {}, e.at(rect.center()));
    REQUIRE(staff->selection() == std::vector<SymbolRef>{{leftSupport, hold.id}});
    kg::widgets::SymbolPalette* palette = e.window.palette();
    const int row = 27 + 2;
    REQUIRE(kg::widgets::SymbolPalette::valueOfRow(row) == SymbolValue::turn(2, true));
    QTest::mouseClick(palette->viewport(), Qt::LeftButton, {},
                      palette->visualItemRect(palette->item(row)).center());
    CHECK(findSymbol(*e.score().column(leftSupport), hold.id)->value == SymbolValue::turn(2, true));
    CHECK(staff->toolTipAt(staff->symbolRect({leftSupport, hold.id}).center())
              .startsWith(QStringLiteral("L.support: turn clockwise 1/4, from beat 0")));
    // + and - change a turn's amount by an eighth; a digit makes it a step, but not at the start,
    // where no step can be read (the starting position): refused, said, kept.
    QTest::keyClick(e.viewport, Qt::Key_Plus);
    CHECK(findSymbol(*e.score().column(leftSupport), hold.id)->value == SymbolValue::turn(3, true));
    QTest::keyClick(e.viewport, Qt::Key_8);
    CHECK(findSymbol(*e.score().column(leftSupport), hold.id)->value == SymbolValue::turn(3, true));
    CHECK(e.window.statusBar()->currentMessage().contains(QStringLiteral("starting position")));
    e.undo().undo();
    e.checkUndoRestores();

    auto drop = [&](const ColumnKey& column, std::int64_t tick, const char* value) {
        QMimeData mime;
        mime.setData(kg::widgets::StaffScene::kValueMimeType, value);
        QGraphicsSceneDragDropEvent event(QEvent::GraphicsSceneDrop);
        event.setScenePos(
            QPointF(kg::widgets::StaffScene::columnCentre(column), staff->yOfTick(tick)));
        event.setMimeData(&mime);
        event.setProposedAction(Qt::CopyAction);
        QApplication::sendEvent(staff, &event);
    };
    // A gesture of the left leg while both feet stand frees the left leg: one undo step.
    drop(leftThigh, 240, "forward/middle");
    const Symbol* lifted = symbolAt(*e.score().column(leftThigh), 240);
    REQUIRE(lifted);
    CHECK_FALSE(symbolAt(*e.score().column(leftSupport), lifted->start));
    CHECK(symbolAt(*e.score().column(leftSupport), lifted->end()));
    CHECK(e.undo().count() == 1);
    e.checkUndoRestores();
    // With the right foot's hold deleted nothing would carry the weight: refused, said, kept.
    staff->select({{rightSupport, symbolAt(*e.score().column(rightSupport), 0)->id}});
    staff->deleteSelection();
    const Score before = e.score();
    drop(leftThigh, 240, "forward/middle");
    CHECK(e.score() == before);
    CHECK(e.window.statusBar()->currentMessage().contains(
        QStringLiteral("frees it, but the right foot is not on the floor")));
}

TEST_CASE("after drags of gestures and steps the motion is a whole synthesis of the score",
          "[gui][editing][supports]") {
    // A drag step is synthesized once over the undo of the step before it and the new one
    // (widgets/scoredocument.cpp): what the drag leaves must be what synthesizing the score it
    // leaves from nothing gives, bit for bit.
    Editor e;
    const ColumnKey leftSupport{Side::Left, BodyPart::Support};
    const ScoreColumn& supports = *e.original.column(leftSupport);
    const Symbol* step = nullptr;
    for (const Symbol& s : supports.symbols)
        if (s.value.isDirection() && s.start > 0 && !step)
            step = &s;
    REQUIRE(step);
    const Symbol arm = symbolStartingAt(e.original, 840);
    const std::vector<std::pair<ColumnKey, std::uint64_t>> dragged{{kLeftArm, arm.id},
                                                                   {leftSupport, step->id}};
    for (const auto& [column, id] : dragged) {
        INFO(columnKeyText(column));
        const QRectF rect = e.window.staff()->symbolRect({column, id});
        REQUIRE_FALSE(rect.isEmpty());
        const QPoint from = e.at(rect.center());
        QTest::mousePress(e.viewport, Qt::LeftButton, {}, from);
        for (int dy : {-12, -24, -36, -24, -12, 12, 24, -12}) // up, back, below, up again
            QTest::mouseMove(e.viewport, from + QPoint(0, dy));
        QTest::mouseRelease(e.viewport, Qt::LeftButton, {}, from + QPoint(0, -12));
        const Symbol* before = findSymbol(*e.original.column(column), id);
        const Symbol* after = findSymbol(*e.score().column(column), id);
        REQUIRE(after);
        // Moved a grid step later (a step's touch-down: docs/supports.md section 6).
        CHECK(after->start == before->start + 120);
        auto whole =
            kg::core::startSynthesizer({.source = &e.window.document().clip(),
                                        .skeleton = &e.window.document().skeleton(),
                                        .sourceNotation = &e.window.scoreDocument().sourceScore(),
                                        .conversion = &kg::core::ConversionTemplate::standard()},
                                       e.score());
        REQUIRE(whole);
        CHECK(framesThatDiffer(e.frames(), (*whole)->frames(),
                               e.window.document().clip().channelCount()) == 0);
    }
}
