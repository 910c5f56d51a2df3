#pragma once
// The Labanotation staff of a score as a QGraphicsScene (conventions.md section 9): read bottom
// to top, time 0 above the double bar with the starting position below it, the centre line and
// the two outer lines, bar lines with numbers, beat ticks, columns in section 2's order with
// their labels, one item per symbol (drawn by symbolpainter), and a playhead.

#include "notation/score.h"

#include <QGraphicsScene>

class QGraphicsLineItem;

namespace kg::widgets {

class StaffScene : public QGraphicsScene {
    Q_OBJECT
public:
    explicit StaffScene(QObject* parent = nullptr);

    // Draws `score` (not owned; must stay alive until the next call). Null clears the staff.
    void setScore(const core::Score* score);
    // Vertical scale: pixels per beat (zoom in time).
    void setPixelsPerBeat(double pixels);
    double pixelsPerBeat() const { return m_pixelsPerBeat; }
    void setPlayheadTick(std::int64_t tick);
    std::int64_t playheadTick() const { return m_playhead; }

    // Scene y of a tick (time runs upward: y decreases), and back.
    double yOfTick(std::int64_t tick) const;
    std::int64_t tickAtY(double y) const;
    // The x of the centre of a column (negative: left of the centre line).
    static double columnCentre(const core::ColumnKey& key);
    static constexpr double kColumnWidth = 24.0;

signals:
    // The user clicked the staff at `tick`.
    void seekRequested(std::int64_t tick);

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent* event) override;

private:
    void rebuild();
    void addStaffLines(double left, double right, double top);
    void addColumn(const core::ScoreColumn& column);

    const core::Score* m_score = nullptr;
    double m_pixelsPerBeat = 48.0;
    std::int64_t m_playhead = 0;
    QGraphicsLineItem* m_playheadItem = nullptr;
    double m_left = 0, m_right = 0;
};

} // namespace kg::widgets
