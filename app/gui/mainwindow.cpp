#include "mainwindow.h"

#include "translate/mappingsuggest.h"
#include "translate/notator.h"
#include "translate/synthesisplan.h"
#include "widgets/glsupport.h"
#include "widgets/skeletonpreview.h"
#include "widgets/staffexport.h"
#include "widgets/staffscene.h"
#include "widgets/staffview.h"
#include "widgets/symbolsheet.h"
#include "widgets/transportbar.h"

#include <QAction>
#include <QDialog>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPixmap>
#include <QSplitter>
#include <QStatusBar>
#include <QVBoxLayout>

#include <algorithm>

namespace kg::app {

namespace {
const QString kSampleResource = QStringLiteral(":/sample/kinetograph_sample.bvh");
}

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_transport(new widgets::TransportBar(this)) {
    setWindowTitle(tr("Kinetograph"));
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    auto* splitter = new QSplitter(Qt::Horizontal, central);
    if (widgets::openGlAvailable()) {
        m_preview = new widgets::SkeletonPreview(splitter);
        splitter->addWidget(m_preview);
    } else {
        auto* placeholder = new QLabel(
            tr("The skeleton preview needs OpenGL, which this platform does not offer."), splitter);
        placeholder->setObjectName(QStringLiteral("previewPlaceholder"));
        placeholder->setAlignment(Qt::AlignCenter);
        placeholder->setMinimumSize(320, 240);
        splitter->addWidget(placeholder);
    }
    m_staff = new widgets::StaffScene(this);
    m_staffView = new widgets::StaffView(m_staff, splitter);
    m_staffView->setObjectName(QStringLiteral("staffView"));
    splitter->addWidget(m_staffView);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 0);
    splitter->setSizes({700, 540});
    layout->addWidget(splitter, 1);
    layout->addWidget(m_transport);
    setCentralWidget(central);
    m_status = new QLabel(this);
    statusBar()->addWidget(m_status, 1);
    createMenus();
    connect(&m_document, &widgets::MotionDocument::clipChanged, this, &MainWindow::showClip);
    connect(m_transport, &widgets::TransportBar::frameChanged, this, &MainWindow::showFrame);
    connect(m_staff, &widgets::StaffScene::seekRequested, this, [this](std::int64_t tick) {
        m_transport->setFrame(
            static_cast<int>(core::firstFrameAt(tick, m_score.settings.framesPerBeat)));
    });
    resize(1240, 800);
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open BVH..."), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open BVH"), QString(),
                                                          tr("BVH motion (*.bvh);;All files (*)"));
        if (!path.isEmpty())
            openBvh(path);
    });
    open->setShortcut(QKeySequence::Open);
    file->addAction(tr("Open &Sample Motion"), this, &MainWindow::openSample);
    file->addSeparator();
    file->addAction(tr("Export Score as SVG, PDF or PNG..."), this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Export Score"), QString(), tr("SVG (*.svg);;PDF (*.pdf);;PNG (*.png)"));
        if (path.isEmpty())
            return;
        if (core::Status s = widgets::exportStaff(m_score, path); !s)
            showError(tr("Cannot export the score"), QString::fromStdString(s.error().format()));
    });
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* play =
        view->addAction(tr("&Play / Pause"), m_transport, &widgets::TransportBar::togglePlay);
    play->setShortcut(Qt::Key_Space);
    QAction* next = view->addAction(tr("&Next Frame"), this,
                                    [this] { m_transport->setFrame(m_transport->frame() + 1); });
    next->setShortcut(Qt::Key_Right);
    QAction* previous = view->addAction(
        tr("P&revious Frame"), this, [this] { m_transport->setFrame(m_transport->frame() - 1); });
    previous->setShortcut(Qt::Key_Left);
    view->addSeparator();
    m_zUpAction = view->addAction(tr("File's Up Axis Is &Z"));
    m_zUpAction->setCheckable(true);
    m_zUpAction->setToolTip(tr("Stand up a file whose up axis is Z"));
    connect(m_zUpAction, &QAction::toggled, this, &MainWindow::showClip);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Legend of Symbols"), this, &MainWindow::showLegend);
    help->addAction(tr("&About Kinetograph"), this, [this] {
        QMessageBox::about(
            this, tr("About Kinetograph"),
            tr("<b>Kinetograph</b><p>Editing motion capture through Labanotation.</p>"));
    });
}

