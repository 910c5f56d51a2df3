#pragma once
// A node's transform from its parent in one frame of channel values: the building block of the
// forward kinematics (forwardkinematics.cpp's fused pass and localTransforms()). Inline, so the
// pass that uses them compiles them in.

#include "bvh/skeleton.h"
#include "kinematics/rotation.h"

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace kg::core {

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

} // namespace kg::core
