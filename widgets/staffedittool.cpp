#include "widgets/staffedittool.h"

#include "notation/supportedits.h"

#include "widgets/scoredocument.h"
#include "widgets/staffscene.h"
#include "widgets/symbolitem.h"
#include "widgets/symbolpainter.h"

#include "synthesis/synthesisplan.h"

#include <QApplication>
#include <QClipboard>
#include <QGraphicsSceneContextMenuEvent>
#include <QGraphicsSceneDragDropEvent>
#include <QGraphicsSceneMouseEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMimeData>
#include <QPainter>

#include <algorithm>
#include <array>
#include <cmath>

namespace kg::widgets {

namespace {

const QString kSymbolsMimeType = QStringLiteral("application/x-kinetograph-symbols");
constexpr std::int64_t kInsertTicks = core::kTicksPerBeat; // a dropped symbol lasts a beat

// The numeric keypad as a compass seen from above, the performer facing up (8 forward).
std::optional<core::Direction> directionOfKey(int key) {
    using core::Direction;
    constexpr std::array<Direction, 9> kKeypad = {
        Direction::LeftBackward, Direction::Backward, Direction::RightBackward, // 1 2 3
        Direction::Left,         Direction::Place,    Direction::Right,         // 4 5 6
        Direction::LeftForward,  Direction::Forward,  Direction::RightForward}; // 7 8 9
    if (key < Qt::Key_1 || key > Qt::Key_9)
        return std::nullopt;
    return kKeypad[static_cast<std::size_t>(key - Qt::Key_1)];
}

core::Level raised(core::Level level, int steps) {
    const int l = std::clamp(static_cast<int>(level) - steps, 0, 2); // High = 0
    return static_cast<core::Level>(l);
}

QIcon symbolIcon(const core::SymbolValue& value) {
    QPixmap pixmap(20, 28);
    pixmap.fill(Qt::white);
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing);
    paintSymbol(painter, QRectF(3, 2, 14, 24), value, false, Qt::black);
    return QIcon(pixmap);
}

} // namespace

StaffEditTool::StaffEditTool(StaffScene& scene, ScoreDocument& document)
    : QObject(&scene), m_scene(scene), m_document(document) {}

std::int64_t StaffEditTool::snapped(std::int64_t tick, bool free) const {
    const core::NotationSettings& s = m_scene.score()->settings;
    if (free) { // the nearest frame
        const auto frame = static_cast<std::int64_t>(
            std::llround(core::beatFrame(static_cast<double>(tick) / core::kTicksPerBeat, s)));
        return core::frameTick(frame, s);
    }
    const std::int64_t grid = s.gridTicks();
    return static_cast<std::int64_t>(
               std::llround(static_cast<double>(tick) / static_cast<double>(grid))) *
           grid;
}

bool StaffEditTool::editDocument(std::vector<core::Edit> edits, const QString& text) {
    if (edits.empty())
        return false;
    if (m_document.edit(std::move(edits), text))
        return true;
    emit editRefused(m_document.lastRefusal());
    return false;
}

bool StaffEditTool::mousePressEvent(QGraphicsSceneMouseEvent* event) {
    const QPointF p = event->scenePos();
    if (std::optional<core::ColumnKey> column = m_scene.columnAtX(p.x()))
        m_targetColumn = column;
    SymbolItem* item = m_scene.score() ? m_scene.symbolItemAt(p) : nullptr;
    if (!item || event->button() != Qt::LeftButton)
        return false;
    const core::SymbolRef ref = item->ref();
    if (event->modifiers() & Qt::ShiftModifier) {
        item->setSelected(!item->isSelected());
        event->accept();
        return true;
    }
    if (!item->isSelected())
        m_scene.select({ref});
    m_drag = startDrag(*item, p);
    event->accept();
    return true;
}

StaffEditTool::Drag StaffEditTool::startDrag(const SymbolItem& item, const QPointF& p) {
    const core::SymbolRef ref = item.ref();
    const core::Score& score = *m_scene.score();
    const core::Symbol* symbol = core::findSymbol(*score.column(ref.column), ref.id);
    Drag drag;
    drag.grip = static_cast<int>(item.gripAt(p));
    drag.grabbed = ref;
    drag.pressTick = m_scene.tickAtY(p.y());
    drag.start = symbol->start;
    drag.end = symbol->end();
    drag.before = score;
    // A move takes the whole selection along; a stretch only the grabbed symbol.
    if (drag.grip == static_cast<int>(SymbolItem::Grip::Body)) {
        for (const core::SymbolRef& moving : m_scene.selection())
            if (const core::Symbol* s = core::findSymbol(*score.column(moving.column), moving.id))
                drag.lifted[moving] = *s;
    } else {
        drag.lifted[ref] = *symbol;
    }
    drag.gesture = m_document.beginGesture();
    return drag;
}

