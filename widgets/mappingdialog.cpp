#include "widgets/mappingdialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace kg::widgets {
namespace {

enum Column { kPart, kProximal, kDistal, kProblem };
const QString kNone = QObject::tr("(not mapped)");

// The columns in doubt (placed by shape alone, or not at all) first, each group in staff order:
// the rows a user must look at are the ones on top.
std::vector<core::ColumnKey> doubtsFirst(const core::MappingSuggestion& suggestion) {
    std::vector<core::ColumnKey> out;
    for (const core::ColumnEvidence& doubt : suggestion.doubts())
        out.push_back(doubt.column);
    for (const core::ColumnKey& key : core::mappableColumns())
        if (std::find(out.begin(), out.end(), key) == out.end())
            out.push_back(key);
    return out;
}

bool descends(const core::Clip& clip, int node, int ancestor) {
    for (int n = clip.nodes[static_cast<std::size_t>(node)].parent; n >= 0;
         n = clip.nodes[static_cast<std::size_t>(n)].parent)
        if (n == ancestor)
            return true;
    return false;
}

} // namespace

MappingDialog::MappingDialog(const core::Clip& clip, const core::MappingSuggestion& suggestion,
                             QWidget* parent)
    : QDialog(parent), m_clip(clip), m_columns(doubtsFirst(suggestion)) {
    setObjectName(QStringLiteral("mappingDialog"));
    setWindowTitle(tr("Joint Mapping"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(createSureness(suggestion));
    layout->addLayout(createPresetRow());
    layout->addWidget(createTable(), 1);
    showEvidence(suggestion);
    layout->addLayout(createFacingForm());
    m_problem = new QLabel(this);
    m_problem->setObjectName(QStringLiteral("mappingProblem"));
    m_problem->setWordWrap(true);
    m_problem->setStyleSheet(QStringLiteral("color: #b00020"));
    layout->addWidget(m_problem);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    m_ok = buttons->button(QDialogButtonBox::Ok);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    setMapping(suggestion.mapping);
    resize(820, 720);
}

QLabel* MappingDialog::createSureness(const core::MappingSuggestion& suggestion) {
    m_sureness = new QLabel(this);
    m_sureness->setObjectName(QStringLiteral("mappingSureness"));
    m_sureness->setWordWrap(true);
    const int percent = static_cast<int>(std::lround(suggestion.confidence * 100));
    m_sureness->setText(
        suggestion.sure
            ? tr("Suggested for a %1 skeleton: every column placed by name, or as the mirror "
                 "of the other side's (%2%).")
                  .arg(QString::fromStdString(suggestion.family))
                  .arg(percent)
            : tr("<b>Not sure</b> (%1%): %2 column(s) in doubt (in bold, on top: placed by the "
                 "skeleton's shape alone, by names it contradicts, or not at all). Check them; "
                 "hover a "
                 "column for why.")
                  .arg(percent)
                  .arg(suggestion.doubts().size()));
    return m_sureness;
}

QLayout* MappingDialog::createPresetRow() {
    auto* presetRow = new QHBoxLayout;
    m_presets = new QComboBox(this);
    m_presets->addItem(tr("Built-in presets..."));
    for (const QString& preset : builtInPresets())
        m_presets->addItem(QFileInfo(preset).baseName(), preset);
    connect(m_presets, &QComboBox::activated, this, [this](int index) {
        if (index > 0)
            loadPreset(m_presets->itemData(index).toString());
        m_presets->setCurrentIndex(0);
    });
    auto* load = new QPushButton(tr("Load Preset..."), this);
    auto* save = new QPushButton(tr("Save Preset..."), this);
    connect(load, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load Mapping Preset"), {},
                                                          tr("Mapping presets (*.json)"));
        if (!path.isEmpty())
            loadPreset(path);
    });
    connect(save, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save Mapping Preset"), {},
                                                          tr("Mapping presets (*.json)"));
        if (!path.isEmpty())
            savePreset(path);
    });
    presetRow->addWidget(m_presets, 1);
    presetRow->addWidget(load);
    presetRow->addWidget(save);
    return presetRow;
}

