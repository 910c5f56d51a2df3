#pragma once
// Page Setup for printing and exporting pages (docs/printing.md): the title, the paper and its
// orientation, the staff's scale, bars per staff (or as many as fit), the key page and the
// resolution of PNG pages. What it shows updates as it changes: the pages it makes.

#include "widgets/printlayout.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace kg::widgets {

class PrintOptionsDialog : public QDialog {
    Q_OBJECT
public:
    // `score` (not owned) is the one the pages are counted for; its title is the default.
    PrintOptionsDialog(const core::Score& score, const PrintOptions& options, int dpi,
                       QWidget* parent = nullptr);
    // The options as set; the title empty when it is the file's name (nothing typed).
    PrintOptions options() const;
    int dpi() const;

private:
    QFormLayout* createForm(const PrintOptions& options, int dpi); // the options, a row each
    void updateSummary();

    const core::Score& m_score;
    PrintOptions m_base;
    QLineEdit* m_title = nullptr;
    QComboBox* m_paper = nullptr;
    QCheckBox* m_landscape = nullptr;
    QDoubleSpinBox* m_scale = nullptr;
    QSpinBox* m_barsPerStaff = nullptr;
    QSpinBox* m_stavesPerPage = nullptr;
    QCheckBox* m_key = nullptr;
    QSpinBox* m_dpi = nullptr;
    QLabel* m_summary = nullptr;
};

} // namespace kg::widgets
