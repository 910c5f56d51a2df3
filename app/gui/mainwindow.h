#pragma once
// The main window: the skeleton preview (or a placeholder where there is no OpenGL) beside the
// staff and the palette, the transport, and the menus. It wires the documents to the views;
// the logic lives in widgets/ and core/. Menus are in mainmenus.cpp, files in mainfiles.cpp.

#include "music/musicanalysis.h"
#include "retrieval/librarysearch.h"
#include "widgets/backgroundwork.h"
#include "widgets/motiondocument.h"
#include "widgets/printlayout.h"
#include "widgets/scoredocument.h"

#include <QMainWindow>
#include <QTimer>

#include <functional>
#include <memory>
#include <optional>

class QAction;
class QLabel;
class QMenu;
class QMessageBox;
class QPrinter;
class QSplitter;

class QDockWidget;

namespace kg::widgets {
class FindPanel;
class MusicPlayer;
class SkeletonPreview;
class StaffScene;
class StaffView;
class SymbolPalette;
class TransportBar;
} // namespace kg::widgets

namespace kg::app {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Opens a BVH file; on failure shows an error dialog (non-blocking) and keeps the open clip.
    bool openBvh(const QString& path);
    // Opens the bundled sample motion.
    bool openSample();
    // Opens a score and the motion it was made from (found as its source path says, from the
    // working folder or beside the score); on failure shows an error and keeps what was open.
    bool openScore(const QString& path);
    // Saves the score; false (with an error shown) when it cannot be written.
    bool saveScore(const QString& path);
    // Writes the edited motion as BVH.
    bool exportBvh(const QString& path);
    // The LabanotationSuite's JSON scores (docs/capture.md): import replaces the head and arm
    // columns by the suite's keyframes as one undoable edit; export writes them for its robot.
    bool importSuiteScore(const QString& path);
    bool exportSuiteScore(const QString& path);
    // The score's pages (docs/printing.md) as File > Page Setup left them: written as PDF, SVG
    // or PNG pages (false, with an error shown, when they cannot be), or to a printer.
    bool exportPages(const QString& path);
    void printPages(QPrinter& printer);
    const widgets::PrintOptions& printOptions() const { return m_printOptions; }
    void setPrintOptions(const widgets::PrintOptions& options) { m_printOptions = options; }
    // Opens a .bvh or .lnd file by its extension (drops, recent files, the command line); an
    // audio file is loaded as the score's music.
    bool openFile(const QString& path);
    // The dance's music (mainmusic.cpp, docs/music.md): read (with progress) and recorded in
    // the score, its waveform beside the staff; false with the error shown, nothing changed.
    bool loadMusic(const QString& path);
    // Notates the motion again with the beats taken from the music (asks first when there are
    // edits to drop); false when it did not.
    bool takeBeatsFromMusic();
    // The tempo map edited (maintempo.cpp, docs/music.md): beat `beat` moved to motion frame
    // `frame`, or beats `from` to `to` made `beatLength` frames each; the motion notated again
    // on the new beats as one undo step. False, with why in the status bar, when refused.
    bool moveBeat(std::size_t beat, double frame);
    bool setConstantTempo(std::size_t from, std::size_t to, double beatLength);
    // The audio file the waveform was read from (empty: none, or not found).
    QString musicFile() const { return m_musicFile; }
    // Plays the music with the figure while the transport plays (the transport follows its
    // clock).
    widgets::MusicPlayer* musicPlayer() const { return m_player; }

    widgets::MotionDocument& document() { return m_document; }
    widgets::ScoreDocument& scoreDocument() { return m_scoreDocument; }
    widgets::TransportBar* transport() const { return m_transport; }
    // Null where the platform has no OpenGL (then a placeholder stands in its place).
    widgets::SkeletonPreview* preview() const { return m_preview; }
    widgets::StaffScene* staff() const { return m_staff; }
    widgets::StaffView* staffView() const { return m_staffView; }
    widgets::SymbolPalette* palette() const { return m_palette; }
    // The error dialog shown last (null when none was shown).
    QMessageBox* lastErrorDialog() const { return m_errorDialog; }
    // The score being edited.
    const core::Score& score() const { return m_scoreDocument.score(); }
    QStringList recentFiles() const;

    // Find Similar (mainfind.cpp, docs/retrieval.md): the library searched (remembered in the
    // settings), the selection searched in it, a chosen passage played in the preview until the
    // staff or the transport is used, and a passage used in place of the selection's span.
    void setLibraryPath(const QString& path);
    QString libraryPath() const { return m_libraryPath; }
    void findSimilar();
    widgets::FindPanel* findPanel() const { return m_findPanel; }
    QDockWidget* findDock() const { return m_findDock; }
    bool isPlayingPassage() const;
    void usePassage(int index);

