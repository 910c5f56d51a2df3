#include "kinematics/twobone.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace kg::core {

glm::dvec3 kneeFor(const glm::dvec3& hip, double thigh, double shin, const glm::dvec3& target,
                   const glm::dvec3& pole) {
    glm::dvec3 toTarget = target - hip;
    const double distance = glm::length(toTarget);
    if (distance < 1e-12 || thigh <= 0.0)
        return hip + glm::normalize(pole) * thigh;
    const glm::dvec3 along = toTarget / distance;
    // The pole's part across the hip-to-target line; any perpendicular where the two are parallel.
    glm::dvec3 across = pole - along * glm::dot(pole, along);
    if (glm::length(across) < 1e-9 * std::max(1.0, glm::length(pole)))
        across = std::abs(along.x) < 0.9 ? glm::cross(along, glm::dvec3(1, 0, 0))
                                         : glm::cross(along, glm::dvec3(0, 1, 0));
    across = glm::normalize(across);
    // The law of cosines gives the angle at the hip between the thigh and the target line.
    const double d = std::clamp(distance, std::abs(thigh - shin), thigh + shin);
    const double cosine =
        std::clamp((thigh * thigh + d * d - shin * shin) / (2.0 * thigh * d), -1.0, 1.0);
    const double sine = std::sqrt(std::max(0.0, 1.0 - cosine * cosine));
    return hip + thigh * (cosine * along + sine * across);
}

} // namespace kg::core