void MainWindow::showLegend() {
    // The 27 symbols as the staff draws them, in a right-side and a left-side column, labelled.
    const int cell = 36, margin = 150, header = 28;
    const QImage sheet = widgets::renderSymbolSheet(cell);
    QImage legend(sheet.width() + margin, sheet.height() + header, QImage::Format_RGB32);
    legend.fill(Qt::white);
    QPainter painter(&legend);
    painter.drawImage(margin, header, sheet);
    const QStringList directions = {
        tr("place"),          tr("forward"),        tr("backward"),
        tr("left"),           tr("right"),          tr("left\nforward"),
        tr("right\nforward"), tr("left\nbackward"), tr("right\nbackward")};
    const QStringList rows = {tr("right column, high"),  tr("right column, middle"),
                              tr("right column, low"),   tr("left column, high"),
                              tr("left column, middle"), tr("left column, low")};
    for (int d = 0; d < static_cast<int>(directions.size()); ++d)
        painter.drawText(QRect(margin + d * cell * 2, 0, cell * 2, header), Qt::AlignCenter,
                         directions[d]);
    for (int r = 0; r < static_cast<int>(rows.size()); ++r)
        painter.drawText(QRect(8, header + r * cell * 3, margin - 8, cell * 3),
                         Qt::AlignVCenter | Qt::AlignLeft, rows[r]);
    painter.end();
    auto* dialog = new QDialog(this);
    dialog->setObjectName(QStringLiteral("legendDialog"));
    dialog->setWindowTitle(tr("Legend of Symbols"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    auto* layout = new QVBoxLayout(dialog);
    auto* picture = new QLabel(dialog);
    picture->setPixmap(QPixmap::fromImage(legend));
    layout->addWidget(picture);
    layout->addWidget(
        new QLabel(tr("Shape: direction. Shading: level (strokes high, dot middle, black low). "
                      "Length: duration. Column: body part."),
                   dialog));
    dialog->show();
}

bool MainWindow::openBvh(const QString& path) {
    core::Status opened = m_document.openBvh(path);
    if (!opened)
        showError(tr("Cannot open %1").arg(QFileInfo(path).fileName()),
                  QString::fromStdString(opened.error().format()));
    return opened.ok();
}

bool MainWindow::openSample() {
    QFile sample(kSampleResource);
    if (!sample.open(QIODevice::ReadOnly)) {
        showError(tr("Cannot open the sample"),
                  tr("The bundled sample motion is missing from this build."));
        return false;
    }
    core::Status opened =
        m_document.openBvhText(sample.readAll(), QStringLiteral("kinetograph_sample.bvh"));
    if (!opened)
        showError(tr("Cannot open the sample"), QString::fromStdString(opened.error().format()));
    return opened.ok();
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
        for (const glm::dvec3& p : m_document.positionsAt(f)) {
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
    setWindowTitle(tr("%1 - Kinetograph").arg(QFileInfo(m_document.path()).fileName()));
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
        m_preview->setPose(m_document.positionsAt(0));
        m_preview->frameFigure(groundHeight());
    }
    notateClip();
    m_transport->setClip(m_document.frameCount(), m_document.frameTime());
    showFrame(m_transport->frame());
    m_staffView->centerOn(m_staff->sceneRect().center().x(), -200);
}

void MainWindow::notateClip() {
    // The suggested mapping for now; the joint-mapping dialog (issue 5) will let the user choose.
    const core::Clip& clip = m_document.clip();
    const core::JointMapping mapping = core::suggestMapping(clip).mapping;
    core::NotatorJob job{&clip,
                         &m_document.skeleton(),
                         &mapping,
                         core::NotationSettings::defaultsFor(clip.frameTime),
                         {m_document.path().toStdString(), {}, 0, {}, 0.0},
                         {}};
    core::Result<core::Score> score = job.run();
    m_score = score ? std::move(score).value() : core::Score{};
    m_staff->setScore(score ? &m_score : nullptr);
}

void MainWindow::showFrame(int frame) {
    if (m_preview && m_document.hasClip())
        m_preview->setPose(m_document.positionsAt(frame));
    m_staff->setPlayheadTick(core::frameTick(frame, m_score.settings.framesPerBeat));
    if (m_transport->isPlaying())
        m_staffView->showPlayhead();
}

} // namespace kg::app