QTableWidget* MappingDialog::createTable() {
    m_table = new QTableWidget(static_cast<int>(m_columns.size()), 4, this);
    m_table->setObjectName(QStringLiteral("mappingTable"));
    m_table->setHorizontalHeaderLabels(
        {tr("Column"), tr("Proximal joint"), tr("Distal joint"), tr("Check")});
    m_table->horizontalHeader()->setSectionResizeMode(kProblem, QHeaderView::Stretch);
    m_table->setColumnWidth(kPart, 100);
    m_table->setColumnWidth(kProximal, 190);
    m_table->setColumnWidth(kDistal, 190);
    m_table->verticalHeader()->hide();
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    for (int row = 0; row < static_cast<int>(m_columns.size()); ++row) {
        auto* part = new QTableWidgetItem(
            QString::fromStdString(core::columnKeyText(m_columns[static_cast<std::size_t>(row)])));
        part->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        m_table->setItem(row, kPart, part);
        m_table->setCellWidget(row, kProximal, jointChooser(true));
        m_table->setCellWidget(row, kDistal, jointChooser(true));
        auto* problemItem = new QTableWidgetItem;
        problemItem->setFlags(Qt::ItemIsEnabled);
        m_table->setItem(row, kProblem, problemItem);
    }
    connect(m_table, &QTableWidget::currentCellChanged, this,
            [this](int row) { highlightRow(row); });
    return m_table;
}

// What placed each column, on the column's cell: in bold where it is in doubt.
void MappingDialog::showEvidence(const core::MappingSuggestion& suggestion) {
    for (const core::ColumnEvidence& e : suggestion.evidence)
        for (int row = 0; row < static_cast<int>(m_columns.size()); ++row) {
            if (m_columns[static_cast<std::size_t>(row)] != e.column)
                continue;
            QTableWidgetItem* part = m_table->item(row, kPart);
            part->setToolTip(
                tr("By %1: %2")
                    .arg(QString::fromStdString(std::string(core::evidenceName(e.how))),
                         QString::fromStdString(e.why)));
            QFont font = part->font();
            font.setBold(e.how == core::MappingEvidence::Shape ||
                         e.how == core::MappingEvidence::Missing);
            part->setFont(font);
        }
}

QLayout* MappingDialog::createFacingForm() {
    auto* form = new QFormLayout;
    m_leftHip = jointChooser(true);
    m_rightHip = jointChooser(true);
    m_leftHip->setItemText(0, tr("(from the left thigh)"));
    m_rightHip->setItemText(0, tr("(from the right thigh)"));
    m_up = new QComboBox(this);
    m_up->addItem(tr("Y up"));
    m_up->addItem(tr("Z up"));
    m_rule = new QComboBox(this);
    m_rule->addItem(tr("Detect when reading"));
    m_rule->addItem(tr("Replace the offset"));
    m_rule->addItem(tr("Add to the offset"));
    form->addRow(tr("Facing: left hip"), m_leftHip);
    form->addRow(tr("Facing: right hip"), m_rightHip);
    form->addRow(tr("Up axis"), m_up);
    form->addRow(tr("Position channels"), m_rule);
    for (QComboBox* c : {m_leftHip, m_rightHip})
        connect(c, &QComboBox::currentIndexChanged, this, &MappingDialog::check);

    return form;
}

QComboBox* MappingDialog::jointChooser(bool allowNone) {
    auto* chooser = new QComboBox(this);
    if (allowNone)
        chooser->addItem(kNone, -1);
    for (int node = 0; node < static_cast<int>(m_clip.nodes.size()); ++node)
        chooser->addItem(QString::fromStdString(m_clip.displayName(node)), node);
    connect(chooser, &QComboBox::currentIndexChanged, this, &MappingDialog::check);
    return chooser;
}

void MappingDialog::choose(QComboBox* chooser, const std::string& name) {
    const int node = name.empty() ? -1 : core::findNode(m_clip, name);
    chooser->setCurrentIndex(std::max(0, chooser->findData(node)));
}

std::string MappingDialog::chosen(const QComboBox* chooser) {
    return chooser->currentData().toInt() < 0 ? std::string()
                                              : chooser->currentText().toStdString();
}

void MappingDialog::setMapping(const core::JointMapping& mapping) {
    m_name = mapping.name;
    for (int row = 0; row < static_cast<int>(m_columns.size()); ++row) {
        auto it = mapping.columns.find(m_columns[static_cast<std::size_t>(row)]);
        choose(proximalChooser(row), it == mapping.columns.end() ? "" : it->second.proximal);
        choose(distalChooser(row), it == mapping.columns.end() ? "" : it->second.distal);
    }
    choose(m_leftHip, mapping.leftHip);
    choose(m_rightHip, mapping.rightHip);
    m_up->setCurrentIndex(mapping.up == core::UpAxis::Z ? 1 : 0);
    m_rule->setCurrentIndex(!mapping.positionRule                                  ? 0
                            : *mapping.positionRule == core::PositionRule::Replace ? 1
                                                                                   : 2);
    check();
}

