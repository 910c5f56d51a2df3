#pragma once
// Ground truth for the weight (docs/supports.md section 2): a random choreography of stands,
// steps (travelling and in place, at the three levels), hops, leaps and jumps, and turns on one
// foot, on both and in the air, written down as the support symbols a notator writes for it, and
// performed on a generated skeleton with its feet planted (two-bone legs, the toes on the floor).

#include "motiongenerator.h"

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace kg::test {

struct KnownSupport {
    core::ColumnKey column;
    std::int64_t start = 0, duration = 0; // ticks
    core::SymbolValue value;
};

// Where a foot is on one frame, in the generator's Y-up model frame (centimetres).
struct FootPose {
    glm::dvec3 toe{0.0}; // the toe joint (the ball of the foot); y is its height over the floor
    double yaw = 0;      // degrees left of the room's front the foot points
    double raise = 0;    // degrees the heel is raised about the toe joint (30 for `high`)
    double bend = 10;    // the knee's bend it stands with, in degrees (60 for `low`)
    bool down = true;
};

struct WeightPose {
    glm::dvec3 pelvis{0.0}; // horizontal position (y unused: the legs decide the height)
    double yaw = 0;         // degrees left of the room's front
    FootPose feet[2];       // left, right
};

struct KnownWeight {
    std::vector<KnownSupport> supports; // in the order written
    std::vector<WeightPose> poses;      // one per frame
};

// A random choreography of `spec.frames` frames (a whole number of beats) from `spec.seed`.
KnownWeight randomWeight(const GeneratorSpec& spec, const core::NotationSettings& settings);

// Its motion on a skeleton of `spec.family`, every joint with `spec.order`.
core::Clip performWeight(const GeneratorSpec& spec, const KnownWeight& known);

} // namespace kg::test
