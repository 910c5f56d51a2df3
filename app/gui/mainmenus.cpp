// The main window's menus: File, Edit, Motion, View and Help.

#include "mainwindow.h"

#include "widgets/skeletonpreview.h"
#include "widgets/staffexport.h"
#include "widgets/staffscene.h"
#include "widgets/staffview.h"
#include "widgets/transportbar.h"

#include <QAction>
#include <QFileDialog>
#include <QKeySequence>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>

namespace kg::app {

void MainWindow::createMenus() {
    createFileMenu();
    createEditMenu();
    createMotionMenu();
    createViewMenu();
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Legend of Symbols"), this, &MainWindow::showLegend);
    help->addAction(tr("&About Kinetograph"), this, [this] {
        QMessageBox::about(
            this, tr("About Kinetograph"),
            tr("<b>Kinetograph</b><p>Editing motion capture through Labanotation: the motion "
               "is notated on a staff, and dragging its symbols changes the dance.</p>"));
    });
}

QAction* MainWindow::addFileAction(QMenu* menu, const QString& text, FileDialog dialog,
                                   const QString& filter,
                                   const std::function<void(const QString&)>& use) {
    return menu->addAction(text, this, [this, text, dialog, filter, use] {
        QString title = text;
        title.remove(QLatin1Char('&')).remove(QStringLiteral("..."));
        const QString path = dialog == FileDialog::Open
                                 ? QFileDialog::getOpenFileName(this, title, QString(), filter)
                                 : QFileDialog::getSaveFileName(this, title, QString(), filter);
        if (!path.isEmpty())
            use(path);
    });
}

void MainWindow::createFileMenu() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    createOpenActions(file);
    file->addSeparator();
    QAction* save = file->addAction(tr("&Save Score"), this, [this] {
        if (m_scoreDocument.path().isEmpty()) {
            const QString path = QFileDialog::getSaveFileName(this, tr("Save Score"), QString(),
                                                              tr("Scores (*.lnd)"));
            if (!path.isEmpty())
                saveScore(path);
        } else {
            saveScore(m_scoreDocument.path());
        }
    });
    save->setShortcut(QKeySequence::Save);
    addFileAction(file, tr("Save Score &As..."), FileDialog::Save, tr("Scores (*.lnd)"),
                  [this](const QString& path) { saveScore(path); })
        ->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    createExportActions(file);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
}

void MainWindow::createOpenActions(QMenu* file) {
    addFileAction(file, tr("&Open Motion..."), FileDialog::Open,
                  tr("Motion (*.bvh *.csv);;BVH motion (*.bvh);;Kinect v2 capture (*.csv);;All "
                     "files (*)"),
                  [this](const QString& path) {
                      if (confirmDiscard())
                          openBvh(path);
                  })
        ->setShortcut(QKeySequence::Open);
    addFileAction(file, tr("Open Score..."), FileDialog::Open, tr("Scores (*.lnd);;All files (*)"),
                  [this](const QString& path) {
                      if (confirmDiscard())
                          openScore(path);
                  });
    file->addAction(tr("Open &Sample Motion"), this, [this] {
        if (confirmDiscard())
            openSample();
    });
    m_recentMenu = file->addMenu(tr("Recent Files"));
    updateRecentMenu();
}

void MainWindow::createExportActions(QMenu* file) {
    addFileAction(file, tr("&Export BVH..."), FileDialog::Save, tr("BVH motion (*.bvh)"),
                  [this](const QString& path) { exportBvh(path); })
        ->setObjectName(QStringLiteral("exportBvhAction"));
    createPrintActions(file);
    addFileAction(file, tr("Export Staff as One Picture (SVG, PDF or PNG)..."), FileDialog::Save,
                  tr("SVG (*.svg);;PDF (*.pdf);;PNG (*.png)"), [this](const QString& path) {
                      if (core::Status s = widgets::exportStaff(score(), path); !s)
                          showError(tr("Cannot export the score"),
                                    QString::fromStdString(s.error().format()));
                  });
    file->addSeparator();
    addFileAction(file, tr("Import LabanotationSuite Score..."), FileDialog::Open,
                  tr("Suite scores (*.json)"),
                  [this](const QString& path) { importSuiteScore(path); });
    addFileAction(file, tr("Export LabanotationSuite Score..."), FileDialog::Save,
                  tr("Suite scores (*.json)"),
                  [this](const QString& path) { exportSuiteScore(path); });
}

void MainWindow::createEditMenu() {
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_scoreDocument.undoStack().createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_scoreDocument.undoStack().createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(tr("Cu&t"), m_staff, &widgets::StaffScene::cutSelection)
        ->setShortcut(QKeySequence::Cut);
    edit->addAction(tr("&Copy"), m_staff, &widgets::StaffScene::copySelection)
        ->setShortcut(QKeySequence::Copy);
    edit->addAction(tr("&Paste at Playhead"), m_staff, &widgets::StaffScene::paste)
        ->setShortcut(QKeySequence::Paste);
    edit->addAction(tr("&Delete"), m_staff, &widgets::StaffScene::deleteSelection)
        ->setShortcut(QKeySequence::Delete);
    edit->addAction(tr("Select &All"), m_staff, &widgets::StaffScene::selectAll)
        ->setShortcut(QKeySequence::SelectAll);
    edit->addSeparator();
    edit->addAction(tr("Pr&eferences..."), this, &MainWindow::openPreferences)
        ->setShortcut(QKeySequence::Preferences);
}

