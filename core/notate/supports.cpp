#include "notate/supports.h"

#include "bvh/skeleton.h"
#include "notate/performerframe.h"
#include "util/degrees.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <numbers>
#include <set>

namespace kg::core {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

Error invalid(const std::string& why) {
    return Error{.code = ErrorCode::Invalid, .message = "supports: " + why};
}

// The rest pose (every rotation zero, every translation its OFFSET): the distance of two nodes.
double restDistance(const Skeleton& skeleton, int a, int b) {
    std::vector<glm::dvec3> rest(skeleton.size());
    for (std::size_t n = 0; n < skeleton.size(); ++n) {
        const int p = skeleton.nodes[n].parent;
        rest[n] = (p < 0 ? glm::dvec3(0.0) : rest[static_cast<std::size_t>(p)]) +
                  skeleton.nodes[n].offset;
    }
    return glm::length(rest[static_cast<std::size_t>(a)] - rest[static_cast<std::size_t>(b)]);
}

// Runs of equal values shorter than `least` frames take their neighbours' value, the shortest
// first (the earliest of equals). A flipped run joins both its neighbours into one run; the runs
// are kept in a list and ordered by (length, start), so that an hour of frames with thousands
// of short runs takes n log n, not n times the number of runs.
void absorbShortRuns(std::vector<char>& values, std::int64_t least) {
    struct Run {
        std::int64_t start, length;
        std::size_t prev, next; // indices into `runs`; kNone at the ends
    };
    constexpr std::size_t kNone = static_cast<std::size_t>(-1);
    std::vector<Run> runs;
    const auto n = static_cast<std::int64_t>(values.size());
    for (std::int64_t i = 0, start = 0; i <= n; ++i)
        if (i == n || (i > 0 && values[static_cast<std::size_t>(i)] !=
                                    values[static_cast<std::size_t>(i - 1)])) {
            runs.push_back({start, i - start, runs.empty() ? kNone : runs.size() - 1, kNone});
            if (runs.size() > 1)
                runs[runs.size() - 2].next = runs.size() - 1;
            start = i;
        }
    std::set<std::pair<std::int64_t, std::int64_t>> shortest; // (length, start)
    std::map<std::int64_t, std::size_t> byStart;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        shortest.insert({runs[r].length, runs[r].start});
        byStart[runs[r].start] = r;
    }
    std::size_t alive = runs.size();
    while (alive >= 2 && !shortest.empty() && shortest.begin()->first < least) {
        const std::size_t r = byStart.at(shortest.begin()->second);
        Run& run = runs[r];
        const char flipped = values[static_cast<std::size_t>(run.start)] ? 0 : 1;
        std::fill_n(values.begin() + run.start, run.length, flipped);
        // One run from the first of prev/run to the last of run/next.
        std::size_t first = r;
        for (std::size_t side : {run.prev, run.next}) {
            if (side == kNone)
                continue;
            shortest.erase({runs[side].length, runs[side].start});
            --alive;
        }
        shortest.erase({run.length, run.start});
        if (run.prev != kNone) {
            first = run.prev;
            byStart.erase(run.start);
            runs[first].length += run.length;
            runs[first].next = run.next;
        }
        if (run.next != kNone) {
            const Run next = runs[run.next];
            byStart.erase(next.start);
            runs[first].length += next.length;
            runs[first].next = next.next;
            if (next.next != kNone)
                runs[next.next].prev = first;
        }
        shortest.insert({runs[first].length, runs[first].start});
    }
}

// Horizontal speed of the pelvis at frame f: central differences, one-sided at the ends.
double horizontalSpeed(const std::vector<glm::vec3>& positions, std::size_t f, const glm::dvec3& up,
                       double frameTime) {
    const std::size_t frames = positions.size();
    const std::size_t a = f > 0 ? f - 1 : f, b = f + 1 < frames ? f + 1 : f;
    if (a == b)
        return 0.0;
    glm::dvec3 d = glm::dvec3(positions[b]) - glm::dvec3(positions[a]);
    d -= up * glm::dot(d, up);
    return glm::length(d) / (static_cast<double>(b - a) * frameTime);
}

