#pragma once
// The compiled form of a clip's hierarchy (ozz's RawSkeleton -> Skeleton): flat arrays in
// declaration order with parent indices, so forward kinematics is one pass with no lookups.

#include "bvh/clip.h"
#include "util/result.h"

#include <array>
#include <cstdint>
#include <vector>

namespace kg::core {

struct Skeleton {
    std::vector<int> parents;        // -1 for roots; always lower than the node's own index
    std::vector<glm::dvec3> offsets; // the OFFSET of every node
    std::vector<std::array<int, 3>> positionChannel; // channel index in a frame row per axis, or -1
    std::vector<std::uint8_t> hasPosition;           // 1 where any position channel exists
    std::vector<std::uint8_t> rotationCount;         // 0 to 3 rotation channels
    std::vector<std::array<std::uint8_t, 3>> rotationAxis; // 0 X, 1 Y, 2 Z, in the file's order
    std::vector<std::array<int, 3>> rotationChannel;       // channel index per rotation
    std::vector<bool> endSite;
    PositionRule positionRule = PositionRule::Replace;
    std::size_t channelCount = 0; // values in one frame row

    std::size_t size() const { return parents.size(); }
};

// Compiles the clip's nodes under the clip's position rule. Fails (ErrorCode::Structure) when a
// parent index does not precede its child or a channel layout is impossible.
Result<Skeleton> compileSkeleton(const Clip& clip);

} // namespace kg::core
