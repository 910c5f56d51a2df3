#pragma once
// A sheet of all 27 symbols (9 directions by 3 levels) in a right-side and a left-side column,
// laid out as a reference sheet (docs/rules.md section 9): for the legend and the golden-image
// test.

#include <QImage>

namespace kg::widgets {

// The sheet on white, `cell` pixels per symbol cell (symbol 3/4 of the cell wide, 2 cells tall).
QImage renderSymbolSheet(int cell = 40);

} // namespace kg::widgets
