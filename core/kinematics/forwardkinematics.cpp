#include "kinematics/forwardkinematics.h"

#include "kinematics/rotation.h"

#include <string>

namespace kg::core {
namespace {

Error invalid(const std::string& why) {
    return Error{.code = ErrorCode::Invalid, .message = "forward kinematics: " + why};
}

// The node's translation from its parent: OFFSET, with position channels replacing or added.
[[gnu::always_inline]] inline glm::dvec3 localTranslation(const SkeletonNode& node, bool add,
                                                          const double* row) {
    glm::dvec3 t = node.offset;
    if (!node.hasPosition)
        return t;
    for (int axis = 0; axis < 3; ++axis) {
        const int channel = node.positionChannel[static_cast<size_t>(axis)];
        if (channel >= 0)
            t[axis] = add ? t[axis] + row[channel] : row[channel];
    }
    return t;
}

// The three-rotation layouts, each with its axes fixed at compile time (nearly every joint of
// every file has one of them); other layouts go one axis at a time.
[[gnu::always_inline]] inline glm::dmat3 localRotation(const SkeletonNode& node,
                                                       const double* row) {
    const std::array<std::uint8_t, 3>& axis = node.rotationAxis;
    if (node.rotationCount == 3) {
        double sine[3], cosine[3];
        for (std::size_t k = 0; k < 3; ++k)
            sinCosDegrees(row[node.rotationChannel[k]], sine[k], cosine[k]);
        switch (axis[0] * 9 + axis[1] * 3 + axis[2]) {
        case 0 * 9 + 1 * 3 + 2:
            return threeAxisRotation<0, 1, 2>(sine, cosine);
        case 0 * 9 + 2 * 3 + 1:
            return threeAxisRotation<0, 2, 1>(sine, cosine);
        case 1 * 9 + 0 * 3 + 2:
            return threeAxisRotation<1, 0, 2>(sine, cosine);
        case 1 * 9 + 2 * 3 + 0:
            return threeAxisRotation<1, 2, 0>(sine, cosine);
        case 2 * 9 + 0 * 3 + 1:
            return threeAxisRotation<2, 0, 1>(sine, cosine);
        default:
            return threeAxisRotation<2, 1, 0>(sine, cosine);
        }
    }
    glm::dmat3 local(1.0);
    for (std::uint8_t k = 0; k < node.rotationCount; ++k)
        rotateLocal(local, axis[k], row[node.rotationChannel[k]]);
    return local;
}

// One pass over the nodes in declaration order. Built twice (baseline x86-64 and x86-64-v3
// with FMA and AVX2) and picked at load time: the polynomials of sinCosDegrees run much faster
// with fused multiply-add, and the program still runs on any x86-64. (So the last bit of a
// position may differ between machines with and without FMA.)
#if defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__) && !defined(KG_NO_TARGET_CLONES)
__attribute__((target_clones("default", "arch=x86-64-v3")))
#endif
void solvePass(const Skeleton& s, const double* row, glm::dvec3* positions, glm::dmat3* rotations) {
    const bool add = s.positionRule == PositionRule::Add;
    for (std::size_t i = 0; i < s.nodes.size(); ++i) {
        const SkeletonNode& node = s.nodes[i];
        const glm::dvec3 t = localTranslation(node, add, row);
        // The local rotation does not depend on the parent, so it is built first (the CPU
        // overlaps it with the parent's work), then joined to the parent in one product.
        const glm::dmat3 local = localRotation(node, row);
        if (node.parent < 0) {
            positions[i] = t;
            rotations[i] = local;
            continue;
        }
        const glm::dmat3& parent = rotations[static_cast<size_t>(node.parent)];
        positions[i] = positions[static_cast<size_t>(node.parent)] + parent * t;
        rotations[i] = node.rotationCount == 0 ? parent : parent * local;
    }
}

} // namespace

Status ForwardKinematicsJob::validate() const {
    if (!skeleton)
        return invalid("no skeleton");
    if (channels.size() != skeleton->channelCount)
        return invalid("expected " + std::to_string(skeleton->channelCount) +
                       " channel values, got " + std::to_string(channels.size()));
    if (positions.size() != skeleton->size())
        return invalid("the positions output holds " + std::to_string(positions.size()) +
                       " entries, the skeleton has " + std::to_string(skeleton->size()) + " nodes");
    if (rotations.size() != skeleton->size())
        return invalid("the rotations output holds " + std::to_string(rotations.size()) +
                       " entries, the skeleton has " + std::to_string(skeleton->size()) + " nodes");
    return Done{};
}

Status ForwardKinematicsJob::run() const {
    if (Status s = validate(); !s)
        return s;
    solvePass(*skeleton, channels.data(), positions.data(), rotations.data());
    return Done{};
}

} // namespace kg::core
