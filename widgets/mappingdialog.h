#pragma once
// The joint-mapping dialog: per column the proximal and distal joints, the facing joints, the
// up axis and the position-channel rule. It opens filled from the suggestion and says how sure
// that is; presets (built in, or files) load and save; choosing a row highlights its joints in
// the preview; a wrong choice is explained on its row and OK waits until all are right.

#include "mapping/mappingsuggest.h"

#include <QDialog>

#include <vector>

class QComboBox;
class QLabel;
class QLayout;
class QPushButton;
class QTableWidget;

namespace kg::widgets {

class MappingDialog : public QDialog {
    Q_OBJECT
public:
    MappingDialog(const core::Clip& clip, const core::MappingSuggestion& suggestion,
                  QWidget* parent = nullptr);

    // The mapping as the dialog shows it now.
    core::JointMapping mapping() const;
    void setMapping(const core::JointMapping& mapping);
    // Loads a preset file (or a built-in one, ":/mappings/..."); false with the reason shown.
    bool loadPreset(const QString& path);
    bool savePreset(const QString& path);
    // The table's row of a column, and its joint choosers (for tests and the code below).
    int rowOf(const core::ColumnKey& key) const;
    QComboBox* proximalChooser(int row) const;
    QComboBox* distalChooser(int row) const;
    // The explanation shown on a row ("" when the row is right), and under the table.
    QString rowProblem(int row) const;
    QString problem() const;
    // The built-in presets (resource paths).
    static QStringList builtInPresets();

signals:
    // The nodes of the chosen row (for the preview to highlight).
    void jointsHighlighted(const std::vector<int>& nodes);

private:
    // The parts of the dialog, top to bottom.
    QLabel* createSureness(const core::MappingSuggestion& suggestion);
    QLayout* createPresetRow();
    void showEvidence(const core::MappingSuggestion& suggestion);
    QTableWidget* createTable();
    QLayout* createFacingForm();
    QComboBox* jointChooser(bool allowNone);
    void choose(QComboBox* chooser, const std::string& name);
    static std::string chosen(const QComboBox* chooser);
    void check();
    void highlightRow(int row);

    const core::Clip& m_clip;
    std::vector<core::ColumnKey> m_columns;
    QTableWidget* m_table = nullptr;
    QComboBox* m_leftHip = nullptr;
    QComboBox* m_rightHip = nullptr;
    QComboBox* m_up = nullptr;
    QComboBox* m_rule = nullptr;
    QComboBox* m_presets = nullptr;
    QLabel* m_sureness = nullptr;
    QLabel* m_problem = nullptr;
    QPushButton* m_ok = nullptr;
    std::string m_name;
};

} // namespace kg::widgets