bool StaffEditTool::mouseMoveEvent(QGraphicsSceneMouseEvent* event) {
    if (!m_drag)
        return false;
    dragTo(event->scenePos(), event->modifiers() & Qt::ControlModifier);
    event->accept();
    return true;
}

// A step dragged by its body or its start moves its touch-down: the other foot's steps around it
// follow (core::retimeStep; their edits into `otherFoot`), and its end stays at the other foot's
// touch-down. False (and the refusal said) when the touch-down would pass the other foot's.
bool StaffEditTool::retimeDraggedStep(std::pair<core::SymbolRef, core::Symbol>& placed,
                                      std::vector<core::Edit>& otherFoot) {
    const Drag& d = *m_drag;
    if (d.grip == static_cast<int>(SymbolItem::Grip::EndEdge))
        return true;
    auto& [ref, symbol] = placed;
    core::Result<std::optional<core::StepRetiming>> retiming =
        core::retimeStep(d.before, ref.column, ref.id, symbol.start, symbol.end(),
                         d.grip == static_cast<int>(SymbolItem::Grip::Body));
    if (!retiming) {
        emit editRefused(QString::fromStdString(retiming.error().message));
        return false;
    }
    if (*retiming) {
        symbol.duration = (*retiming)->end - symbol.start;
        otherFoot = (*retiming)->otherFoot;
    }
    return true;
}

// The new span of every dragged symbol at scenePos, from the state at the press: moved as a
// block kept inside the motion, or the grabbed one stretched by the edge it was taken by.
std::vector<std::pair<core::SymbolRef, core::Symbol>>
StaffEditTool::draggedSpans(const QPointF& scenePos, bool free) const {
    const Drag& d = *m_drag;
    const std::int64_t delta = m_scene.tickAtY(scenePos.y()) - d.pressTick;
    const std::int64_t least =
        free ? std::max<std::int64_t>(1, core::frameTick(1, m_scene.score()->settings))
             : m_scene.score()->settings.gridTicks();
    const std::int64_t endTick = d.before.endTick();
    std::vector<std::pair<core::SymbolRef, core::Symbol>> placed;
    if (d.grip == static_cast<int>(SymbolItem::Grip::Body)) {
        std::int64_t first = endTick, last = 0; // the selection's span, kept inside the motion
        for (const auto& [ref, symbol] : d.lifted) {
            first = std::min(first, symbol.start);
            last = std::max(last, symbol.end());
        }
        const std::int64_t shift =
            std::clamp(snapped(d.start + delta, free) - d.start, -first, endTick - last);
        for (auto [ref, symbol] : d.lifted) {
            symbol.start += shift;
            placed.emplace_back(ref, symbol);
        }
    } else {
        core::Symbol symbol = d.lifted.at(d.grabbed);
        const bool endEdge = d.grip == static_cast<int>(SymbolItem::Grip::EndEdge);
        const std::int64_t start =
            endEdge ? d.start
                    : std::clamp(snapped(d.start + delta, free), std::int64_t{0}, d.end - least);
        const std::int64_t end =
            endEdge ? std::clamp(snapped(d.end + delta, free), d.start + least, endTick) : d.end;
        symbol.start = start;
        symbol.duration = end - start;
        placed.emplace_back(d.grabbed, symbol);
    }
    return placed;
}

void StaffEditTool::dragTo(const QPointF& scenePos, bool free) {
    const Drag& d = *m_drag;
    std::vector<std::pair<core::SymbolRef, core::Symbol>> placed = draggedSpans(scenePos, free);
    std::vector<core::Edit> otherFoot;
    if (placed.size() == 1 && !retimeDraggedStep(placed.front(), otherFoot))
        return;
    // Lift the dragged symbols, cut back what their new spans cover, put them down.
    core::Score work = d.before;
    std::vector<core::Edit> edits;
    auto add = [&](core::Edit e) {
        if (core::applyEdit(work, e))
            edits.push_back(std::move(e));
    };
    bool changed = false;
    for (const auto& [ref, symbol] : placed) {
        const core::Symbol& was = d.lifted.at(ref);
        changed = changed || symbol.start != was.start || symbol.duration != was.duration;
        add(core::DeleteEdit{ref.column, ref.id});
    }
    for (const core::Edit& e : otherFoot)
        add(e);
    if (changed)
        for (const auto& [ref, symbol] : placed) {
            for (core::Edit& e : core::clearEdits(work, ref.column, symbol.start, symbol.end()))
                add(std::move(e));
            add(core::InsertEdit{ref.column, symbol});
        }
    if (!changed)
        edits.clear(); // back where it started: no step at all
    const QString text = d.grip == static_cast<int>(SymbolItem::Grip::Body) ? tr("Move symbol")
                                                                            : tr("Stretch symbol");
    if (!m_document.gestureEdit(d.gesture, std::move(edits), text))
        emit editRefused(m_document.lastRefusal());
}