void MainWindow::createMotionMenu() {
    QMenu* motion = menuBar()->addMenu(tr("&Motion"));
    motion->addAction(tr("&Joint Mapping..."), this, &MainWindow::openMappingDialog)
        ->setObjectName(QStringLiteral("mappingAction"));
    motion->addAction(tr("&Notation Settings..."), this, &MainWindow::openSettingsDialog)
        ->setObjectName(QStringLiteral("settingsAction"));
    QMenu* conversion = motion->addMenu(tr("&Conversion Template"));
    conversion->addAction(tr("&Load Template..."), this, &MainWindow::loadConversionTemplate);
    conversion->addAction(tr("Use the &Built-in Template"), this, [this] {
        if (core::Status set = m_scoreDocument.setConversion(core::ConversionTemplate::standard(),
                                                             QStringLiteral("default"));
            !set)
            showError(tr("Cannot use the built-in template"),
                      QString::fromStdString(set.error().message));
    });
    QAction* find = motion->addAction(tr("&Find Similar..."), this, &MainWindow::findSimilar);
    find->setObjectName(QStringLiteral("findSimilarAction"));
    find->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F));
    find->setStatusTip(tr("Look for the selected symbols in a library of captures"));
    motion->addAction(tr("Choose &Library..."), this, [this] { chooseLibrary(); });
    motion->addAction(tr("&Re-notate"), this, [this] {
        if (m_document.hasClip() && confirmDiscard())
            renotate(score().settings);
    });
    motion->addSeparator();
    addFileAction(motion, tr("Load &Music..."), FileDialog::Open,
                  tr("Music (*.wav *.flac *.ogg *.oga *.opus *.mp3 *.aif *.aiff)"),
                  [this](const QString& path) { loadMusic(path); })
        ->setObjectName(QStringLiteral("loadMusicAction"));
    motion->addAction(tr("M&usic Settings..."), this, &MainWindow::openMusicDialog)
        ->setObjectName(QStringLiteral("musicSettingsAction"));
    motion->addAction(tr("Take &Beats from the Music"), this, [this] { takeBeatsFromMusic(); })
        ->setObjectName(QStringLiteral("takeBeatsAction"));
    QAction* tempo =
        motion->addAction(tr("Constant &Tempo..."), this, &MainWindow::openTempoDialog);
    tempo->setObjectName(QStringLiteral("constantTempoAction"));
    tempo->setStatusTip(tr("Set the selected beats (or all) to one tempo; Shift+drag a beat on "
                           "the music's waveform to move it"));
    motion->addAction(tr("Remove the Music"), this, [this] {
        m_scoreDocument.setMusic(std::nullopt);
        showMusic({}, nullptr);
    });
}

void MainWindow::createViewMenu() {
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
    view->addAction(tr("Zoom &In (Time)"), this,
                    [this] { m_staff->setPixelsPerBeat(m_staff->pixelsPerBeat() * 1.25); })
        ->setShortcut(QKeySequence::ZoomIn);
    view->addAction(tr("Zoom &Out (Time)"), this,
                    [this] { m_staff->setPixelsPerBeat(m_staff->pixelsPerBeat() * 0.8); })
        ->setShortcut(QKeySequence::ZoomOut);
    QSettings settings;
    m_followAction = view->addAction(tr("&Follow Playback"));
    m_followAction->setCheckable(true);
    m_followAction->setChecked(settings.value(QStringLiteral("view/follow"), true).toBool());
    m_staffView->setFollowPlayback(m_followAction->isChecked());
    connect(m_followAction, &QAction::toggled, this, [this](bool on) {
        m_staffView->setFollowPlayback(on);
        QSettings().setValue(QStringLiteral("view/follow"), on);
    });
    QAction* cameraFollows = view->addAction(tr("&Camera Follows the Figure"));
    cameraFollows->setObjectName(QStringLiteral("cameraFollowsAction"));
    cameraFollows->setCheckable(true);
    cameraFollows->setChecked(settings.value(QStringLiteral("view/cameraFollows"), true).toBool());
    if (m_preview)
        m_preview->setFollowFigure(cameraFollows->isChecked());
    connect(cameraFollows, &QAction::toggled, this, [this](bool on) {
        if (m_preview)
            m_preview->setFollowFigure(on);
        QSettings().setValue(QStringLiteral("view/cameraFollows"), on);
    });
    m_ghostAction = view->addAction(tr("Show Source as &Ghost"));
    m_ghostAction->setObjectName(QStringLiteral("ghostAction"));
    m_ghostAction->setCheckable(true);
    m_ghostAction->setChecked(settings.value(QStringLiteral("view/ghost"), false).toBool());
    connect(m_ghostAction, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue(QStringLiteral("view/ghost"), on);
        showFrame(m_transport->frame());
    });
    view->addSeparator();
    m_zUpAction = view->addAction(tr("File's Up Axis Is &Z"));
    m_zUpAction->setCheckable(true);
    m_zUpAction->setToolTip(tr("Stand up a file whose up axis is Z"));
    connect(m_zUpAction, &QAction::toggled, this, &MainWindow::showClip);
}

} // namespace kg::app
