#include "widgets/symbolpainter.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace kg::widgets {

using core::Direction;

QPolygonF symbolOutline(const QRectF& r, Direction direction, bool leftColumn) {
    const double w = r.width(), h = r.height();
    const double cut = std::min(h / 3.0, w); // notch depth and corner cut: with H, never past W
    auto at = [&](double x, double y) { return QPointF(r.left() + x, r.top() + y); };
    // The notches are drawn for a right-side column and mirrored for a left-side one.
    auto outer = [&](double x, double y) { return leftColumn ? at(w - x, y) : at(x, y); };
    switch (direction) {
    case Direction::Place:
        return QPolygonF({at(0, 0), at(w, 0), at(w, h), at(0, h)});
    case Direction::Forward:
        return QPolygonF({outer(0, 0), outer(w / 2, 0), outer(w / 2, cut), outer(w, cut),
                          outer(w, h), outer(0, h)});
    case Direction::Backward:
        return QPolygonF({outer(0, 0), outer(w, 0), outer(w, h - cut), outer(w / 2, h - cut),
                          outer(w / 2, h), outer(0, h)});
    case Direction::Right:
        return QPolygonF({at(0, 0), at(w, h / 2), at(0, h)});
    case Direction::Left:
        return QPolygonF({at(w, 0), at(0, h / 2), at(w, h)});
    case Direction::RightForward:
        return QPolygonF({at(0, cut), at(w, 0), at(w, h), at(0, h)});
    case Direction::LeftForward:
        return QPolygonF({at(0, 0), at(w, cut), at(w, h), at(0, h)});
    case Direction::RightBackward:
        return QPolygonF({at(0, 0), at(w, 0), at(w, h), at(0, h - cut)});
    case Direction::LeftBackward:
        return QPolygonF({at(0, 0), at(w, 0), at(w, h - cut), at(0, h)});
    }
    return {};
}

void paintSymbol(QPainter& painter, const QRectF& rect, const core::SymbolValue& value,
                 bool leftColumn, const QColor& ink) {
    const QPolygonF outline = symbolOutline(rect, value.direction, leftColumn);
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    const double stroke = std::max(1.0, rect.width() / 14.0);
    QPen pen(ink, stroke);
    pen.setJoinStyle(Qt::MiterJoin);
    painter.setPen(pen);
    if (value.level == core::Level::Low) {
        painter.setBrush(ink);
        painter.drawPolygon(outline);
    } else {
        painter.setBrush(Qt::white);
        painter.drawPolygon(outline);
        if (value.level == core::Level::Middle) {
            const double d = rect.width() / 4.0;
            painter.setPen(Qt::NoPen);
            painter.setBrush(ink);
            painter.drawEllipse(QPointF(rect.center().x(), rect.center().y()), d / 2, d / 2);
        } else {
            // Parallel strokes rising to the right, clipped to the outline.
            QPainterPath clip;
            clip.addPolygon(outline);
            painter.setClipPath(clip, Qt::IntersectClip);
            painter.setPen(QPen(ink, std::max(0.8, stroke * 0.7)));
            const double step = std::max(3.0, rect.width() / 4.0);
            for (double x = rect.left() - rect.height(); x < rect.right(); x += step)
                painter.drawLine(QPointF(x, rect.bottom()), QPointF(x + rect.height(), rect.top()));
        }
    }
    painter.restore();
}

} // namespace kg::widgets
