#pragma once
// The view on the staff: Ctrl+wheel zooms in time, the wheel scrolls, and the view can follow
// the playhead during playback.

#include <QGraphicsView>

namespace kg::widgets {

class StaffScene;

class StaffView : public QGraphicsView {
    Q_OBJECT
public:
    explicit StaffView(StaffScene* scene, QWidget* parent = nullptr);
    void setFollowPlayback(bool follow) { m_follow = follow; }
    bool followPlayback() const { return m_follow; }
    // Scrolls so that the playhead is in view (when following).
    void showPlayhead();

protected:
    void wheelEvent(QWheelEvent* event) override;

private:
    StaffScene* m_staff;
    bool m_follow = true;
};

} // namespace kg::widgets