    // Crash recovery. Journals live in journalDirectory() ($KG_JOURNAL_DIR, else the
    // application's data folder); those whose editor is no longer running can be recovered:
    // the motion and the score they started from are opened and every edit is made again.
    static QString journalDirectory();
    QStringList recoverableJournals() const;
    bool recoverJournal(const QString& path);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    QWidget* createPreview(); // the skeleton preview, or a placeholder without OpenGL
    QWidget* createStaffSide();
    void connectViews();
    void createMenus();
    void createFileMenu();
    void createOpenActions(QMenu* file);
    void createExportActions(QMenu* file);
    void createPrintActions(QMenu* file); // in mainprint.cpp
    void openPageSetup();
    void openPrintPreview();
    void openPrintDialog();
    enum class FileDialog { Open, Save };
    // An action that asks for a file (its dialog titled as the action) and hands it to `use`.
    QAction* addFileAction(QMenu* menu, const QString& text, FileDialog dialog,
                           const QString& filter, const std::function<void(const QString&)>& use);
    void createEditMenu();
    void createMotionMenu();
    void createFindDock(); // in mainfind.cpp
    bool chooseLibrary();
    void searchLibrary();
    void playPassage(int index);
    void stopPassage();
    void createViewMenu();
    void showClip();
    void showFrame(int frame);
    void showScore();
    void showError(const QString& title, const QString& text);
    void showLegend();
    void notateClip(const core::JointMapping& mapping, const core::NotationSettings& settings);
    // Notates the open clip with the suggested mapping; asks for a mapping when it is not sure.
    void notateSuggested();
    void openMappingDialog();
    void openSettingsDialog();
    void openPreferences();
    void loadConversionTemplate();
    // Asks whether to save unsaved edits; false when the user cancels.
    bool confirmDiscard();
    void rememberFile(const QString& path);
    // Opens the motion `score` was made from (unless it is open already); false with an error.
    bool openSourceOf(const core::Score& score, const QString& scorePath);
    bool openSampleMotion(); // the sample's clip, not notated yet
    void updateRecentMenu();
    void updateTitle();
    // Long work, off the window's thread (mainwork.cpp): reading a motion (false with the error
    // shown, or cancelled), and setting a score up and installing it (its error unless cancelled).
    bool readMotion(const QString& path);
    using ScorePreparation = std::function<core::Result<widgets::ScoreDocument::PreparedScore>(
        const widgets::Progress&)>;
    core::Status setUpScore(const QString& what, const ScorePreparation& prepare);
    void runLong(const QString& what, const std::function<void(const widgets::Progress&)>& work);
    // A failed long job: `cancelled` in the status bar if it was, else the error under `title`.
    void reportFailure(const core::Error& error, const QString& cancelled, const QString& title);
    std::optional<core::MusicAnalysis> analyse(const QString& path); // with its error shown
    void showMusic(const QString& file, std::shared_ptr<const core::AudioEnvelope> envelope);
    void findMusicOf(const QString& scorePath); // the reopened score's music, by path or hash
    void renotate(const core::NotationSettings& settings); // keeping the music
    void connectMusicPlayback();
    void openMusicDialog();
    void connectTempoEdits();
    void openTempoDialog(); // Motion > Constant Tempo..., on the selection's beats
    bool retimeScore(const core::NotationSettings& settings, const QString& text);
    float groundHeight();
    // The feet the score says support at `frame`, marked on the floor under `pose`.
    void showSupports(int frame, const std::vector<glm::dvec3>& pose);

    QString m_musicFile;
    widgets::MusicPlayer* m_player = nullptr;
    widgets::MotionDocument m_document;
    widgets::ScoreDocument m_scoreDocument{m_document};
    widgets::SkeletonPreview* m_preview = nullptr;
    std::vector<int> m_footPoints[2]; // per foot (left, right): its ankle and toe nodes
    widgets::TransportBar* m_transport = nullptr;
    widgets::StaffScene* m_staff = nullptr;
    widgets::StaffView* m_staffView = nullptr;
    widgets::SymbolPalette* m_palette = nullptr;
    QSplitter* m_splitter = nullptr;
    QLabel* m_status = nullptr;
    QAction* m_zUpAction = nullptr;
    QAction* m_ghostAction = nullptr;
    QAction* m_followAction = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMessageBox* m_errorDialog = nullptr;
    bool m_askMappingWhenUnsure = true;
    bool m_busy = false;             // long work is running (runLong): nothing else long may start
    bool m_seekingFromStaff = false; // the frame is being set by a click on the staff
    widgets::PrintOptions m_printOptions; // the title empty: the score's own
    QString m_libraryPath;
    widgets::FindPanel* m_findPanel = nullptr;
    QDockWidget* m_findDock = nullptr;
    std::optional<core::SelectionSpan> m_findSpan; // the span and columns searched last
    // A found passage looping in the preview: its frames' world positions, worked out once.
    struct PassagePlayback {
        std::vector<std::vector<glm::dvec3>> poses;
        std::size_t next = 0;
        QTimer timer;
    };
    std::unique_ptr<PassagePlayback> m_passage; // while one plays
    int m_printDpi = 150;                       // PNG pages
};

} // namespace kg::app
