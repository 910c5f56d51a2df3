#include "widgets/symbolpainter.h"

#include <QFont>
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

const std::array<core::SymbolValue, 9>& supportSigns() {
    using core::SymbolValue;
    static const std::array<SymbolValue, 9> signs = {
        SymbolValue::hold(),         SymbolValue::turn(1, true),  SymbolValue::turn(2, true),
        SymbolValue::turn(4, true),  SymbolValue::turn(8, true),  SymbolValue::turn(1, false),
        SymbolValue::turn(2, false), SymbolValue::turn(4, false), SymbolValue::turn(8, false)};
    return signs;
}

QPolygonF turnOutline(const QRectF& r, bool clockwise) {
    const double slant = std::min(r.height() / 4.0, r.width() * 0.35);
    const double leftDrop = clockwise ? 0 : slant, rightDrop = clockwise ? slant : 0;
    return QPolygonF({QPointF(r.left(), r.top() + leftDrop),
                      QPointF(r.right(), r.top() + rightDrop),
                      QPointF(r.right(), r.bottom() - slant + rightDrop),
                      QPointF(r.left(), r.bottom() - slant + leftDrop)});
}

namespace {

// The hold sign: a small open circle at the start of the hold (its rect's bottom).
void paintHold(QPainter& painter, const QRectF& rect, const QColor& ink) {
    const double radius = std::min(rect.width() * 0.22, std::max(2.0, rect.height() / 2 - 1));
    painter.setPen(QPen(ink, std::max(1.0, rect.width() / 14.0)));
    painter.setBrush(Qt::white);
    painter.drawEllipse(QPointF(rect.center().x(), rect.bottom() - radius - 1), radius, radius);
}

// The turn sign and its pin: the pin's point turns from straight up (the front before the turn)
// by the amount, in the turn's sense as seen on the page; whole turns beyond the first are
// written as a number beside the pin (docs/supports.md section 4).
void paintTurn(QPainter& painter, const QRectF& rect, const core::SymbolValue& value,
               const QColor& ink) {
    // As thick as in one column, also across both.
    const double stroke = std::max(1.0, std::min(rect.width(), 18.0) / 14.0);
    painter.setPen(QPen(ink, stroke));
    painter.setBrush(Qt::white);
    painter.drawPolygon(turnOutline(rect, value.clockwise));
    const QPointF centre = rect.center();
    const double length = std::min(rect.width(), rect.height()) * 0.3;
    const double angle = (value.turnEighths % 8) * 45.0 * 3.14159265358979323846 / 180.0;
    const double sense = value.clockwise ? 1.0 : -1.0;
    const QPointF point = centre + QPointF(sense * std::sin(angle), -std::cos(angle)) * length;
    painter.drawLine(centre, point);
    painter.setPen(Qt::NoPen);
    painter.setBrush(ink);
    painter.drawEllipse(centre, length * 0.35, length * 0.35);
    if (value.turnEighths >= 8) {
        QFont font = painter.font();
        font.setPixelSize(std::max(6, static_cast<int>(length * 1.2)));
        painter.setFont(font);
        painter.setPen(ink);
        painter.drawText(QRectF(centre.x() - length * 1.6, centre.y() + length * 0.5, length * 3.2,
                                length * 1.6),
                         Qt::AlignCenter, QString::number(value.turnEighths / 8));
    }
}

// The high level's strokes: 45-degree lines rising to the right, `step` apart along the bottom,
// each drawn only where it crosses the band of `rect` within `visible` (with a margin for the
// pen): a symbol held for minutes is thousands of pixels tall, and a scroll step shows 40 of
// them. The lines are the same wherever they are cut, so a partial repaint matches a whole one.
void paintStrokes(QPainter& painter, const QRectF& rect, double step, const QRectF& visible) {
    const double margin = 4;
    const double y0 = visible.isNull() ? rect.top() : std::max(rect.top(), visible.top() - margin);
    const double y1 =
        visible.isNull() ? rect.bottom() : std::min(rect.bottom(), visible.bottom() + margin);
    if (y0 > y1)
        return;
    // The line from (x, bottom) to (x + height, top) is at x + (bottom - y) at height y.
    const double first = rect.left() - rect.height();
    const double from = rect.left() - (rect.bottom() - y0),
                 to = rect.right() - (rect.bottom() - y1);
    const double k0 = std::max(0.0, std::floor((from - first) / step));
    for (double x = first + k0 * step; x < rect.right() && x <= to; x += step)
        painter.drawLine(QPointF(x + rect.bottom() - y1, y1), QPointF(x + rect.bottom() - y0, y0));
}

} // namespace

void paintSymbol(QPainter& painter, const QRectF& rect, const core::SymbolValue& value,
                 bool leftColumn, const QColor& ink, const QRectF& visible) {
    if (!value.isDirection()) {
        painter.save();
        painter.setRenderHint(QPainter::Antialiasing, true);
        if (value.sign == core::Sign::Hold)
            paintHold(painter, rect, ink);
        else
            paintTurn(painter, rect, value, ink);
        painter.restore();
        return;
    }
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
            paintStrokes(painter, rect, std::max(3.0, rect.width() / 4.0), visible);
        }
    }
    painter.restore();
}

} // namespace kg::widgets
