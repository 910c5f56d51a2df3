#include "widgets/settingsdialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace kg::widgets {

SettingsDialog::SettingsDialog(const core::NotationSettings& settings, bool hasEdits,
                               QWidget* parent)
    : QDialog(parent) {
    setObjectName(QStringLiteral("settingsDialog"));
    setWindowTitle(tr("Notation Settings"));
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(createForm());
    if (hasEdits) {
        auto* warning = new QLabel(
            tr("<b>Re-notating drops the edits made so far</b> (the score is notated afresh from "
               "the motion capture; save it first to keep them)."),
            this);
        warning->setObjectName(QStringLiteral("settingsWarning"));
        warning->setWordWrap(true);
        layout->addWidget(warning);
    }
    m_problem = new QLabel(this);
    m_problem->setObjectName(QStringLiteral("settingsProblem"));
    m_problem->setStyleSheet(QStringLiteral("color: #b00020"));
    m_problem->setWordWrap(true);
    layout->addWidget(m_problem);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    m_ok = buttons->button(QDialogButtonBox::Ok);
    m_ok->setText(tr("Re-notate"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    setSettings(settings);
}

QFormLayout* SettingsDialog::createForm() {
    auto* form = new QFormLayout;
    auto spin = [this](int low, int high) {
        auto* box = new QSpinBox(this);
        box->setRange(low, high);
        connect(box, &QSpinBox::valueChanged, this, &SettingsDialog::check);
        return box;
    };
    auto degrees = [this](double high) {
        auto* box = new QDoubleSpinBox(this);
        box->setRange(0.0, high);
        box->setDecimals(2);
        box->setSuffix(QStringLiteral(" °"));
        connect(box, &QDoubleSpinBox::valueChanged, this, &SettingsDialog::check);
        return box;
    };
    m_framesPerBeat = spin(1, 100000);
    m_beatsPerBar = spin(1, 64);
    m_subdivision = spin(1, 480);
    m_hysteresis = degrees(45.0);
    m_facingHysteresis = degrees(45.0);
    m_levelBoundary = degrees(90.0);
    m_placeBoundary = degrees(90.0);
    form->addRow(tr("Frames per beat"), m_framesPerBeat);
    form->addRow(tr("Beats per bar"), m_beatsPerBar);
    form->addRow(tr("Subdivision of a beat"), m_subdivision);
    form->addRow(tr("Sector hysteresis"), m_hysteresis);
    form->addRow(tr("Facing hysteresis"), m_facingHysteresis);
    form->addRow(tr("Middle / high-low boundary"), m_levelBoundary);
    form->addRow(tr("High-low / place boundary"), m_placeBoundary);
    m_directionFrame = new QComboBox(this);
    m_directionFrame->setObjectName(QStringLiteral("directionFrame"));
    m_directionFrame->addItem(tr("Room: gravity up, the hips' facing forward"));
    m_directionFrame->addItem(
        tr("Torso: tilting with the shoulders and spine (LabanotationSuite)"));
    form->addRow(tr("Directions measured in"), m_directionFrame);
    return form;
}

void SettingsDialog::setSettings(const core::NotationSettings& s) {
    m_framesPerBeat->setValue(s.framesPerBeat);
    m_beatsPerBar->setValue(s.beatsPerBar);
    m_subdivision->setValue(s.subdivision);
    m_hysteresis->setValue(s.hysteresisDegrees);
    m_facingHysteresis->setValue(s.facingHysteresisDegrees);
    m_levelBoundary->setValue(s.levelBoundaryDegrees);
    m_placeBoundary->setValue(s.placeBoundaryDegrees);
    m_directionFrame->setCurrentIndex(s.directionFrame == core::DirectionFrame::Torso ? 1 : 0);
    check();
}

core::NotationSettings SettingsDialog::settings() const {
    core::NotationSettings s;
    s.framesPerBeat = m_framesPerBeat->value();
    s.beatsPerBar = m_beatsPerBar->value();
    s.subdivision = m_subdivision->value();
    s.hysteresisDegrees = m_hysteresis->value();
    s.facingHysteresisDegrees = m_facingHysteresis->value();
    s.levelBoundaryDegrees = m_levelBoundary->value();
    s.placeBoundaryDegrees = m_placeBoundary->value();
    s.directionFrame = m_directionFrame->currentIndex() == 1 ? core::DirectionFrame::Torso
                                                             : core::DirectionFrame::Room;
    return s;
}

QString SettingsDialog::problem() const {
    return m_problem->text();
}

void SettingsDialog::check() {
    if (!m_ok)
        return; // still being built
    const core::Status valid = settings().validate();
    m_problem->setText(valid ? QString() : QString::fromStdString(valid.error().message));
    m_ok->setEnabled(valid.ok());
}

} // namespace kg::widgets
