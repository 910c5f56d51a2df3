#include "widgets/printdialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QVBoxLayout>

namespace kg::widgets {
namespace {

const QList<QPair<QString, QPageSize::PageSizeId>>& papers() {
    static const QList<QPair<QString, QPageSize::PageSizeId>> list = {
        {QStringLiteral("A4"), QPageSize::A4},
        {QStringLiteral("A3"), QPageSize::A3},
        {QStringLiteral("A5"), QPageSize::A5},
        {QStringLiteral("Letter"), QPageSize::Letter},
        {QStringLiteral("Legal"), QPageSize::Legal}};
    return list;
}

} // namespace

namespace {

QCheckBox* checkBox(const QString& text, const char* name, bool checked) {
    auto* box = new QCheckBox(text);
    box->setObjectName(QString::fromLatin1(name));
    box->setChecked(checked);
    return box;
}

// A count from 1 to `maximum`, or 0 shown as "as many as fit".
QSpinBox* countBox(const char* name, int maximum, int value) {
    auto* box = new QSpinBox;
    box->setObjectName(QString::fromLatin1(name));
    box->setRange(0, maximum);
    box->setSpecialValueText(QObject::tr("as many as fit"));
    box->setValue(value);
    return box;
}

} // namespace

PrintOptionsDialog::PrintOptionsDialog(const core::Score& score, const PrintOptions& options,
                                       int dpi, QWidget* parent)
    : QDialog(parent), m_score(score), m_base(options) {
    setObjectName(QStringLiteral("printOptionsDialog"));
    setWindowTitle(tr("Page Setup"));
    m_summary = new QLabel;
    m_summary->setObjectName(QStringLiteral("summary"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(createForm(options, dpi));
    layout->addWidget(m_summary);
    layout->addWidget(buttons);
    connect(m_paper, &QComboBox::currentIndexChanged, this, &PrintOptionsDialog::updateSummary);
    connect(m_landscape, &QCheckBox::toggled, this, &PrintOptionsDialog::updateSummary);
    connect(m_scale, &QDoubleSpinBox::valueChanged, this, &PrintOptionsDialog::updateSummary);
    connect(m_barsPerStaff, &QSpinBox::valueChanged, this, &PrintOptionsDialog::updateSummary);
    connect(m_stavesPerPage, &QSpinBox::valueChanged, this, &PrintOptionsDialog::updateSummary);
    connect(m_key, &QCheckBox::toggled, this, &PrintOptionsDialog::updateSummary);
    updateSummary();
}

QFormLayout* PrintOptionsDialog::createForm(const PrintOptions& options, int dpi) {
    auto* form = new QFormLayout;
    m_title = new QLineEdit(options.title.isEmpty() ? QString::fromStdString(m_score.title)
                                                    : options.title);
    m_title->setObjectName(QStringLiteral("title"));
    m_title->setPlaceholderText(
        QFileInfo(QString::fromStdString(m_score.source.path)).completeBaseName());
    form->addRow(tr("Title"), m_title);
    m_paper = new QComboBox;
    m_paper->setObjectName(QStringLiteral("paper"));
    for (const auto& [name, id] : papers()) {
        m_paper->addItem(name, static_cast<int>(id));
        if (id == options.paper)
            m_paper->setCurrentIndex(m_paper->count() - 1);
    }
    form->addRow(tr("Paper"), m_paper);
    m_landscape = checkBox(tr("Landscape"), "landscape", options.landscape);
    form->addRow(QString(), m_landscape);
    m_scale = new QDoubleSpinBox;
    m_scale->setObjectName(QStringLiteral("scale"));
    m_scale->setRange(0.2, 5);
    m_scale->setSingleStep(0.1);
    m_scale->setValue(options.scale);
    m_scale->setToolTip(tr("1: a beat 10 mm tall"));
    form->addRow(tr("Scale"), m_scale);
    m_barsPerStaff = countBox("barsPerStaff", 64, options.barsPerStaff);
    form->addRow(tr("Bars per staff"), m_barsPerStaff);
    m_stavesPerPage = countBox("stavesPerPage", 16, options.stavesPerPage);
    form->addRow(tr("Staves per page"), m_stavesPerPage);
    m_key = checkBox(tr("Key pages of the symbols used"), "key", options.key);
    form->addRow(QString(), m_key);
    m_dpi = new QSpinBox;
    m_dpi->setObjectName(QStringLiteral("dpi"));
    m_dpi->setRange(30, 1200);
    m_dpi->setValue(dpi);
    m_dpi->setSuffix(tr(" dpi"));
    form->addRow(tr("PNG pages"), m_dpi);
    return form;
}

PrintOptions PrintOptionsDialog::options() const {
    PrintOptions options = m_base;
    options.title = m_title->text().trimmed();
    options.paper = static_cast<QPageSize::PageSizeId>(m_paper->currentData().toInt());
    options.landscape = m_landscape->isChecked();
    options.scale = m_scale->value();
    options.barsPerStaff = m_barsPerStaff->value();
    options.stavesPerPage = m_stavesPerPage->value();
    options.key = m_key->isChecked();
    return options;
}

int PrintOptionsDialog::dpi() const {
    return m_dpi->value();
}

void PrintOptionsDialog::updateSummary() {
    const PageLayout layout = layOutPages(m_score, options());
    m_summary->setText(tr("%1 bars on %2 pages: %3 staves a page, %4 bars a staff")
                           .arg(layout.bars)
                           .arg(layout.pages.size())
                           .arg(layout.stavesPerPage)
                           .arg(layout.barsPerStaff));
}

} // namespace kg::widgets
