#include "widgets/staffview.h"

#include "widgets/staffscene.h"

#include <QScrollBar>
#include <QWheelEvent>

namespace kg::widgets {

StaffView::StaffView(StaffScene* scene, QWidget* parent)
    : QGraphicsView(scene, parent), m_staff(scene) {
    setRenderHint(QPainter::Antialiasing, true);
    setDragMode(QGraphicsView::RubberBandDrag);
    setMinimumWidth(500);
    setToolTip(QString());
}

void StaffView::showPlayhead() {
    if (!m_follow)
        return;
    const double y = m_staff->yOfTick(m_staff->playheadTick());
    ensureVisible(QRectF(m_staff->sceneRect().center().x(), y - 60, 1, 120), 0, height() / 4);
}

void StaffView::wheelEvent(QWheelEvent* event) {
    if (!(event->modifiers() & Qt::ControlModifier)) {
        QGraphicsView::wheelEvent(event);
        return;
    }
    // Zoom in time around the playhead.
    const double factor = event->angleDelta().y() > 0 ? 1.25 : 0.8;
    m_staff->setPixelsPerBeat(m_staff->pixelsPerBeat() * factor);
    centerOn(m_staff->sceneRect().center().x(), m_staff->yOfTick(m_staff->playheadTick()));
    event->accept();
}

} // namespace kg::widgets
