#include "synthesis/turnplan.h"

#include "notation/columns.h"
#include "util/degrees.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <numbers>
#include <span>

namespace kg::core {
namespace {

constexpr double kRadians = std::numbers::pi / 180.0;
// Of the notator's dwell: how near its start (and end) direction an inserted turn is at its
// first (and last) frame, so that its notation starts and ends with the sign.
constexpr double kNearShare = 0.8;
// How far the capture's body must turn above a foot on the floor (degrees) before a foot that did
// not turn with it is taken to stay.
constexpr double kStayingTurn = 10.0;

double signedDegrees(const SymbolValue& turn) {
    return 45.0 * turn.turnEighths * (turn.clockwise ? -1.0 : 1.0); // counter-clockwise positive
}

// A turn sign of the source whose amount or sense the edited score changed, over the frames
// the capture turned in.
struct ChangedTurn {
    Side column = Side::Centre;
    std::int64_t first = 0, end = 0;
    double change = 0.0; // degrees the body turns more (counter-clockwise positive)
    std::array<float, 2> pivots{0.5f, 0.5f}; // per foot, the share of ankle to tip turned about
    std::uint8_t staying = 0;    // the feet (bits) the capture turned above without turning them
    bool inserted = false;       // where the capture did not turn: on both feet, each swivels
    std::vector<double> profile; // per frame from `first`: the share of the capture's turn done
    std::int64_t signFirst = 0, signEnd = 0; // the sign's own frames (the turn widens past them)
    std::uint8_t stillBefore = 0, stillAfter = 0; // feet the capture did not turn, either side

    double degreesBy(std::int64_t f) const {
        if (f <= first)
            return 0.0;
        return change * profile[static_cast<std::size_t>(std::min(f, end - 1) - first)];
    }
};

// The shape of an inserted turn of `whole` degrees whose sign spans n + 1 frames: kNearShare of
// the dwell into it at its first frame and that short of the end at its last, easing from and
// to rest just outside (at a continuous speed). Between, it crosses fast the band of dwell + 5
// degrees about each direction it starts from, passes or ends at (three times as fast as
// elsewhere, and faster on a slow turn: each band within an eighth of a beat), so that the
// notator starts and ends it with the sign though the body sways, and does not split it at a
// direction it passes (a quarter beat within the dwell of one splits a turn).
class InsertedTurn {
public:
    InsertedTurn(double whole, double n, double dwell, double room, double framesPerBeat)
        : m_whole(whole), m_near(kNearShare * dwell), m_n(n) {
        const double band = dwell + 5.0;
        auto fast = [&](double d) {
            const double nearest = 45.0 * std::round(d / 45.0);
            return nearest >= 0.0 && nearest <= m_whole && std::abs(d - nearest) < band;
        };
        double slowDegrees = 0.0, fastDegrees = 0.0;
        for (double d = m_near; d <= m_whole - m_near; d += kStep)
            (fast(d) ? fastDegrees : slowDegrees) += kStep;
        // The time a fast degree takes against a slow one: a third, or less where the turn is
        // so slow that a band would take more than an eighth of a beat (2 band r n <= q T).
        // Where the bands leave no slow degrees (a dwell set to 17.5 degrees or more), a third.
        const double q = framesPerBeat / 8.0;
        const double over = 2.0 * band * m_n - q * fastDegrees;
        const double ratio = over > 0.0 && slowDegrees > 0.0
                                 ? std::min(1.0 / 3.0, q * slowDegrees / over)
                                 : 1.0 / 3.0;
        double time = 0.0; // in frames at the slow speed of one degree a frame
        for (double d = m_near; d <= m_whole - m_near; d += kStep) {
            m_degrees.push_back(d);
            m_time.push_back(time);
            time += kStep * (fast(d) ? ratio : 1.0);
        }
        m_slow = std::max(time, kStep) / m_n; // degrees a frame away from the directions
        for (double& t : m_time)
            t /= m_slow;
        const double edge = m_slow / std::max(ratio, 1e-6); // its speed at the sign's ends
        m_ease = std::clamp(2.0 * m_near / edge, 1.0, std::max(1.0, room));
    }

