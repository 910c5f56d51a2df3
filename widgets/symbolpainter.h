#pragma once
// The one painter of Labanotation direction symbols (docs/rules.md section 9), used by the
// staff on screen, by export and by the palette, so they always agree.

#include "notation/symbolvalue.h"

#include <QColor>
#include <QPolygonF>
#include <QRectF>

class QPainter;

namespace kg::widgets {

// The outline of a direction symbol in `rect`: shape = direction. `leftColumn` mirrors the
// forward and backward notches to the outer (left) side; the side and diagonal shapes show the
// direction itself and are never mirrored.
QPolygonF symbolOutline(const QRectF& rect, core::Direction direction, bool leftColumn);

// Draws the symbol: outline, and the level's shading (low solid, middle a centred dot, high
// 45-degree strokes rising to the right, clipped to the outline). `ink` is the pen colour.
void paintSymbol(QPainter& painter, const QRectF& rect, const core::SymbolValue& value,
                 bool leftColumn, const QColor& ink);

} // namespace kg::widgets
