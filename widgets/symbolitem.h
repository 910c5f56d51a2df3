#pragma once
// One direction symbol on the staff. It paints itself with the shared painter, shows whether it
// is selected and whether it differs from the source (the edited segments), and changes the
// cursor over its ends, which stretch it.

#include "notation/scoreclipboard.h"

#include <QGraphicsItem>

namespace kg::widgets {

class SymbolItem : public QGraphicsItem {
public:
    enum { Type = UserType + 1 };
    // Where a press on the item grabs it.
    enum class Grip { Body, StartEdge, EndEdge };

    SymbolItem(const QRectF& rect, const core::SymbolRef& ref, const core::Symbol& symbol,
               bool leftColumn, bool edited);
    int type() const override { return Type; }
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override;

    const core::SymbolRef& ref() const { return m_ref; }
    const core::Symbol& symbol() const { return m_symbol; }
    bool edited() const { return m_edited; }
    // True when the item already shows `symbol` as it is (so a refresh can keep it).
    bool shows(const core::Symbol& symbol, bool edited) const {
        return edited == m_edited && symbol.start == m_symbol.start &&
               symbol.duration == m_symbol.duration && symbol.value == m_symbol.value;
    }
    const QRectF& rect() const { return m_rect; }
    // Shows `symbol` (of the same id) at `rect` from now on: an edit moves or reshapes the item
    // it has, for replacing it (a removal and an addition) costs the scene a pass over all its
    // items.
    void reshow(const QRectF& rect, const core::Symbol& symbol, bool edited);
    // Near the top (the end, later in time) or the bottom (the start) edge, or the body.
    Grip gripAt(const QPointF& scenePos) const;

protected:
    void hoverMoveEvent(QGraphicsSceneHoverEvent* event) override;

private:
    QRectF m_rect;
    core::SymbolRef m_ref;
    core::Symbol m_symbol;
    bool m_left;
    bool m_edited;
};

} // namespace kg::widgets