    double ease() const { return m_ease; }

    // The share of the turn done x frames after the sign's first frame.
    double shareAt(double x) const {
        const double e = m_ease;
        if (x <= -e)
            return 0.0;
        if (x < 0.0)
            return m_near * ((x + e) / e) * ((x + e) / e) / m_whole;
        if (x - m_n >= e)
            return 1.0;
        if (x > m_n)
            return 1.0 - m_near * ((e - (x - m_n)) / e) * ((e - (x - m_n)) / e) / m_whole;
        const auto at = std::ranges::upper_bound(m_time, x) - m_time.begin();
        if (at <= 0)
            return m_near / m_whole;
        const auto i = static_cast<std::size_t>(at - 1);
        if (i + 1 >= m_time.size())
            return (m_whole - m_near) / m_whole;
        const double u = (x - m_time[i]) / (m_time[i + 1] - m_time[i]);
        return (m_degrees[i] + u * (m_degrees[i + 1] - m_degrees[i])) / m_whole;
    }

private:
    static constexpr double kStep = 0.25; // degrees
    double m_whole, m_near, m_n, m_slow = 1.0, m_ease = 1.0;
    std::vector<double> m_degrees, m_time; // the turn's middle part: degrees done, frames taken
};

class TurnPlanner {
public:
    explicit TurnPlanner(const TurnPlanInput& in) : m_in(in), m_up(in.source->room.up) {}

    TurnPlan run() {
        if (m_in.end - m_in.first < 3)
            return {}; // no room to turn in (a clip of a frame or two)
        for (const ColumnKey& key : supportColumns()) {
            collect(m_in.sourceNotation->column(key), m_in.edited->column(key));
            collectAdded(m_in.edited->column(key), m_in.sourceNotation->column(key));
        }
        if (m_turns.empty())
            return {};
        const auto n = static_cast<std::size_t>(m_in.end - m_in.first);
        TurnPlan out{.turns = std::vector<BodyTurn>(n), .pivots = std::vector<std::uint8_t>(n)};
        BodyTurn total;
        for (std::int64_t f = m_in.first; f < m_in.end; ++f) {
            const auto i = static_cast<std::size_t>(f - m_in.first);
            for (const ChangedTurn& turn : m_turns) {
                const double share = turn.degreesBy(f) - turn.degreesBy(f - 1);
                if (share == 0.0)
                    continue;
                const TurnPivot pivot = m_in.pivot(turn.column, f, turn.pivots);
                const glm::dvec3 at = total.apply(pivot.at); // where the turn so far put it
                BodyTurn about{.rotation = glm::angleAxis(share * kRadians, m_up)};
                about.shift = at - about.rotation * at;
                total = about.after(total);
                // A foot the capture's body turned above stays where it stands (bit 4: the
                // turn goes on, on no foot that turns with it).
                const std::uint8_t turning = pivot.feet & ~turn.staying & ~heldBeside(turn, f) & 3;
                out.pivots[i] |= pivot.feet == 0 ? 3 : (turning != 0 ? turning : 4);
                if (turn.inserted && pivot.feet == 3)
                    out.pivots[i] |= 8; // each foot swivels in place
            }
            out.turns[i] = total;
        }
        return out;
    }

private:
    // The source's turn signs that the edited score does not have as they are: at the same time
    // with another amount or sense (the body turns by the change), or with no turn sign in
    // their column over their ticks (deleted, or given another sign: the body turns back by the
    // whole turn). A turn moved or stretched keeps the capture's turn for now (docs/supports.md
    // section 7): the capture's turn there, undone, would take a foot on the floor with it.
    void collect(const ScoreColumn* source, const ScoreColumn* edited) {
        if (!source)
            return;
        for (const Symbol& s : inWindow(*source)) {
            if (s.value.sign != Sign::Turn || !s.source)
                continue;
            const Symbol* now = edited ? symbolAt(*edited, s.start) : nullptr;
            if (now && sameWriting(*now, s))
                continue;
            const bool changed = now && now->start == s.start && now->duration == s.duration &&
                                 now->value.sign == Sign::Turn;
            if (!changed && edited &&
                (turnDuring(*edited, s.start, s.end()) || movedTo(*edited, *source, s)))
                continue;
            ChangedTurn turn{.column = source->key.side,
                             .first = std::clamp(s.source->first, m_in.first, m_in.end - 1),
                             .change = (changed ? signedDegrees(now->value) : 0.0) -
                                       signedDegrees(s.value)};
            turn.end = std::clamp(s.source->end, turn.first + 1, m_in.end);
            turn.signFirst = firstFrameAt(s.start, m_in.edited->settings);
            turn.signEnd = firstFrameAt(s.end(), m_in.edited->settings);
            widen(turn, signedDegrees(s.value) > 0.0 ? 1.0 : -1.0, changed);
            turn.stillBefore = stillFeet(turn.first, std::min(turn.signFirst, turn.end));
            turn.stillAfter = stillFeet(std::max(turn.signEnd, turn.first) - 1, turn.end);
            turn.profile = profileOf(turn, signedDegrees(s.value));
            swivels(turn);
            m_turns.push_back(std::move(turn));
        }
    }

