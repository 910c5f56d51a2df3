#pragma once
// Forward kinematics as a stateless job (ozz's LocalToModelJob): one frame of channel values in,
// the world position and rotation of every node out, in declaration order.

#include "bvh/skeleton.h"
#include "util/result.h"

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <span>

namespace kg::core {

struct ForwardKinematicsJob {
    const Skeleton* skeleton = nullptr;
    std::span<const double>
        channels; // one frame row: skeleton->channelCount values (degrees, file units)
    std::span<glm::dvec3> positions; // caller-owned, skeleton->size() entries; world positions
    std::span<glm::dmat3> rotations; // caller-owned, skeleton->size() entries; world rotations
                                     // (any earlier node may be a parent, so all are kept)

    // Names what is wrong with the inputs (ErrorCode::Invalid), or Done.
    Status validate() const;
    // Fills the outputs; allocates nothing. Calls validate() first and fails as it does.
    Status run() const;
};

} // namespace kg::core
