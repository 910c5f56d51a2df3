#include "kinematics/forwardkinematics.h"

#include "kinematics/localtransform.h"

#include <string>

namespace kg::core {
namespace {

Error invalid(const std::string& why) {
    return Error{.code = ErrorCode::Invalid, .message = "forward kinematics: " + why};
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

Status LocalToWorldJob::validate() const {
    if (!skeleton)
        return invalid("no skeleton");
    const std::size_t n = skeleton->size();
    if (localRotations.size() != n || localTranslations.size() != n || positions.size() != n ||
        rotations.size() != n)
        return invalid("every span must hold one entry per node (" + std::to_string(n) + ")");
    if (from < 0 || static_cast<std::size_t>(from) > n)
        return invalid("the first node " + std::to_string(from) + " is not a node");
    return Done{};
}

Status LocalToWorldJob::run() const {
    if (Status s = validate(); !s)
        return s;
    solve();
    return Done{};
}

void LocalToWorldJob::solve() const {
    const std::vector<SkeletonNode>& nodes = skeleton->nodes;
    for (std::size_t n = static_cast<std::size_t>(from); n < nodes.size(); ++n) {
        const int p = nodes[n].parent;
        if (p < 0) {
            rotations[n] = localRotations[n];
            positions[n] = localTranslations[n];
            continue;
        }
        const glm::dmat3& parent = rotations[static_cast<std::size_t>(p)];
        rotations[n] = parent * localRotations[n];
        positions[n] = positions[static_cast<std::size_t>(p)] + parent * localTranslations[n];
    }
}

void localTransforms(const Skeleton& skeleton, std::span<const double> channels,
                     std::span<glm::dmat3> rotations, std::span<glm::dvec3> translations) {
    const bool add = skeleton.positionRule == PositionRule::Add;
    for (std::size_t n = 0; n < skeleton.nodes.size(); ++n) {
        translations[n] = localTranslation(skeleton.nodes[n], add, channels.data());
        rotations[n] = localRotation(skeleton.nodes[n], channels.data());
    }
}

} // namespace kg::core
