#pragma once
// The compiled form of a clip's hierarchy (ozz's RawSkeleton -> Skeleton): flat arrays in
// declaration order with parent indices, so forward kinematics is one pass with no lookups.

#include "bvh/clip.h"
#include "util/result.h"

#include <array>
#include <cstdint>
#include <vector>

namespace kg::core {

// One node's part of the pass, in one record so forward kinematics reads a single stream.
struct SkeletonNode {
    glm::dvec3 offset{0.0}; // the OFFSET
    int parent = -1;        // -1 for roots; always lower than the node's index
    std::array<int, 3> positionChannel{-1, -1, -1}; // channel index in a frame row per axis, or -1
    std::array<int, 3> rotationChannel{-1, -1, -1}; // channel index of each rotation, file order
    std::array<std::uint8_t, 3> rotationAxis{0, 0, 0}; // 0 X, 1 Y, 2 Z, in the file's order
    std::uint8_t rotationCount = 0;                    // 0 to 3
    bool hasPosition = false;                          // any position channel
    bool endSite = false;
};

struct Skeleton {
    std::vector<SkeletonNode> nodes; // declaration order
    std::vector<int> parents;        // nodes[i].parent, as its own array for drawing
    PositionRule positionRule = PositionRule::Replace;
    std::size_t channelCount = 0; // values in one frame row

    std::size_t size() const { return nodes.size(); }
};

// Compiles the clip's nodes under the clip's position rule. Fails (ErrorCode::Structure) when a
// parent index does not precede its child or a channel layout is impossible.
Result<Skeleton> compileSkeleton(const Clip& clip);

} // namespace kg::core
