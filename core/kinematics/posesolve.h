#pragma once
// Turning a segment toward a direction: the smallest rotation between two directions.

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace kg::core {

// The rotation of least angle taking the direction of `from` to that of `to` (Eigen's
// Quaternion::FromTwoVectors; a half turn about a perpendicular axis when they are opposite).
glm::dmat3 rotationBetween(const glm::dvec3& from, const glm::dvec3& to);

// The rotation about the same axis as `r` by `fraction` of its angle (0: none, 1: all of it).
glm::dmat3 partOf(const glm::dmat3& r, double fraction);

} // namespace kg::core
