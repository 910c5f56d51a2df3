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

// The local transforms of one frame: each node's rotation and translation (OFFSET, or its
// position channels) from its parent. `channels`: one frame row; the outputs hold one entry
// per node (caller-owned).
void localTransforms(const Skeleton& skeleton, std::span<const double> channels,
                     std::span<glm::dmat3> rotations, std::span<glm::dvec3> translations);

// Local transforms to world ones (ozz's LocalToModelJob), from node `from` on: the nodes before
// it are taken as they stand in the outputs, so after changing one joint's local rotation the
// world transforms are brought up to date from that joint alone (declaration order puts every
// descendant after it).
struct LocalToWorldJob {
    const Skeleton* skeleton = nullptr;
    std::span<const glm::dmat3> localRotations;
    std::span<const glm::dvec3> localTranslations;
    int from = 0;                    // the first node solved
    std::span<glm::dvec3> positions; // caller-owned, one per node; world positions
    std::span<glm::dmat3> rotations; // caller-owned, one per node; world rotations

    // Names what is wrong with the inputs (ErrorCode::Invalid), or Done.
    Status validate() const;
    // Fills the outputs of nodes from `from` on; allocates nothing. Fails as validate() does.
    Status run() const;
    // run() without validate(), for a caller that validated this job once and calls it in a
    // loop (the synthesizer, many times a frame); the same result.
    void solve() const;
};

} // namespace kg::core
