#include "mainwindow.h"

#include "mapping/resolvedmapping.h"
#include "notation/supportspans.h"

#include "synthesis/synthesisplan.h"
#include "widgets/glsupport.h"
#include "widgets/skeletonpreview.h"
#include "widgets/staffscene.h"
#include "widgets/staffview.h"
#include "widgets/symbolpalette.h"
#include "widgets/transportbar.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QVBoxLayout>

#include <algorithm>
#include <memory>

namespace kg::app {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_transport(new widgets::TransportBar(this)) {
    setWindowTitle(tr("Kinetograph"));
    setAcceptDrops(true);
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    m_splitter = new QSplitter(Qt::Horizontal, central);
    m_splitter->setObjectName(QStringLiteral("mainSplitter"));
    m_splitter->addWidget(createPreview());
    m_splitter->addWidget(createStaffSide());
    m_splitter->setStretchFactor(0, 1);
    m_splitter->setStretchFactor(1, 0);
    m_splitter->setSizes({700, 540});
    layout->addWidget(m_splitter, 1);
    layout->addWidget(m_transport);
    setCentralWidget(central);
    m_status = new QLabel(this);
    statusBar()->addWidget(m_status, 1);
    createMenus();
    connectViews();
    connectMusicPlayback();
    createFindDock();

    QDir().mkpath(journalDirectory());
    m_scoreDocument.setJournalPath(QStringLiteral("%1/%2.journal")
                                       .arg(journalDirectory())
                                       .arg(QCoreApplication::applicationPid()));
    QSettings settings;
    m_askMappingWhenUnsure = settings.value(QStringLiteral("askMappingWhenUnsure"), true).toBool();
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray()))
        resize(1240, 800);
    m_splitter->restoreState(settings.value(QStringLiteral("window/splitter")).toByteArray());
}

QWidget* MainWindow::createPreview() {
    if (widgets::openGlAvailable()) {
        m_preview = new widgets::SkeletonPreview(m_splitter);
        return m_preview->widget();
    }
    auto* placeholder = new QLabel(
        tr("The skeleton preview needs OpenGL, which this platform does not offer."), m_splitter);
    placeholder->setObjectName(QStringLiteral("previewPlaceholder"));
    placeholder->setAlignment(Qt::AlignCenter);
    placeholder->setMinimumSize(320, 240);
    return placeholder;
}

QWidget* MainWindow::createStaffSide() {
    auto* staffSide = new QWidget(m_splitter);
    auto* staffLayout = new QVBoxLayout(staffSide);
    staffLayout->setContentsMargins(0, 0, 0, 0);
    m_palette = new widgets::SymbolPalette(staffSide);
    staffLayout->addWidget(m_palette);
    m_staff = new widgets::StaffScene(this);
    m_staff->setDocument(&m_scoreDocument);
    m_staffView = new widgets::StaffView(m_staff, staffSide);
    m_staffView->setObjectName(QStringLiteral("staffView"));
    staffLayout->addWidget(m_staffView, 1);
    return staffSide;
}

void MainWindow::connectViews() {
    connect(&m_document, &widgets::MotionDocument::changed, this, &MainWindow::showClip);
    connect(&m_scoreDocument, &widgets::ScoreDocument::changed, this,
            [this](const widgets::ChangeEvent& event) {
                if (event.what == widgets::ChangeEvent::What::Score)
                    showScore();
                else if (event.what == widgets::ChangeEvent::What::Motion)
                    showFrame(m_transport->frame());
            });
    connect(&m_scoreDocument.undoStack(), &QUndoStack::cleanChanged, this,
            &MainWindow::updateTitle);
    connect(&m_scoreDocument, &widgets::ScoreDocument::modifiedChanged, this,
            &MainWindow::updateTitle);
    // The staff follows the playhead wherever the transport takes it (playing, the slider, the
    // frame keys), not where a click on the staff put it (it is in view there already, and a
    // scroll under the mouse would move what is being clicked).
    connect(m_transport, &widgets::TransportBar::frameChanged, this, [this](int frame) {
        showFrame(frame);
        if (!m_seekingFromStaff)
            m_staffView->showPlayhead();
    });
    connect(m_staff, &widgets::StaffScene::seekRequested, this, [this](std::int64_t tick) {
        m_seekingFromStaff = true;
        m_transport->setFrame(static_cast<int>(core::firstFrameAt(tick, score().settings)));
        m_seekingFromStaff = false;
    });
    connect(m_staff, &widgets::StaffScene::editRefused, this,
            [this](const QString& why) { statusBar()->showMessage(why, 4000); });
    connect(m_palette, &widgets::SymbolPalette::valueChosen, m_staff,
            &widgets::StaffScene::setSelectionValue);
    connectTempoEdits();
}

MainWindow::~MainWindow() {
    // Hiding the dock while the window is torn down says "not visible": nothing must answer it
    // from a window that is half gone.
    if (m_findDock)
        disconnect(m_findDock, nullptr, this, nullptr);
    m_passage.reset();
}