// The measurement of one clip, step by step (docs/supports.md section 2).
class Measurer {
public:
    Measurer(const SupportInput& in, const SupportSampler& sampled)
        : m_in(in), m_room(in.mapping->up), m_frames(in.clip->frameCount), m_sampled(sampled) {}

    SupportMeasure run() {
        m_out.leg = legLength();
        m_out.floor = m_in.settings.supports.floorHeight.value_or(floorHeight());
        for (int side = 0; side < 2; ++side)
            m_out.contact[side] = contact(side);
        m_out.still = still();
        findSteps();
        findTurns();
        findHolds();
        return std::move(m_out);
    }

private:
    double frameTime() const { return m_in.clip->frameTime; }
    std::int64_t beatFrames(double beats) const {
        return static_cast<std::int64_t>(std::ceil(beats * m_in.settings.framesPerBeat));
    }

    double legLength() const {
        double sum = 0;
        for (int side = 0; side < 2; ++side) {
            const SupportLeg& leg = m_sampled.leg(side);
            sum += restDistance(*m_in.skeleton, leg.hip, leg.knee) +
                   restDistance(*m_in.skeleton, leg.knee, leg.ankle);
        }
        return sum / 2;
    }

    double floorHeight() const {
        std::vector<double> lowest(m_frames);
        for (std::size_t f = 0; f < m_frames; ++f)
            lowest[f] = std::min(m_sampled.lowest[0][f], m_sampled.lowest[1][f]);
        const auto at = static_cast<std::size_t>(
            std::floor(m_in.settings.supports.floorPercentile * static_cast<double>(m_frames - 1)));
        std::nth_element(lowest.begin(), lowest.begin() + static_cast<long>(at), lowest.end());
        return lowest[at];
    }

    std::vector<char> contact(int side) const {
        std::vector<char> on(m_frames);
        const double near = m_in.settings.supports.contactHeight * m_out.leg;
        const double slow = m_in.settings.supports.contactSpeed * m_out.leg;
        for (std::size_t f = 0; f < m_frames; ++f)
            on[f] = m_sampled.lowest[side][f] - m_out.floor <= near &&
                    m_sampled.lowestSpeed[side][f] < slow;
        absorbShortRuns(on, std::max<std::int64_t>(beatFrames(0.125), 2));
        return on;
    }

    std::vector<char> still() const {
        std::vector<char> out(m_frames);
        const double slow = m_in.settings.supports.stillSpeed * m_out.leg;
        for (std::size_t f = 0; f < m_frames; ++f)
            out[f] = horizontalSpeed(m_sampled.pelvis, f, m_room.up, frameTime()) < slow;
        // Only still runs of half a beat or more count.
        const std::int64_t least = beatFrames(0.5);
        for (std::size_t f = 0; f < m_frames;) {
            std::size_t end = f;
            while (end < m_frames && out[end] == out[f])
                ++end;
            if (out[f] && static_cast<std::int64_t>(end - f) < least)
                std::fill(out.begin() + static_cast<long>(f), out.begin() + static_cast<long>(end),
                          0);
            f = end;
        }
        return out;
    }

    bool touchDown(int side, std::size_t f) const {
        return f > 0 && m_out.contact[side][f] && !m_out.contact[side][f - 1];
    }

    // The body stands still from frame `f` on for a short run (max(1/8 beat, 2 frames)).
    bool staysStill(std::size_t f) const {
        const auto run = static_cast<std::size_t>(std::max<std::int64_t>(beatFrames(0.125), 2));
        for (std::size_t g = f; g < std::min(f + run, m_frames); ++g)
            if (!m_out.still[g])
                return false;
        return true;
    }

    void findSteps();
    SymbolValue stepValue(int side, std::size_t first, std::size_t end) const;
    void findTurns();
    void findHolds();

    const SupportInput& m_in;
    RoomAxes m_room;
    std::size_t m_frames;
    const SupportSampler& m_sampled;
    SupportMeasure m_out;
};