    // The feet (bits) that stand on a step or hold of the edited score at frame f outside the
    // turn sign's own frames (the turn widens past them, and a sign trimmed beside its column's
    // steps has the capture's turn over them) where the capture did not turn them with the body
    // there: the body turned above them, and so does the edited turn, or they would slide.
    std::uint8_t heldBeside(const ChangedTurn& turn, std::int64_t f) const {
        if (f >= turn.signFirst && f < turn.signEnd)
            return 0;
        const std::uint8_t still = f < turn.signFirst ? turn.stillBefore : turn.stillAfter;
        if (still == 0)
            return 0;
        const std::int64_t tick = frameTick(f, m_in.edited->settings);
        std::uint8_t held = 0;
        for (Side side : {Side::Left, Side::Right}) {
            const ScoreColumn* column = m_in.edited->column({side, BodyPart::Support});
            const Symbol* s = column ? symbolAt(*column, tick) : nullptr;
            if (s && s->value.sign != Sign::Turn)
                held |= side == Side::Left ? 1 : 2;
        }
        return held & still;
    }

    // How one foot of the capture turned over frames [first, end) against the body above it:
    // its swivel on the floor, and the body's facing change over the foot's frames there.
    struct FootTurn {
        FootSwivel swivel;
        double body = 0.0;
        // Whether the body turned at least `least` degrees above the foot and the foot less
        // than half as far: the body turned above it, not with it.
        bool stayed(double least) const {
            return std::abs(body) >= least && std::abs(swivel.degrees) < 0.5 * std::abs(body);
        }
    };
    FootTurn footTurn(std::size_t side, std::int64_t first, std::int64_t end) const {
        const std::vector<float>& raw = m_in.source->sampled.rawFacing;
        const std::vector<char>& contact = m_in.source->measure.contact[side];
        FootTurn out{.swivel = footSwivel(m_in.source->feet[side], contact, first, end, m_up)};
        for (auto f = static_cast<std::size_t>(std::max<std::int64_t>(first, 0) + 1);
             f < static_cast<std::size_t>(end); ++f)
            if (contact[f] && contact[f - 1])
                out.body +=
                    degreesFromTo(static_cast<double>(raw[f - 1]), static_cast<double>(raw[f]));
        return out;
    }

    // The feet (bits) the capture did not turn with the body over frames [first, end) (the body
    // a degree or more).
    std::uint8_t stillFeet(std::int64_t first, std::int64_t end) const {
        std::uint8_t out = 0;
        for (std::size_t side = 0; side < 2; ++side)
            if (footTurn(side, first, end).stayed(1.0))
                out |= static_cast<std::uint8_t>(1 << side);
        return out;
    }

