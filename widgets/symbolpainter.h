#pragma once
// The one painter of Labanotation symbols (docs/rules.md section 9, docs/supports.md section 4):
// direction symbols, hold signs and turn signs, used by the staff on screen, by export and by
// the palette, so they always agree.

#include "notation/symbolvalue.h"

#include <QColor>
#include <QPolygonF>
#include <QRectF>

#include <array>

class QPainter;

namespace kg::widgets {

// The outline of a direction symbol in `rect`: shape = direction. `leftColumn` mirrors the
// forward and backward notches to the outer (left) side; the side and diagonal shapes show the
// direction itself and are never mirrored.
QPolygonF symbolOutline(const QRectF& rect, core::Direction direction, bool leftColumn);

// Draws the symbol: a direction symbol's outline and its level's shading (low solid, middle a
// centred dot, high 45-degree strokes rising to the right, clipped to the outline); a hold's
// small open circle at the rect's bottom (the hold's start: time runs upward); a turn sign with
// its pin. `ink` is the pen colour. `visible` (null: all of it) is the part that needs painting.
void paintSymbol(QPainter& painter, const QRectF& rect, const core::SymbolValue& value,
                 bool leftColumn, const QColor& ink, const QRectF& visible = {});

// The signs of the weight the palette offers and the legend shows, in that order: the hold,
// turns clockwise of 1/8, 1/4, 1/2 and 1 whole turn, then the same counter-clockwise.
const std::array<core::SymbolValue, 9>& supportSigns();

// The turn sign's outline: a parallelogram whose ends slant down to the right for a clockwise
// turn and down to the left for a counter-clockwise one.
QPolygonF turnOutline(const QRectF& rect, bool clockwise);

} // namespace kg::widgets