core::JointMapping MappingDialog::mapping() const {
    core::JointMapping mapping;
    mapping.name = m_name;
    for (int row = 0; row < static_cast<int>(m_columns.size()); ++row) {
        const std::string proximal = chosen(proximalChooser(row));
        const std::string distal = chosen(distalChooser(row));
        if (!proximal.empty() && !distal.empty())
            mapping.columns[m_columns[static_cast<std::size_t>(row)]] = {proximal, distal};
    }
    mapping.leftHip = chosen(m_leftHip);
    mapping.rightHip = chosen(m_rightHip);
    mapping.up = m_up->currentIndex() == 1 ? core::UpAxis::Z : core::UpAxis::Y;
    if (m_rule->currentIndex() > 0)
        mapping.positionRule =
            m_rule->currentIndex() == 1 ? core::PositionRule::Replace : core::PositionRule::Add;
    return mapping;
}

int MappingDialog::rowOf(const core::ColumnKey& key) const {
    for (int row = 0; row < static_cast<int>(m_columns.size()); ++row)
        if (m_columns[static_cast<std::size_t>(row)] == key)
            return row;
    return -1;
}

QComboBox* MappingDialog::proximalChooser(int row) const {
    return static_cast<QComboBox*>(m_table->cellWidget(row, kProximal));
}

QComboBox* MappingDialog::distalChooser(int row) const {
    return static_cast<QComboBox*>(m_table->cellWidget(row, kDistal));
}

QString MappingDialog::rowProblem(int row) const {
    return m_table->item(row, kProblem)->text();
}

QString MappingDialog::problem() const {
    return m_problem->text();
}

void MappingDialog::check() {
    if (!m_ok || !m_table->item(m_table->rowCount() - 1, kProblem))
        return; // still being built
    bool rowsRight = true;
    for (int row = 0; row < m_table->rowCount(); ++row) {
        const int proximal = proximalChooser(row)->currentData().toInt();
        const int distal = distalChooser(row)->currentData().toInt();
        QString why;
        if ((proximal < 0) != (distal < 0))
            why = tr("choose both joints, or neither to leave the column out");
        else if (proximal >= 0 && !descends(m_clip, distal, proximal))
            why = tr("the distal joint must lie below the proximal one in the hierarchy");
        QTableWidgetItem* item = m_table->item(row, kProblem);
        item->setText(why);
        item->setForeground(why.isEmpty() ? palette().text() : QBrush(QColor(176, 0, 32)));
        rowsRight = rowsRight && why.isEmpty();
    }
    QString overall;
    if (!rowsRight)
        overall = tr("Some rows need another choice (see the Check column).");
    else if (core::Result<core::ResolvedMapping> resolved = core::resolveMapping(mapping(), m_clip);
             !resolved)
        overall = QString::fromStdString(resolved.error().message);
    m_problem->setText(overall);
    m_ok->setEnabled(overall.isEmpty());
}

void MappingDialog::highlightRow(int row) {
    if (row < 0)
        return;
    std::vector<int> nodes;
    for (QComboBox* chooser : {proximalChooser(row), distalChooser(row)})
        if (const int node = chooser->currentData().toInt(); node >= 0)
            nodes.push_back(node);
    emit jointsHighlighted(nodes);
}

bool MappingDialog::loadPreset(const QString& path) {
    QFile file(path);
    core::Result<core::JointMapping> loaded = core::Error{.code = core::ErrorCode::Io,
                                                          .message = "cannot read the preset",
                                                          .file = path.toStdString()};
    if (file.open(QIODevice::ReadOnly)) {
        const QByteArray bytes = file.readAll();
        const nlohmann::json json = nlohmann::json::parse(
            bytes.constData(), bytes.constData() + bytes.size(), nullptr, false);
        loaded =
            json.is_discarded()
                ? core::Result<core::JointMapping>(core::Error{.code = core::ErrorCode::Invalid,
                                                               .message = "not JSON",
                                                               .file = path.toStdString()})
                : core::mappingFromJson(json, path.toStdString());
    }
    if (!loaded) {
        m_problem->setText(QString::fromStdString(loaded.error().format()));
        return false;
    }
    setMapping(*loaded);
    return true;
}

bool MappingDialog::savePreset(const QString& path) {
    if (core::Status s = core::saveMappingFile(mapping(), path.toStdString()); !s) {
        m_problem->setText(QString::fromStdString(s.error().format()));
        return false;
    }
    return true;
}

QStringList MappingDialog::builtInPresets() {
    QStringList presets;
    for (const QString& name :
         QDir(QStringLiteral(":/mappings")).entryList({QStringLiteral("*.json")}))
        presets << QStringLiteral(":/mappings/") + name;
    return presets;
}

} // namespace kg::widgets
