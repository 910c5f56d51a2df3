#include "kinematics/forwardkinematics.h"

#include "kinematics/rotation.h"

#include <string>

namespace kg::core {
namespace {

Error invalid(const std::string& why) { return Error{ErrorCode::Invalid, "forward kinematics: " + why, {}, 0, 0}; }

// The node's translation from its parent: OFFSET, with position channels replacing or added.
glm::dvec3 localTranslation(const Skeleton& s, std::size_t node, const double* row) {
    glm::dvec3 t = s.offsets[node];
    const std::array<int, 3>& pc = s.positionChannel[node];
    const bool add = s.positionRule == PositionRule::Add;
    for (int axis = 0; axis < 3; ++axis) {
        int channel = pc[static_cast<size_t>(axis)];
        if (channel >= 0)
            t[axis] = add ? t[axis] + row[channel] : row[channel];
    }
    return t;
}

glm::dmat3 localRotation(const Skeleton& s, std::size_t node, const double* row) {
    glm::dmat3 r(1.0);
    for (std::uint8_t k = 0; k < s.rotationCount[node]; ++k)
        rotateLocal(r, s.rotationAxis[node][k], row[s.rotationChannel[node][k]]);
    return r;
}

} // namespace

Status ForwardKinematicsJob::validate() const {
    if (!skeleton)
        return invalid("no skeleton");
    if (channels.size() != skeleton->channelCount)
        return invalid("expected " + std::to_string(skeleton->channelCount) + " channel values, got " +
                       std::to_string(channels.size()));
    if (positions.size() != skeleton->size())
        return invalid("the positions output holds " + std::to_string(positions.size()) + " entries, the skeleton has " +
                       std::to_string(skeleton->size()) + " nodes");
    if (rotations.size() != skeleton->size())
        return invalid("the rotations output holds " + std::to_string(rotations.size()) + " entries, the skeleton has " +
                       std::to_string(skeleton->size()) + " nodes");
    return Done{};
}

Status ForwardKinematicsJob::run() const {
    if (Status s = validate(); !s)
        return s;
    const Skeleton& s = *skeleton;
    const double* row = channels.data();
    for (std::size_t i = 0; i < s.size(); ++i) {
        const glm::dvec3 t = localTranslation(s, i, row);
        const glm::dmat3 local = localRotation(s, i, row);
        const int p = s.parents[i];
        if (p < 0) {
            positions[i] = t;
            rotations[i] = local;
        } else {
            const glm::dmat3& parent = rotations[static_cast<size_t>(p)];
            positions[i] = positions[static_cast<size_t>(p)] + parent * t;
            rotations[i] = parent * local;
        }
    }
    return Done{};
}

} // namespace kg::core