void MainWindow::showError(const QString& title, const QString& text) {
    delete m_errorDialog;
    m_errorDialog = new QMessageBox(QMessageBox::Critical, title, text, QMessageBox::Ok, this);
    m_errorDialog->setObjectName(QStringLiteral("errorDialog"));
    m_errorDialog->open(); // window-modal, does not block: the open clip stays as it was
}

float MainWindow::groundHeight() {
    // The lowest point the figure reaches (every tenth frame), in the view's up axis.
    float ground = 0.0f;
    bool first = true;
    const bool zUp = m_zUpAction->isChecked();
    for (int f = 0; f < m_document.frameCount(); f += 10)
        for (const glm::dvec3& p : m_document.sourcePositionsAt(f)) {
            const auto up = static_cast<float>(zUp ? p.z : p.y);
            ground = first ? up : std::min(ground, up);
            first = false;
        }
    return ground;
}

void MainWindow::showClip() {
    if (!m_document.hasClip())
        return;
    const core::Clip& clip = m_document.clip();
    m_status->setText(tr("%1 joints, %2 frames at %3 fps, position rule: %4%5")
                          .arg(clip.jointCount())
                          .arg(clip.frameCount)
                          .arg(1.0 / clip.frameTime, 0, 'f', 2)
                          .arg(QString::fromUtf8(core::positionRuleName(clip.positionRule).data()))
                          .arg(clip.warnings.empty() ? QString()
                                                     : tr(", %n warning(s)", "",
                                                          static_cast<int>(clip.warnings.size()))));
    QStringList warnings;
    for (const core::Warning& w : clip.warnings)
        warnings << QString::fromStdString(w.message);
    m_status->setToolTip(warnings.join(QLatin1Char('\n')));
    if (m_preview) {
        m_preview->setHierarchy(m_document.skeleton().parents, m_zUpAction->isChecked());
        m_preview->setPose(m_document.sourcePositionsAt(0));
        m_preview->frameFigure(groundHeight());
    }
    m_transport->setClip(m_document.frameCount(), m_document.frameTime());
    updateTitle();
}

void MainWindow::showScore() {
    for (std::vector<int>& points : m_footPoints)
        points.clear();
    if (m_scoreDocument.hasScore() && m_document.hasClip())
        if (core::Result<core::ResolvedMapping> resolved =
                core::resolveMapping(score().mapping, m_document.clip()))
            for (const core::ResolvedMapping::Segment& s : resolved->segments)
                if (s.column.part == core::BodyPart::LowerLeg ||
                    s.column.part == core::BodyPart::Foot)
                    m_footPoints[s.column.side == core::Side::Left ? 0 : 1].push_back(s.distal);
    if (m_preview && m_scoreDocument.hasScore() && score().settings.supports.floorHeight)
        m_preview->setFloor(static_cast<float>(*score().settings.supports.floorHeight));
    showFrame(m_transport->frame());
    m_staffView->centerOn(m_staff->sceneRect().center().x(),
                          m_staff->yOfTick(m_staff->playheadTick()) - 150);
    updateTitle();
}

void MainWindow::updateTitle() {
    QString title = QFileInfo(m_document.path()).fileName();
    if (!m_scoreDocument.path().isEmpty())
        title += QStringLiteral(" [%1]").arg(QFileInfo(m_scoreDocument.path()).fileName());
    setWindowTitle(tr("%1[*] - Kinetograph").arg(title));
    setWindowModified(m_scoreDocument.isModified());
}

void MainWindow::showSupports(int frame, const std::vector<glm::dvec3>& pose) {
    std::vector<glm::dvec3> contacts;
    if (m_scoreDocument.hasScore() && core::hasSupportColumns(score())) {
        const std::int64_t tick = core::frameTick(frame, score().settings);
        for (int side = 0; side < 2; ++side)
            if (core::coversAny(
                    core::supportedSpans(score(), side == 0 ? core::Side::Left : core::Side::Right),
                    tick, tick + 1))
                for (int node : m_footPoints[side])
                    if (node >= 0 && static_cast<std::size_t>(node) < pose.size())
                        contacts.push_back(pose[static_cast<std::size_t>(node)]);
    }
    m_preview->setContacts(contacts);
}

void MainWindow::showFrame(int frame) {
    if (m_passage) {
        stopPassage(); // the score's figure again; stopPassage shows the frame
        return;
    }
    if (m_preview && m_document.hasClip()) {
        const std::vector<glm::dvec3> pose = m_scoreDocument.positionsAt(frame);
        m_preview->setPose(pose);
        showSupports(frame, pose);
        m_preview->setGhostPose(m_ghostAction->isChecked() && m_scoreDocument.hasScore()
                                    ? m_document.sourcePositionsAt(frame)
                                    : std::vector<glm::dvec3>{});
    }
    m_staff->setPlayheadTick(core::frameTick(frame, score().settings));
}

} // namespace kg::app
