#pragma once
// The editing gestures on the staff, as a tool the StaffScene hands its input to (as Tiled's
// MapScene hands its events to the selected tool): select (click, Shift+click), drag to move,
// drag an end to stretch (snapping to the grid; Ctrl places freely on the frame grid), keys,
// the context menu, palette drops, copy and paste. Every change is an undoable edit of the
// ScoreDocument; the tool never changes the score itself. A dragged symbol wins: what its new
// span covers is cut back, and the span it leaves becomes a hold (a gap in the column).

#include "notation/scoreclipboard.h"

#include <QObject>
#include <QPointF>

#include <functional>
#include <map>
#include <optional>

class QGraphicsSceneContextMenuEvent;
class QGraphicsSceneDragDropEvent;
class QGraphicsSceneMouseEvent;
class QKeyEvent;
class QMenu;

namespace kg::widgets {

class ScoreDocument;
class StaffScene;
class SymbolItem;

class StaffEditTool : public QObject {
    Q_OBJECT
public:
    // Edits `document`'s score as `scene` shows it; both must outlive the tool (the scene owns it).
    StaffEditTool(StaffScene& scene, ScoreDocument& document);

    // The scene's input. Each returns true when the tool took the event; otherwise the scene
    // handles it (seeking, the rubber band, clearing the selection).
    bool mousePressEvent(QGraphicsSceneMouseEvent* event);
    bool mouseMoveEvent(QGraphicsSceneMouseEvent* event);
    bool mouseReleaseEvent(QGraphicsSceneMouseEvent* event);
    bool keyPressEvent(QKeyEvent* event);
    bool contextMenuEvent(QGraphicsSceneContextMenuEvent* event);
    void dragEnterEvent(QGraphicsSceneDragDropEvent* event);
    void dragMoveEvent(QGraphicsSceneDragDropEvent* event);
    void dropEvent(QGraphicsSceneDragDropEvent* event);
    // Ends a drag without another step (the scene is drawn anew).
    void cancelDrag() { m_drag.reset(); }

    // The Edit menu's commands, on the scene's selection.
    void deleteSelection();
    void copySelection();
    void cutSelection();
    // Pastes the clipboard at the playhead, into the column last clicked when it is on the
    // copied symbols' side, else into the columns they came from.
    void paste();
    // Gives the selected symbols this value (the palette's click).
    void setSelectionValue(const core::SymbolValue& value);

signals:
    // An edit was refused; `why` says what is wrong (for the status bar).
    void editRefused(const QString& why);

private:
    struct Drag {
        int grip = 0; // SymbolItem::Grip
        core::SymbolRef grabbed;
        std::int64_t pressTick = 0;
        std::int64_t start = 0, end = 0; // the grabbed symbol's span at the press
        core::Score before;              // the score at the press: each step starts from it
        std::map<core::SymbolRef, core::Symbol> lifted; // the dragged symbols at the press
        int gesture = 0;
    };

    Drag startDrag(const SymbolItem& item, const QPointF& scenePos);
    std::int64_t snapped(std::int64_t tick, bool free) const;
    std::vector<std::pair<core::SymbolRef, core::Symbol>> draggedSpans(const QPointF& scenePos,
                                                                       bool free) const;
    void dragTo(const QPointF& scenePos, bool free);
    bool retimeDraggedStep(std::pair<core::SymbolRef, core::Symbol>& placed,
                           std::vector<core::Edit>& otherFoot);
    bool editDocument(std::vector<core::Edit> edits, const QString& text);
    std::vector<core::Edit> valueEdits(const std::function<core::SymbolValue(core::SymbolValue)>&);
    void insertAt(const core::ColumnKey& key, std::int64_t tick, const core::SymbolValue& value);
    void fillValueMenu(QMenu& menu);

    StaffScene& m_scene;
    ScoreDocument& m_document;
    std::optional<Drag> m_drag;
    std::optional<core::ColumnKey> m_targetColumn;
};

} // namespace kg::widgets
