#pragma once
// The frame directions are measured in (docs/rules.md section 4): left, up and forward of the
// performer. In the room frame, up is gravity's and forward the quantised facing of the hips;
// in the torso frame (NotationSettings::directionFrame), forward is the normal of the plane
// through the two shoulders and the spine's middle, and up runs from the spine's middle to
// between the shoulders, so the frame tilts and turns with the torso. The torso column itself
// is always measured in the room frame (in its own frame it would always point up).

#include "mapping/resolvedmapping.h"
#include "notate/sectors.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

namespace kg::core {

struct PerformerBasis {
    glm::dvec3 left, up, forward;
    glm::dvec3 toWorld(const glm::dvec3& p) const { return p.x * left + p.y * up + p.z * forward; }
    glm::dvec3 toPerformer(const glm::dvec3& w) const {
        return {glm::dot(w, left), glm::dot(w, up), glm::dot(w, forward)};
    }
};

// The room frame for facing k (k * 45 degrees to the left of the room's front).
PerformerBasis facingBasis(const RoomAxes& room, int k);

// The joints the torso frame is built from: the proximal joints of the two upper arms, and the
// middle joint of the spine chain from the torso column's proximal joint to its distal one.
struct TorsoJoints {
    int leftShoulder = -1, rightShoulder = -1, spineMiddle = -1;
};
// Nullopt when the upper arms or the torso are not mapped. `parents` are the nodes' parents.
std::optional<TorsoJoints> torsoJoints(const ResolvedMapping& mapping,
                                       const std::vector<int>& parents);

// The torso frame from the three joints' positions; `fallback` where they are in a line.
PerformerBasis torsoBasis(const glm::dvec3& leftShoulder, const glm::dvec3& rightShoulder,
                          const glm::dvec3& spineMiddle, const PerformerBasis& fallback);

} // namespace kg::core
