#include "widgets/symbolsheet.h"

#include "widgets/symbolpainter.h"

#include <QPainter>

namespace kg::widgets {

QImage renderSymbolSheet(int cell) {
    const int columns = 9, rows = 6; // R high, middle, low; L high, middle, low
    QImage image(columns * cell * 2, rows * cell * 3, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    for (int row = 0; row < rows; ++row) {
        const bool left = row >= 3;
        const auto level = static_cast<core::Level>(row % 3);
        for (int d = 0; d < columns; ++d) {
            const QRectF rect(d * cell * 2 + cell * 0.625, row * cell * 3 + cell * 0.5, cell * 0.75,
                              cell * 2.0);
            paintSymbol(painter, rect, {static_cast<core::Direction>(d), level}, left, Qt::black);
        }
    }
    return image;
}

} // namespace kg::widgets
