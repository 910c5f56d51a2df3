#include "widgets/symbolitem.h"

#include "widgets/symbolpainter.h"

#include <QCursor>
#include <QGraphicsSceneHoverEvent>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>

namespace kg::widgets {
namespace {
const QColor kInk(20, 20, 20);
const QColor kSelected(30, 110, 230);
const QColor kEditedWash(255, 196, 120, 120);
} // namespace

SymbolItem::SymbolItem(const QRectF& rect, const core::SymbolRef& ref, const core::Symbol& symbol,
                       bool leftColumn, bool edited)
    : m_rect(rect), m_ref(ref), m_symbol(symbol), m_left(leftColumn), m_edited(edited) {
    // exposedRect: a long symbol paints only the part in view.
    setFlags(ItemIsSelectable | ItemUsesExtendedStyleOption);
    setAcceptHoverEvents(true);
}

void SymbolItem::reshow(const QRectF& rect, const core::Symbol& symbol, bool edited) {
    prepareGeometryChange();
    m_rect = rect;
    m_symbol = symbol;
    m_edited = edited;
    update();
}

QRectF SymbolItem::boundingRect() const {
    return m_rect.adjusted(-3, -3, 3, 3);
}

void SymbolItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
    if (m_edited)
        painter->fillRect(m_rect.adjusted(-3, -1, 3, 1), kEditedWash);
    const bool selected = isSelected();
    paintSymbol(*painter, m_rect, m_symbol.value, m_left, selected ? kSelected : kInk,
                option->exposedRect);
    if (selected) {
        QPen frame(kSelected, 1.5, Qt::DashLine);
        frame.setCosmetic(true);
        painter->setPen(frame);
        painter->setBrush(Qt::NoBrush);
        painter->drawRect(m_rect.adjusted(-2.5, -2.5, 2.5, 2.5));
    }
}

SymbolItem::Grip SymbolItem::gripAt(const QPointF& scenePos) const {
    const double edge = std::min(5.0, m_rect.height() / 4);
    if (scenePos.y() <= m_rect.top() + edge)
        return Grip::EndEdge; // time runs upward: the top is the end
    if (scenePos.y() >= m_rect.bottom() - edge)
        return Grip::StartEdge;
    return Grip::Body;
}

void SymbolItem::hoverMoveEvent(QGraphicsSceneHoverEvent* event) {
    setCursor(gripAt(event->scenePos()) == Grip::Body ? Qt::OpenHandCursor : Qt::SizeVerCursor);
}

} // namespace kg::widgets
