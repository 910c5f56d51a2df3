#pragma once
// The palette of all 27 symbols (9 directions in 3 levels), drawn by the shared painter. Drag
// one onto a staff column to insert it or onto a symbol to give it that value; a click gives
// the selected symbols that value.

#include "notation/symbolvalue.h"

#include <QListWidget>

namespace kg::widgets {

class SymbolPalette : public QListWidget {
    Q_OBJECT
public:
    explicit SymbolPalette(QWidget* parent = nullptr);
    // The value of entry `row` (0 to 26: rows high, middle, low of the nine directions).
    static core::SymbolValue valueOfRow(int row);

signals:
    void valueChosen(const core::SymbolValue& value);

protected:
    QMimeData* mimeData(const QList<QListWidgetItem*>& items) const override;
    QStringList mimeTypes() const override;
};

} // namespace kg::widgets