// Every touch-down starts a step, which ends at the next touch-down of either foot, at this
// foot's lift-off, or where a still run begins (a still run beginning on the step's first frame
// drops it; one already going on when the foot comes down does not end it: a place step).
void Measurer::findSteps() {
    for (std::size_t f = 1; f < m_frames; ++f)
        for (int side = 0; side < 2; ++side) {
            if (!touchDown(side, f))
                continue;
            if (staysStill(f))
                continue;
            std::size_t end = f + 1;
            while (end < m_frames && m_out.contact[side][end] && !touchDown(0, end) &&
                   !touchDown(1, end) && !(m_out.still[end] && !m_out.still[end - 1]))
                ++end;
            m_out.steps.push_back(
                {.side = side == 0 ? Side::Left : Side::Right,
                 .frames = {static_cast<std::int64_t>(f), static_cast<std::int64_t>(end)},
                 .value = stepValue(side, f, end)});
        }
}

SymbolValue Measurer::stepValue(int side, std::size_t first, std::size_t end) const {
    return measuredStep(m_sampled, m_room, (*m_in.facing)[first], side, first, end,
                        m_in.settings.supports, m_out.leg);
}

// Changes of the quantised facing in one sense make one turn, unless the raw facing dwells on a
// direction between them (within turnDwell degrees) for a quarter beat or more. A turn spans
// from the last frame the raw facing is near where it starts to the first it is near where it
// ends; it stands on the foot in contact at its middle, on both (or in the air) otherwise.
void Measurer::findTurns() {
    const std::vector<std::uint8_t>& facing = *m_in.facing;
    const std::vector<float>& raw = m_sampled.rawFacing;
    auto near = [&](std::size_t f, int k) {
        return std::fabs(degreesFromTo(raw[f], 45.0 * k)) <= m_in.settings.supports.turnDwell;
    };
    struct Change {
        std::size_t frame;
        int from, to, eighths; // eighths: signed, counter-clockwise positive
    };
    std::vector<Change> changes;
    for (std::size_t f = 1; f < m_frames; ++f)
        if (facing[f] != facing[f - 1]) {
            int d = (facing[f] - facing[f - 1] + 8) % 8;
            if (d > 4 || (d == 4 && degreesFromTo(raw[f - 1], raw[f]) < 0))
                d -= 8;
            changes.push_back({f, facing[f - 1], facing[f], d});
        }
    const std::int64_t dwell = beatFrames(0.25);
    for (std::size_t i = 0; i < changes.size();) {
        std::size_t j = i;
        int eighths = changes[i].eighths;
        while (j + 1 < changes.size() && (changes[j + 1].eighths > 0) == (eighths > 0)) {
            std::int64_t run = 0, longest = 0; // frames on the direction between them
            for (std::size_t f = changes[j].frame; f < changes[j + 1].frame; ++f) {
                run = near(f, changes[j].to) ? run + 1 : 0;
                longest = std::max(longest, run);
            }
            if (longest >= dwell)
                break;
            eighths += changes[++j].eighths;
        }
        std::size_t first = changes[i].frame;
        while (first > 0 && !near(first, changes[i].from))
            --first;
        std::size_t end = changes[j].frame;
        while (end < m_frames && !near(end, changes[j].to))
            ++end;
        end = std::min(end + 1, m_frames);
        const std::size_t middle = (first + end) / 2;
        const bool left = m_out.contact[0][middle], right = m_out.contact[1][middle];
        m_out.turns.push_back(
            {.side = left == right ? Side::Centre : (left ? Side::Left : Side::Right),
             .frames = {static_cast<std::int64_t>(first), static_cast<std::int64_t>(end)},
             .eighths = std::abs(eighths),
             .counterClockwise = eighths > 0});
        i = j + 1;
    }
}

