#pragma once
// The main window: the skeleton preview (or a placeholder where there is no OpenGL), the
// transport, and the menus. It wires the document to the views; the logic lives in widgets/.

#include "notation/score.h"
#include "widgets/motiondocument.h"

#include <QMainWindow>

class QAction;
class QLabel;
class QMessageBox;

namespace kg::widgets {
class SkeletonPreview;
class StaffScene;
class StaffView;
class TransportBar;
} // namespace kg::widgets

namespace kg::app {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

    // Opens a BVH file; on failure shows an error dialog (non-blocking) and keeps the open clip.
    bool openBvh(const QString& path);
    // Opens the bundled sample motion.
    bool openSample();

    widgets::MotionDocument& document() { return m_document; }
    widgets::TransportBar* transport() const { return m_transport; }
    // Null where the platform has no OpenGL (then a placeholder stands in its place).
    widgets::SkeletonPreview* preview() const { return m_preview; }
    // The error dialog shown last (null when none was shown).
    QMessageBox* lastErrorDialog() const { return m_errorDialog; }
    // The score of the open clip (notated with the suggested mapping) and the staff showing it.
    const core::Score& score() const { return m_score; }
    widgets::StaffScene* staff() const { return m_staff; }

private:
    void createMenus();
    void showClip();
    void showFrame(int frame);
    void showError(const QString& title, const QString& text);
    void notateClip();
    void showLegend();
    float groundHeight();

    widgets::MotionDocument m_document;
    widgets::SkeletonPreview* m_preview = nullptr;
    widgets::TransportBar* m_transport = nullptr;
    widgets::StaffScene* m_staff = nullptr;
    widgets::StaffView* m_staffView = nullptr;
    core::Score m_score;
    QLabel* m_status = nullptr;
    QAction* m_zUpAction = nullptr;
    QMessageBox* m_errorDialog = nullptr;
};

} // namespace kg::app