bool StaffEditTool::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
    if (!m_drag)
        return false;
    m_drag.reset();
    event->accept();
    return true;
}

std::vector<core::Edit>
StaffEditTool::valueEdits(const std::function<core::SymbolValue(core::SymbolValue)>& change) {
    std::vector<core::Edit> edits;
    for (const core::SymbolRef& ref : m_scene.selection())
        if (const core::Symbol* s = core::findSymbol(*m_scene.score()->column(ref.column), ref.id))
            if (const core::SymbolValue value = change(s->value); !(value == s->value))
                edits.push_back(core::SetValueEdit{ref.column, ref.id, value});
    return edits;
}

void StaffEditTool::setSelectionValue(const core::SymbolValue& value) {
    editDocument(valueEdits([&](core::SymbolValue) { return value; }), tr("Set symbol"));
}

bool StaffEditTool::keyPressEvent(QKeyEvent* event) {
    if (!m_scene.score())
        return false;
    if (std::optional<core::Direction> direction = directionOfKey(event->key())) {
        editDocument(valueEdits([&](core::SymbolValue v) {
                         return core::SymbolValue{*direction, v.level};
                     }),
                     tr("Set direction"));
    } else if (event->key() == Qt::Key_Plus || event->key() == Qt::Key_Equal ||
               event->key() == Qt::Key_Minus) {
        // A level up or down; a turn's amount by an eighth; a hold has neither.
        const int steps = event->key() == Qt::Key_Minus ? -1 : 1;
        editDocument(valueEdits([&](core::SymbolValue v) {
                         if (v.sign == core::Sign::Turn)
                             return core::SymbolValue::turn(
                                 std::clamp(v.turnEighths + steps, 1, core::kMaxTurnEighths),
                                 v.clockwise);
                         if (v.sign == core::Sign::Hold)
                             return v;
                         return core::SymbolValue{v.direction, raised(v.level, steps)};
                     }),
                     tr("Change level"));
    } else if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
        deleteSelection();
    } else {
        return false;
    }
    event->accept();
    return true;
}

void StaffEditTool::deleteSelection() {
    std::vector<core::Edit> edits;
    for (const core::SymbolRef& ref : m_scene.selection())
        edits.push_back(core::DeleteEdit{ref.column, ref.id});
    editDocument(std::move(edits), tr("Delete symbols"));
}

void StaffEditTool::copySelection() {
    if (!m_scene.score() || m_scene.selection().empty())
        return;
    const std::string text =
        core::copiedText(core::copySymbols(*m_scene.score(), m_scene.selection()));
    auto* mime = new QMimeData;
    mime->setData(kSymbolsMimeType, QByteArray::fromStdString(text));
    mime->setText(QString::fromStdString(text));
    QApplication::clipboard()->setMimeData(mime);
}

void StaffEditTool::cutSelection() {
    copySelection();
    deleteSelection();
}

void StaffEditTool::paste() {
    const QMimeData* mime = QApplication::clipboard()->mimeData();
    if (!m_scene.score() || !mime)
        return;
    const QByteArray data =
        mime->hasFormat(kSymbolsMimeType) ? mime->data(kSymbolsMimeType) : mime->text().toUtf8();
    std::optional<std::vector<core::CopiedSymbol>> copied =
        core::parseCopiedText(std::string_view(data.constData(), static_cast<size_t>(data.size())));
    if (!copied) {
        emit editRefused(tr("The clipboard holds no symbols."));
        return;
    }
    core::Result<std::vector<core::Edit>> edits = core::pasteEdits(
        *m_scene.score(), *copied, snapped(m_scene.playheadTick(), false), m_targetColumn);
    if (!edits) {
        emit editRefused(QString::fromStdString(edits.error().message));
        return;
    }
    editDocument(std::move(edits).value(), tr("Paste symbols"));
}

