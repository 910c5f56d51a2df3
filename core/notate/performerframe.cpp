#include "notate/performerframe.h"

#include "kinematics/rotation.h"

#include <cmath>

namespace kg::core {

PerformerBasis facingBasis(const RoomAxes& room, int k) {
    const double a = k * 45.0 * kDegreesToRadians;
    const glm::dvec3 forward = std::cos(a) * room.front + std::sin(a) * room.left;
    return {glm::cross(room.up, forward), room.up, forward};
}

std::optional<TorsoJoints> torsoJoints(const ResolvedMapping& mapping,
                                       const std::vector<int>& parents) {
    TorsoJoints out;
    int torsoTop = -1, torsoBottom = -1;
    for (const ResolvedMapping::Segment& s : mapping.segments) {
        if (s.column == ColumnKey{Side::Left, BodyPart::UpperArm})
            out.leftShoulder = s.proximal;
        else if (s.column == ColumnKey{Side::Right, BodyPart::UpperArm})
            out.rightShoulder = s.proximal;
        else if (s.column == ColumnKey{Side::Centre, BodyPart::Torso}) {
            torsoBottom = s.proximal;
            torsoTop = s.distal;
        }
    }
    if (out.leftShoulder < 0 || out.rightShoulder < 0 || torsoTop < 0)
        return std::nullopt;
    std::vector<int> chain; // from the top down, without its ends
    for (int n = parents[static_cast<size_t>(torsoTop)]; n >= 0 && n != torsoBottom;
         n = parents[static_cast<size_t>(n)])
        chain.push_back(n);
    out.spineMiddle = chain.empty() ? torsoBottom : chain[chain.size() / 2];
    return out;
}

PerformerBasis torsoBasis(const glm::dvec3& leftShoulder, const glm::dvec3& rightShoulder,
                          const glm::dvec3& spineMiddle, const PerformerBasis& fallback) {
    const glm::dvec3 across = leftShoulder - rightShoulder;
    const glm::dvec3 rise = 0.5 * (leftShoulder + rightShoulder) - spineMiddle;
    const glm::dvec3 normal = glm::cross(across, rise);
    if (glm::length(across) < 1e-12 || glm::length(normal) < 1e-12 * glm::length(across))
        return fallback;
    const glm::dvec3 forward = glm::normalize(normal);
    const glm::dvec3 left = glm::normalize(across);
    return {left, glm::cross(forward, left), forward};
}

} // namespace kg::core
