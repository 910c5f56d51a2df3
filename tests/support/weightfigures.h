#pragma once
// How physical a motion's weight is (issue 13's plausibility bar), measured here apart from the
// code under test, straight from the node positions and the score: per support of the score, how
// far a foot point at the floor slides; how far a supporting foot is from the floor; how deep any
// foot goes below it; and the foot-skate ratio. Lengths in legs.

#include "supportticks.h"

#include "bvh/clip.h"
#include "mapping/resolvedmapping.h"
#include "notation/score.h"
#include "notation/settings.h"

#include <algorithm>
#include <array>
#include <glm/geometric.hpp>
#include <optional>
#include <vector>

namespace kg::test {

struct FootPoints {
    std::array<std::vector<int>, 2> points; // per foot (0 left): ankle, toe, every node below
};

inline FootPoints footPoints(const core::Clip& clip, const core::ResolvedMapping& mapping) {
    using namespace kg::core;
    FootPoints out;
    for (const ResolvedMapping::Segment& s : mapping.segments) {
        const int side = s.column.side == Side::Left ? 0 : s.column.side == Side::Right ? 1 : -1;
        if (side < 0)
            continue;
        auto& points = out.points[static_cast<std::size_t>(side)];
        if (s.column.part == BodyPart::LowerLeg)
            points.push_back(s.distal);
        if (s.column.part == BodyPart::Foot) {
            points.push_back(s.distal);
            for (std::size_t n = 0; n < clip.nodes.size(); ++n)
                for (int p = clip.nodes[n].parent; p >= 0;
                     p = clip.nodes[static_cast<std::size_t>(p)].parent)
                    if (p == s.distal)
                        points.push_back(static_cast<int>(n));
        }
    }
    return out;
}

struct WeightFigures {
    double slide = 0;    // the largest slide of a foot point at the floor within one support
    double offFloor = 0; // the largest distance of a supporting foot's lowest point from the floor
};

struct WeightRules {
    double leg = 1, floor = 0, contactHeight = 0.10, frameTime = 1.0 / 120;
    glm::dvec3 up{0, 1, 0};
    int framesPerBeat = 60;
};

using Positions = std::vector<std::vector<glm::dvec3>>; // per frame, per node

// Height of the lowest of `points` above the floor.
inline double lowestOf(const std::vector<glm::dvec3>& frame, const std::vector<int>& points,
                       const WeightRules& rules) {
    double low = 1e300;
    for (int n : points)
        low = std::min(low, glm::dot(frame[static_cast<std::size_t>(n)], rules.up) - rules.floor);
    return low;
}

// One support of one foot over frames [from, to): the largest slide of a point while it is
// within contact height of the floor (from where it first was there), and the largest distance
// of the foot's lowest point from the floor.
inline WeightFigures supportFigures(const Positions& positions, const std::vector<int>& points,
                                    std::int64_t from, std::int64_t to, const WeightRules& rules) {
    WeightFigures out;
    const double contact = rules.contactHeight * rules.leg;
    for (int n : points) {
        std::optional<glm::dvec3> start;
        for (std::int64_t f = from; f < to; ++f) {
            const glm::dvec3& p =
                positions[static_cast<std::size_t>(f)][static_cast<std::size_t>(n)];
            if (glm::dot(p, rules.up) - rules.floor >= contact)
                continue;
            if (!start)
                start = p;
            const glm::dvec3 d = p - *start;
            out.slide =
                std::max(out.slide, glm::length(d - rules.up * glm::dot(d, rules.up)) / rules.leg);
        }
    }
    for (std::int64_t f = from; f < to; ++f)
        out.offFloor = std::max(
            out.offFloor,
            std::abs(lowestOf(positions[static_cast<std::size_t>(f)], points, rules)) / rules.leg);
    return out;
}

// The lowest of a foot's points at frame f (the one the skate is measured on).
inline int lowestPoint(const Positions& positions, const std::vector<int>& points, std::size_t f,
                       const WeightRules& rules) {
    int lowest = points.front();
    for (int n : points)
        if (glm::dot(positions[f][static_cast<std::size_t>(n)], rules.up) <
            glm::dot(positions[f][static_cast<std::size_t>(lowest)], rules.up))
            lowest = n;
    return lowest;
}

// How fast the lowest point of a foot moves horizontally into frame f (f > 0), in legs per second.
inline double horizontalSpeed(const Positions& positions, const std::vector<int>& points,
                              std::size_t f, const WeightRules& rules) {
    const auto lowest = static_cast<std::size_t>(lowestPoint(positions, points, f, rules));
    const glm::dvec3 d = positions[f][lowest] - positions[f - 1][lowest];
    return glm::length(d - rules.up * glm::dot(d, rules.up)) / rules.frameTime / rules.leg;
}

// Whether a foot skates into frame f: its lowest point within contact height of the floor and
// moving faster than 0.5 leg/s horizontally.
inline bool skatesAt(const Positions& positions, const std::vector<int>& points, std::size_t f,
                     const WeightRules& rules) {
    const auto lowest = static_cast<std::size_t>(lowestPoint(positions, points, f, rules));
    return glm::dot(positions[f][lowest], rules.up) - rules.floor <
               rules.contactHeight * rules.leg &&
           horizontalSpeed(positions, points, f, rules) > 0.5;
}

// The fastest any foot point moves from one frame to the next, in legs per second.
inline double fastestFootPoint(const Positions& positions, const FootPoints& feet,
                               const WeightRules& rules) {
    double fastest = 0;
    for (std::size_t f = 1; f < positions.size(); ++f)
        for (const auto& points : feet.points)
            for (int n : points) {
                const auto i = static_cast<std::size_t>(n);
                fastest = std::max(fastest, glm::length(positions[f][i] - positions[f - 1][i]));
            }
    return fastest / rules.frameTime / rules.leg;
}

// The foot-skate ratio: frames x feet that skate (skatesAt), over all frames x feet.
inline double skateRatio(const Positions& positions, const FootPoints& feet,
                         const WeightRules& rules) {
    int skating = 0;
    for (std::size_t f = 1; f < positions.size(); ++f)
        for (const auto& points : feet.points)
            skating += skatesAt(positions, points, f, rules) ? 1 : 0;
    return static_cast<double>(skating) / (2.0 * static_cast<double>(positions.size()));
}

// The legs' segments (thigh, lower leg, foot of each leg) as (proximal, distal) node pairs.
inline std::vector<std::pair<int, int>> legSegments(const core::ResolvedMapping& mapping) {
    std::vector<std::pair<int, int>> out;
    for (const core::ResolvedMapping::Segment& s : mapping.segments)
        if (core::isLegGesture(s.column))
            out.emplace_back(s.proximal, s.distal);
    return out;
}

struct LegJump {
    double degrees = 0;
    std::size_t frame = 0;
    int proximal = -1; // the segment's proximal node
    int over = 0;      // how many frames x segments jump by more than the threshold asked
};

// The largest jump of a leg segment out and back in one frame: how far its direction is from
// halfway between the frames either side of it, where that is more than those two are apart. A
// smooth movement, however fast, passes near halfway (and a sudden turn that stays is not out
// and back); a leg that jumps for a single frame does not. Captures have at most a few degrees.
inline LegJump largestLegJump(const Positions& positions,
                              const std::vector<std::pair<int, int>>& segments,
                              double threshold = 1e300) {
    LegJump largest;
    for (const std::pair<int, int>& segment : segments) {
        const int from = segment.first, to = segment.second; // (a lambda cannot capture a binding)
        auto direction = [&](std::size_t f) {
            const glm::dvec3 d = positions[f][static_cast<std::size_t>(to)] -
                                 positions[f][static_cast<std::size_t>(from)];
            return glm::length(d) > 0 ? d / glm::length(d) : d;
        };
        for (std::size_t f = 1; f + 1 < positions.size(); ++f) {
            const glm::dvec3 before = direction(f - 1), after = direction(f + 1);
            if (glm::length(before + after) < 1e-9)
                continue;
            const double off = std::acos(
                std::clamp(glm::dot(direction(f), glm::normalize(before + after)), -1.0, 1.0));
            const double apart = std::acos(std::clamp(glm::dot(before, after), -1.0, 1.0));
            const double degrees = off * 180.0 / 3.14159265358979323846;
            if (off > apart && degrees > threshold)
                ++largest.over;
            if (off > apart && degrees > largest.degrees)
                largest = {degrees, f, from, largest.over};
        }
    }
    return largest;
}

} // namespace kg::test