    // How the capture's feet turned in the turn's frames: the point of each it turned about, and
    // which it did not turn with the body (by less than half as much, where the body turned 10
    // degrees or more above it): the body turned above that foot, and so does the edited turn.
    void swivels(ChangedTurn& turn) const {
        for (std::size_t side = 0; side < 2; ++side) {
            const FootTurn foot = footTurn(side, turn.first, turn.end);
            turn.pivots[side] = foot.swivel.pivot;
            if (foot.stayed(kStayingTurn))
                turn.staying |= static_cast<std::uint8_t>(1 << side);
        }
    }

    // The edited score's turn signs inserted where the source's column has none: done at an even
    // speed over the sign's frames, easing in and out just outside them.
    void collectAdded(const ScoreColumn* edited, const ScoreColumn* source) {
        if (!edited)
            return;
        for (const Symbol& s : inWindow(*edited)) {
            if (s.value.sign != Sign::Turn)
                continue;
            if (source && (turnDuring(*source, s.start, s.end()) || movedTo(*source, *edited, s)))
                continue; // the same, changed (collect() has it), moved or stretched
            const NotationSettings& settings = m_in.edited->settings;
            const std::int64_t a =
                std::clamp(firstFrameAt(s.start, settings), m_in.first + 1, m_in.end - 1);
            const std::int64_t b = std::clamp(firstFrameAt(s.end(), settings), a + 1, m_in.end);
            const InsertedTurn shape(
                std::abs(signedDegrees(s.value)),
                static_cast<double>(std::max<std::int64_t>(1, b - 1 - a)),
                settings.supports.turnDwell,
                static_cast<double>(std::min(a - m_in.first - 1, m_in.end - b)),
                static_cast<double>(settings.framesPerBeat));
            const auto k = static_cast<std::int64_t>(std::ceil(shape.ease()));
            // On whichever feet are on the floor: where the other foot stands too, the turn is
            // on both (and written across both columns), about the point between them.
            ChangedTurn turn{.column = Side::Centre,
                             .first = std::max(m_in.first, a - k),
                             .end = std::min(m_in.end, b + k),
                             .change = signedDegrees(s.value),
                             .inserted = true};
            for (std::int64_t f = turn.first; f < turn.end; ++f)
                turn.profile.push_back(shape.shareAt(static_cast<double>(f - a)));
            turn.profile.back() = 1.0;
            m_turns.push_back(std::move(turn));
        }
    }

    // Whether `column` has `turn` moved clear of its ticks, from where `other` (the same
    // column of the other score) has none: the same turn, starting no farther from it than the
    // longer of the two lasts (the editor carries a turn along with the step before it).
    static bool movedTo(const ScoreColumn& column, const ScoreColumn& other, const Symbol& turn) {
        const std::int64_t reach = turn.duration;
        return std::ranges::any_of(
            symbolsOver(column, turn.start - reach - 1, turn.end() + reach + 1),
            [&](const Symbol& s) {
                return s.value == turn.value &&
                       std::abs(s.start - turn.start) <= std::max(s.duration, turn.duration) &&
                       !turnDuring(other, s.start, s.end());
            });
    }

    // Whether the column has a turn sign over ticks [from, to).
    static bool turnDuring(const ScoreColumn& column, std::int64_t from, std::int64_t to) {
        return std::ranges::any_of(symbolsOver(column, from, to),
                                   [](const Symbol& s) { return s.value.sign == Sign::Turn; });
    }

    // The column's symbols over the window's frames.
    std::span<const Symbol> inWindow(const ScoreColumn& column) const {
        const NotationSettings& settings = m_in.edited->settings;
        return symbolsOver(column, frameTick(m_in.first, settings),
                           frameTick(m_in.end, settings) + 1);
    }

