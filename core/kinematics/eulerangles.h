#pragma once
// Back from a rotation matrix to a joint's rotation channels: the Euler angles, in degrees, for
// the joint's own order (R = R_a * R_b * R_c for channels "a b c"). Of the two solutions and
// their 360-degree copies, the one nearest a reference (the previous frame, or the source's own
// values) is returned, so channel curves stay continuous.

#include <array>
#include <cstdint>
#include <glm/mat3x3.hpp>

namespace kg::core {

using Axes = std::array<std::uint8_t, 3>; // 0 X, 1 Y, 2 Z; all three different
using Angles = std::array<double, 3>;     // degrees, in the order of Axes

// R_a(a0) * R_b(a1) * R_c(a2).
glm::dmat3 matrixFromEuler(const Axes& axes, const Angles& degrees);
// Angles with matrixFromEuler(axes, result) == r (to rounding), nearest `reference`.
Angles eulerFromMatrix(const glm::dmat3& r, const Axes& axes, const Angles& reference);

} // namespace kg::core