void StaffEditTool::insertAt(const core::ColumnKey& key, std::int64_t tick,
                             const core::SymbolValue& value) {
    // A beat from the grid point at or before `tick`, shortened to the gap it falls in.
    const std::int64_t grid = m_scene.score()->settings.gridTicks();
    const std::int64_t start =
        std::clamp<std::int64_t>(tick / grid * grid, 0, m_scene.score()->endTick());
    std::int64_t end = std::min(start + kInsertTicks, m_scene.score()->endTick());
    for (const core::Symbol& s : m_scene.score()->column(key)->symbols)
        if (s.start >= start)
            end = std::min(end, s.start);
    editDocument({core::InsertEdit{key, core::Symbol{0, start, end - start, value, std::nullopt}}},
                 tr("Insert symbol"));
}

void StaffEditTool::fillValueMenu(QMenu& menu) {
    QMenu* directions = menu.addMenu(tr("Direction"));
    for (int d = 0; d < 9; ++d) {
        const auto direction = static_cast<core::Direction>(d);
        directions->addAction(symbolIcon({direction, core::Level::Middle}),
                              QString::fromUtf8(core::directionName(direction).data()), this,
                              [this, direction] {
                                  editDocument(valueEdits([&](core::SymbolValue v) {
                                                   return core::SymbolValue{direction, v.level};
                                               }),
                                               tr("Set direction"));
                              });
    }
    QMenu* levels = menu.addMenu(tr("Level"));
    for (int l = 0; l < 3; ++l) {
        const auto level = static_cast<core::Level>(l);
        levels->addAction(symbolIcon({core::Direction::Forward, level}),
                          QString::fromUtf8(core::levelName(level).data()), this, [this, level] {
                              editDocument(valueEdits([&](core::SymbolValue v) {
                                               return core::SymbolValue{v.direction, level};
                                           }),
                                           tr("Set level"));
                          });
    }
}

bool StaffEditTool::contextMenuEvent(QGraphicsSceneContextMenuEvent* event) {
    if (!m_scene.score())
        return false;
    const QPointF p = event->scenePos();
    QMenu menu;
    if (SymbolItem* item = m_scene.symbolItemAt(p)) {
        if (!item->isSelected())
            m_scene.select({item->ref()});
        fillValueMenu(menu);
        menu.addSeparator();
        menu.addAction(tr("Cut"), this, &StaffEditTool::cutSelection);
        menu.addAction(tr("Copy"), this, &StaffEditTool::copySelection);
        menu.addAction(tr("Delete"), this, &StaffEditTool::deleteSelection);
        menu.addSeparator();
        menu.addAction(tr("Find Similar..."), &m_scene, &StaffScene::findSimilarRequested);
    } else if (std::optional<core::ColumnKey> key = m_scene.columnAtX(p.x()); key && p.y() <= 0) {
        m_targetColumn = key;
        const std::int64_t tick = m_scene.tickAtY(p.y());
        menu.addAction(tr("Insert Place Here"), this,
                       [this, key = *key, tick] { insertAt(key, tick, core::SymbolValue{}); });
        menu.addAction(tr("Paste"), this, &StaffEditTool::paste);
    } else {
        return false;
    }
    menu.exec(event->screenPos());
    event->accept();
    return true;
}

void StaffEditTool::dragEnterEvent(QGraphicsSceneDragDropEvent* event) {
    event->setAccepted(event->mimeData()->hasFormat(StaffScene::kValueMimeType));
}

void StaffEditTool::dragMoveEvent(QGraphicsSceneDragDropEvent* event) {
    const QPointF p = event->scenePos();
    event->setAccepted(event->mimeData()->hasFormat(StaffScene::kValueMimeType) &&
                       (m_scene.symbolItemAt(p) || (m_scene.columnAtX(p.x()) && p.y() <= 0)));
}

void StaffEditTool::dropEvent(QGraphicsSceneDragDropEvent* event) {
    const QByteArray data = event->mimeData()->data(StaffScene::kValueMimeType);
    const std::optional<core::SymbolValue> value = core::parseValue(data.toStdString());
    if (!m_scene.score() || !value)
        return;
    const QPointF p = event->scenePos();
    if (SymbolItem* item = m_scene.symbolItemAt(p)) { // onto a symbol: it takes the value
        m_scene.select({item->ref()});
        setSelectionValue(*value);
    } else if (std::optional<core::ColumnKey> key = m_scene.columnAtX(p.x()); key && p.y() <= 0) {
        insertAt(*key, m_scene.tickAtY(p.y()), *value);
    }
    event->acceptProposedAction();
}

} // namespace kg::widgets
