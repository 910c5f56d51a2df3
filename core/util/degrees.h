#pragma once
// Angles in degrees on the circle.

#include <cmath>

namespace kg::core {

// Degrees from `a` to `b` the short way round, in (-180, 180] (counter-clockwise positive where
// the angles are).
inline double degreesFromTo(double a, double b) {
    double d = std::fmod(b - a, 360.0);
    if (d > 180.0)
        d -= 360.0;
    if (d <= -180.0)
        d += 360.0;
    return d;
}

} // namespace kg::core