// Every frame a foot is on the floor that none of its steps and no turn in its column covers is
// held (docs/supports.md: the weight stays on a foot while the body sways without a step), but
// for a push-off: once the other foot has come down while the body moves, the weight has gone
// over to it until this foot lifts (a walk's trailing foot), or until the body stands still.
void Measurer::findHolds() {
    for (int side = 0; side < 2; ++side) {
        const Side key = side == 0 ? Side::Left : Side::Right;
        std::vector<char> covered(m_frames, 0);
        auto cover = [&](const FrameRange& r) {
            std::fill(covered.begin() + r.first, covered.begin() + r.end, 1);
        };
        for (const SupportStep& step : m_out.steps)
            if (step.side == key)
                cover(step.frames);
        for (const SupportTurn& turn : m_out.turns)
            if (turn.side == key || turn.side == Side::Centre)
                cover(turn.frames);
        bool pushing = false;
        std::int64_t first = -1;
        for (std::size_t f = 0; f <= m_frames; ++f) {
            bool held = false;
            if (f < m_frames && m_out.contact[side][f]) {
                if (touchDown(1 - side, f) && !m_out.still[f])
                    pushing = true;
                if (f > 0 && m_out.still[f] && !m_out.still[f - 1])
                    pushing = false;
                held = !covered[f] && !pushing;
            } else {
                pushing = false;
            }
            if (held && first < 0)
                first = static_cast<std::int64_t>(f);
            if (!held && first >= 0) {
                m_out.holds.push_back(
                    {.side = key, .frames = {first, static_cast<std::int64_t>(f)}});
                first = -1;
            }
        }
    }
}

} // namespace

// Direction: the root's travel over the step in the performer frame of the facing at its start
// (place when short); level: the median knee bend (low), else the median foot pitch (high).
SymbolValue measuredStep(const SupportSampler& sampled, const RoomAxes& room, int facing, int side,
                         std::size_t first, std::size_t end, const SupportSettings& settings,
                         double leg) {
    const std::size_t last = std::min(end, sampled.pelvis.size() - 1);
    glm::dvec3 travel = glm::dvec3(sampled.pelvis[last]) - glm::dvec3(sampled.pelvis[first]);
    travel -= room.up * glm::dot(travel, room.up);
    SymbolValue value{Direction::Place, Level::Middle};
    if (glm::length(travel) >= settings.placeDistance * leg) {
        const PerformerBasis basis = facingBasis(room, facing);
        const double azimuth =
            std::atan2(glm::dot(travel, basis.left), glm::dot(travel, basis.forward)) * kDegrees;
        const int octant = static_cast<int>(std::lround(azimuth / 45.0)) & 7; // 0 forward, left+
        constexpr Direction kByOctant[8] = {Direction::Forward,  Direction::LeftForward,
                                            Direction::Left,     Direction::LeftBackward,
                                            Direction::Backward, Direction::RightBackward,
                                            Direction::Right,    Direction::RightForward};
        value.direction = kByOctant[octant];
    }
    const auto from = static_cast<std::ptrdiff_t>(first), to = static_cast<std::ptrdiff_t>(end);
    // Bend and pitch fall as the cosine and the rise grow: the upper median of the angles is the
    // lower median of what is kept (no trigonometry per frame).
    auto lowerMedian = [&](const std::vector<float>& values) {
        std::vector<float> v(values.begin() + from, values.begin() + to);
        std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end(),
                         std::greater<>());
        return std::clamp(static_cast<double>(v[v.size() / 2]), -1.0, 1.0);
    };
    const double bend = std::acos(lowerMedian(sampled.kneeCosine[side])) * kDegrees;
    const double pitch = -std::asin(lowerMedian(sampled.footRise[side])) * kDegrees;
    if (bend > settings.bentKnee)
        value.level = Level::Low;
    else if (pitch > settings.raisedFoot)
        value.level = Level::High;
    return value;
}

Result<SupportMeasure> measureSupports(const SupportInput& input, const SupportSampler& sampled) {
    if (!input.clip || !input.skeleton || !input.mapping || !input.facing)
        return invalid("the clip, its skeleton, its mapping and its facing are needed");
    if (input.clip->frameCount == 0 || input.facing->size() != input.clip->frameCount ||
        sampled.pelvis.size() != input.clip->frameCount)
        return invalid("the facing and the samples must cover every frame of a clip that has "
                       "frames");
    return Measurer(input, sampled).run();
}

Result<SupportMeasure> measureSupports(const SupportInput& input) {
    if (!input.clip || !input.skeleton || !input.mapping || !input.facing)
        return invalid("the clip, its skeleton, its mapping and its facing are needed");
    std::optional<SupportSampler> sampler =
        SupportSampler::create(*input.clip, *input.skeleton, *input.mapping);
    if (!sampler)
        return invalid("both thighs, lower legs and feet must be mapped");
    sampler->sampleAll(*input.clip, *input.skeleton);
    return measureSupports(input, *sampler);
}

} // namespace kg::core