    // The sign's frames start where the facing has already left its direction by up to the
    // notator's dwell, and end where it is that near the next: the capture's turn goes on
    // either side, turning the same way, until the facing is on the direction itself (up to a
    // quarter beat). Those frames belong to the turn too, or a turn given the other sense
    // would start late and end early. A deleted turn is widened after its sign only (`before`
    // false): before it the feet still hold while the body turns less than the dwell, and
    // turning that back swivelled them round the point between them (the hops' half turn).
    void widen(ChangedTurn& turn, double sense, bool before) const {
        const std::vector<float>& raw = m_in.source->sampled.rawFacing;
        const std::vector<std::uint8_t>& facing = m_in.sourceNotation->facing;
        auto at = [&](std::int64_t f) {
            return static_cast<double>(raw[static_cast<std::size_t>(f)]);
        };
        auto direction = [&](std::int64_t f) { return 45.0 * facing[static_cast<std::size_t>(f)]; };
        const std::int64_t most = std::max(1, m_in.edited->settings.framesPerBeat / 4);
        const double start = direction(turn.first), end = direction(turn.end - 1);
        for (std::int64_t k = 0; before && k < most && turn.first > m_in.first + 1 &&
                                 degreesFromTo(at(turn.first - 1), at(turn.first)) * sense > 0.0 &&
                                 degreesFromTo(start, at(turn.first - 1)) * sense > 0.0;
             ++k)
            --turn.first;
        for (std::int64_t k = 0; k < most && turn.end < m_in.end &&
                                 degreesFromTo(at(turn.end - 1), at(turn.end)) * sense > 0.0 &&
                                 degreesFromTo(at(turn.end - 1), end) * sense > 0.0;
             ++k)
            ++turn.end;
    }

    // The share of the change done by each frame from the turn's first. As the capture turned
    // (its own turn scaled, so that a turn given the other sense mirrors it), on the frames
    // where only the turn's foot (or feet) is on the floor: a foot on the floor that the body
    // turned on would be dragged round, or lose its footing. Where the capture did not turn on
    // those frames (it turned while the weight went over), a smooth ramp over their longest run,
    // or over all of the turn's frames where there is none.
    std::vector<double> profileOf(const ChangedTurn& turn, double degrees) const {
        const std::uint8_t feet = turn.column == Side::Left    ? 1
                                  : turn.column == Side::Right ? 2
                                                               : 3;
        const std::vector<float>& raw = m_in.source->sampled.rawFacing;
        const auto n = static_cast<std::size_t>(turn.end - turn.first);
        std::vector<double> profile(n, 0.0);
        std::vector<char> alone(n, 0);
        for (std::size_t i = 0; i < n; ++i) {
            const std::int64_t f = turn.first + static_cast<std::int64_t>(i);
            alone[i] = (m_in.onFloor(f) & ~feet & 3) == 0;
            const double step =
                i == 0 ? 0.0
                       : degreesFromTo(static_cast<double>(raw[static_cast<std::size_t>(f - 1)]),
                                       static_cast<double>(raw[static_cast<std::size_t>(f)]));
            profile[i] = (i == 0 ? 0.0 : profile[i - 1]) + (alone[i] ? step : 0.0);
        }
        const double done = profile.back();
        if (done * degrees > 0.0 && std::abs(done) >= 0.5 * std::abs(degrees)) {
            for (double& p : profile)
                p /= done;
        } else {
            const auto [from, to] = longestRun(alone);
            const double length = static_cast<double>(to - from);
            for (std::size_t i = 0; i < n; ++i) {
                const double u = std::clamp(
                    (static_cast<double>(i) - static_cast<double>(from) + 1.0) / length, 0.0, 1.0);
                profile[i] = u * u * (3.0 - 2.0 * u);
            }
        }
        profile.back() = 1.0;
        return profile;
    }

    // The longest run of set entries [first, end); all of them where none is set.
    static std::pair<std::size_t, std::size_t> longestRun(const std::vector<char>& set) {
        std::size_t from = 0, to = set.size(), run = 0, longest = 0;
        for (std::size_t i = 0; i <= set.size(); ++i) {
            if (i < set.size() && set[i])
                continue;
            if (i - run > longest)
                longest = i - run, from = run, to = i;
            run = i + 1;
        }
        return {from, to};
    }

    const TurnPlanInput& m_in;
    glm::dvec3 m_up;
    std::vector<ChangedTurn> m_turns;
};

} // namespace

TurnPlan planTurns(const TurnPlanInput& input) {
    return TurnPlanner(input).run();
}

} // namespace kg::core
