#pragma once
// Rotation channels to matrices: angles in degrees, applied in the file's order about the
// joint's local axes, so "Zrotation Xrotation Yrotation" gives R = Rz * Rx * Ry.

#include <cmath>
#include <cstdint>
#include <glm/mat3x3.hpp>

namespace kg::core {

inline constexpr double kDegreesToRadians = 3.14159265358979323846 / 180.0;

// m = m * R_axis(degrees), touching only the two columns the rotation mixes.
inline void rotateLocal(glm::dmat3& m, std::uint8_t axis, double degrees) {
    const double radians = degrees * kDegreesToRadians;
    const double c = std::cos(radians);
    const double s = std::sin(radians);
    const int i = (axis + 1) % 3; // the two columns mixed by a rotation about `axis`
    const int j = (axis + 2) % 3;
    const glm::dvec3 a = m[i];
    const glm::dvec3 b = m[j];
    m[i] = a * c + b * s;
    m[j] = b * c - a * s;
}

} // namespace kg::core
