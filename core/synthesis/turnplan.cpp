#include "synthesis/turnplan.h"

#include "notation/columns.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <numbers>

namespace kg::core {
namespace {

constexpr double kRadians = std::numbers::pi / 180.0;

// Degrees from a to b, in (-180, 180].
double wrapped(double d) {
    d = std::fmod(d, 360.0);
    if (d > 180.0)
        d -= 360.0;
    if (d <= -180.0)
        d += 360.0;
    return d;
}

double signedDegrees(const SymbolValue& turn) {
    return 45.0 * turn.turnEighths * (turn.clockwise ? -1.0 : 1.0); // counter-clockwise positive
}

// A turn sign of the source whose amount or sense the edited score changed, over the frames
// the capture turned in.
struct ChangedTurn {
    Side column = Side::Centre;
    std::int64_t first = 0, end = 0;
    double change = 0.0;         // degrees the body turns more (counter-clockwise positive)
    std::vector<double> profile; // per frame from `first`: the share of the capture's turn done

    double degreesBy(std::int64_t f) const {
        if (f <= first)
            return 0.0;
        return change * profile[static_cast<std::size_t>(std::min(f, end - 1) - first)];
    }
};

class TurnPlanner {
public:
    explicit TurnPlanner(const TurnPlanInput& in) : m_in(in), m_up(in.source->room.up) {}

    TurnPlan run() {
        for (const ColumnKey& key : supportColumns())
            collect(m_in.sourceNotation->column(key), m_in.edited->column(key));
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
                const TurnPivot pivot = m_in.pivot(turn.column, f);
                const glm::dvec3 at = total.apply(pivot.at); // where the turn so far put it
                BodyTurn about{.rotation = glm::angleAxis(share * kRadians, m_up)};
                about.shift = at - about.rotation * at;
                total = about.after(total);
                out.pivots[i] |= pivot.feet == 0 ? 3 : pivot.feet;
            }
            out.turns[i] = total;
        }
        return out;
    }

private:
    // The source's turn signs that the edited score has at the same time with another amount
    // or sense, or not at all (no turn sign in their column over their ticks: deleted, or
    // given another sign). A turn moved, stretched or inserted keeps the capture's turn for now
    // (docs/supports.md section 7, "What does not hold yet").
    void collect(const ScoreColumn* source, const ScoreColumn* edited) {
        if (!source || !edited)
            return;
        for (const Symbol& s : source->symbols) {
            if (s.value.sign != Sign::Turn || !s.source)
                continue;
            const Symbol* now = symbolAt(*edited, s.start);
            const bool changed = now && now->start == s.start && now->duration == s.duration &&
                                 now->value.sign == Sign::Turn && now->value != s.value;
            if (!changed && turnDuring(*edited, s.start, s.end()))
                continue; // moved or stretched: the capture's turn is kept
            ChangedTurn turn{.column = source->key.side,
                             .first = std::clamp(s.source->first, m_in.first, m_in.end - 1),
                             .change = (changed ? signedDegrees(now->value) : 0.0) -
                                       signedDegrees(s.value)};
            turn.end = std::clamp(s.source->end, turn.first + 1, m_in.end);
            widen(turn, signedDegrees(s.value) > 0.0 ? 1.0 : -1.0);
            turn.profile = profileOf(turn, signedDegrees(s.value));
            m_turns.push_back(std::move(turn));
        }
    }

    // Whether the column has a turn sign over ticks [from, to).
    static bool turnDuring(const ScoreColumn& column, std::int64_t from, std::int64_t to) {
        return std::ranges::any_of(column.symbols, [&](const Symbol& s) {
            return s.value.sign == Sign::Turn && s.start < to && s.end() > from;
        });
    }

    // The sign's frames start where the facing has already left its direction by up to the
    // notator's dwell, and end where it is that near the next: the capture's turn goes on
    // either side, turning the same way, until the facing is on the direction itself (up to a
    // quarter beat). Those frames belong to the turn too, or a turn given the other sense
    // would start late and end early.
    void widen(ChangedTurn& turn, double sense) const {
        const std::vector<float>& raw = m_in.source->sampled.rawFacing;
        const std::vector<std::uint8_t>& facing = m_in.sourceNotation->facing;
        auto at = [&](std::int64_t f) {
            return static_cast<double>(raw[static_cast<std::size_t>(f)]);
        };
        auto direction = [&](std::int64_t f) { return 45.0 * facing[static_cast<std::size_t>(f)]; };
        const std::int64_t most = std::max(1, m_in.edited->settings.framesPerBeat / 4);
        const double start = direction(turn.first), end = direction(turn.end - 1);
        for (std::int64_t k = 0; k < most && turn.first > m_in.first + 1 &&
                                 wrapped(at(turn.first) - at(turn.first - 1)) * sense > 0.0 &&
                                 wrapped(at(turn.first - 1) - start) * sense > 0.0;
             ++k)
            --turn.first;
        for (std::int64_t k = 0; k < most && turn.end < m_in.end &&
                                 wrapped(at(turn.end) - at(turn.end - 1)) * sense > 0.0 &&
                                 wrapped(end - at(turn.end - 1)) * sense > 0.0;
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
                       : wrapped(static_cast<double>(raw[static_cast<std::size_t>(f)]) -
                                 static_cast<double>(raw[static_cast<std::size_t>(f - 1)]));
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
