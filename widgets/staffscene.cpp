#include "widgets/staffscene.h"

#include "widgets/symbolpainter.h"

#include <QGraphicsItem>
#include <QGraphicsSceneMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace kg::widgets {
namespace {

const QColor kInk(20, 20, 20);
const QColor kStaffLine(40, 40, 40);
const QColor kBarLine(120, 120, 120);
constexpr double kStartHeight = 24.0; // the starting position's symbols, below the double bar
constexpr double kLabelHeight = 40.0;

// One direction symbol; it paints itself with the shared painter.
class SymbolItem : public QGraphicsItem {
public:
    SymbolItem(const QRectF& rect, const core::SymbolValue& value, bool leftColumn)
        : m_rect(rect), m_value(value), m_left(leftColumn) {}
    QRectF boundingRect() const override { return m_rect.adjusted(-1, -1, 1, 1); }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override {
        paintSymbol(*painter, m_rect, m_value, m_left, kInk);
    }

private:
    QRectF m_rect;
    core::SymbolValue m_value;
    bool m_left;
};

QString beats(std::int64_t ticks) {
    return QString::number(static_cast<double>(ticks) / static_cast<double>(core::kTicksPerBeat),
                           'g', 4);
}

// "thigh" -> "thigh", "lower_arm" -> "lower arm": the label under a column.
QString partLabel(const core::ColumnKey& key) {
    return QString::fromUtf8(core::bodyPartName(key.part).data())
        .replace(QLatin1Char('_'), QLatin1Char('\n'));
}

} // namespace

StaffScene::StaffScene(QObject* parent) : QGraphicsScene(parent) {
    setBackgroundBrush(Qt::white);
}

void StaffScene::setScore(const core::Score* score) {
    m_score = score;
    rebuild();
}

void StaffScene::setPixelsPerBeat(double pixels) {
    m_pixelsPerBeat = std::clamp(pixels, 6.0, 600.0);
    rebuild();
}

double StaffScene::yOfTick(std::int64_t tick) const {
    return -static_cast<double>(tick) * m_pixelsPerBeat / static_cast<double>(core::kTicksPerBeat);
}

std::int64_t StaffScene::tickAtY(double y) const {
    return static_cast<std::int64_t>(
        std::llround(-y * static_cast<double>(core::kTicksPerBeat) / m_pixelsPerBeat));
}

double StaffScene::columnCentre(const core::ColumnKey& key) {
    const int slot = core::staffSlot(key);
    return (slot > 0 ? slot - 0.5 : slot + 0.5) * kColumnWidth;
}

void StaffScene::setPlayheadTick(std::int64_t tick) {
    m_playhead = tick;
    if (m_playheadItem)
        m_playheadItem->setLine(m_left - 10, yOfTick(tick), m_right + 10, yOfTick(tick));
}

void StaffScene::rebuild() {
    clear();
    m_playheadItem = nullptr;
    if (!m_score)
        return;
    // The staff always spans the legs and arms on both sides; torso and head stand beyond.
    m_left = columnCentre({core::Side::Left, core::BodyPart::Hand}) - kColumnWidth / 2;
    m_right = columnCentre({core::Side::Centre, core::BodyPart::Head}) + kColumnWidth / 2;
    const double top = yOfTick(m_score->endTick());
    addStaffLines(m_left, m_right, top);
    for (const core::ScoreColumn& column : m_score->columns)
        addColumn(column);
    QPen playhead(QColor(220, 40, 40), 2);
    playhead.setCosmetic(true);
    m_playheadItem =
        addLine(m_left - 10, yOfTick(m_playhead), m_right + 10, yOfTick(m_playhead), playhead);
    m_playheadItem->setZValue(10);
    setSceneRect(QRectF(m_left - 60, top - 40, m_right - m_left + 100,
                        -top + kStartHeight + kLabelHeight + 60));
}

void StaffScene::addStaffLines(double left, double right, double top) {
    QPen staff(kStaffLine, 1.5);
    const double outer = 4 * kColumnWidth; // between the leg columns and the upper body's
    for (double x : {0.0, -outer, outer})
        addLine(x, 0, x, top, staff);
    // The double bar at time 0, the starting position below it.
    addLine(-outer, 0, outer, 0, QPen(kStaffLine, 1.2));
    addLine(-outer, 4, outer, 4, QPen(kStaffLine, 2.5));
    addLine(-outer, kStartHeight + 8, outer, kStartHeight + 8, QPen(kStaffLine, 1.2));
    const core::NotationSettings& s = m_score->settings;
    const std::int64_t bar = core::kTicksPerBeat * s.beatsPerBar;
    QFont small;
    small.setPointSizeF(8);
    for (std::int64_t t = core::kTicksPerBeat; t < m_score->endTick(); t += core::kTicksPerBeat) {
        const double y = yOfTick(t);
        if (t % bar == 0) {
            addLine(-outer, y, outer, y, QPen(kBarLine, 1));
            QGraphicsTextItem* number = addText(QString::number(t / bar + 1), small);
            number->setPos(left - 34, y - 10);
        } else {
            addLine(-4, y, 4, y, QPen(kStaffLine, 1)); // a beat tick on the centre line
        }
    }
    QGraphicsTextItem* first = addText(QStringLiteral("1"), small);
    first->setPos(left - 34, -10);
    (void)right;
}

void StaffScene::addColumn(const core::ScoreColumn& column) {
    const bool left = column.key.side == core::Side::Left;
    const double centre = columnCentre(column.key);
    const double w = 0.75 * kColumnWidth;
    for (const core::Symbol& s : column.symbols) {
        const double y0 = yOfTick(s.end()), y1 = yOfTick(s.start);
        auto* item = new SymbolItem(QRectF(centre - w / 2, y0 + 1, w, std::max(2.0, y1 - y0 - 2)),
                                    s.value, left);
        item->setToolTip(tr("%1: %2 from beat %3 for %4 beats")
                             .arg(QString::fromStdString(core::columnKeyText(column.key)),
                                  QString::fromStdString(core::valueText(s.value)), beats(s.start),
                                  beats(s.duration)));
        item->setData(0, QVariant::fromValue<qulonglong>(s.id));
        addItem(item);
    }
    if (!column.symbols.empty()) // the starting position: the value at frame 0
        addItem(new SymbolItem(QRectF(centre - w / 2, 10, w, kStartHeight - 4),
                               column.symbols.front().value, left));
    QFont small;
    small.setPointSizeF(7);
    QGraphicsTextItem* label = addText(partLabel(column.key), small);
    label->setTextWidth(kColumnWidth * 1.6);
    label->setPos(centre - kColumnWidth * 0.8, kStartHeight + 12);
    label->setHtml(
        QStringLiteral("<div align='center'>%1</div>")
            .arg(partLabel(column.key).replace(QLatin1Char('\n'), QStringLiteral("<br>"))));
}

void StaffScene::mousePressEvent(QGraphicsSceneMouseEvent* event) {
    const QPointF p = event->scenePos();
    if (m_score && p.y() <= 0 && p.x() >= m_left - 40 && p.x() <= m_right + 40)
        emit seekRequested(std::clamp<std::int64_t>(tickAtY(p.y()), 0, m_score->endTick()));
    QGraphicsScene::mousePressEvent(event);
}

} // namespace kg::widgets
