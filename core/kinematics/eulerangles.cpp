#include "kinematics/eulerangles.h"

#include "kinematics/rotation.h"

#include <cmath>

namespace kg::core {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

// Element (row, column) of a column-major glm matrix.
double at(const glm::dmat3& m, int row, int column) {
    return m[column][row];
}

// The copy of `angle` (plus or minus whole turns) nearest `reference`.
double nearestTurn(double angle, double reference) {
    return angle + 360.0 * std::round((reference - angle) / 360.0);
}

double distance(const Angles& a, const Angles& b) {
    double sum = 0;
    for (int i = 0; i < 3; ++i)
        sum += (a[static_cast<size_t>(i)] - b[static_cast<size_t>(i)]) *
               (a[static_cast<size_t>(i)] - b[static_cast<size_t>(i)]);
    return sum;
}

} // namespace

glm::dmat3 matrixFromEuler(const Axes& axes, const Angles& degrees) {
    glm::dmat3 m(1.0);
    for (int k = 0; k < 3; ++k)
        rotateLocal(m, axes[static_cast<size_t>(k)], degrees[static_cast<size_t>(k)]);
    return m;
}

Angles eulerFromMatrix(const glm::dmat3& r, const Axes& axes, const Angles& reference) {
    const int i = axes[0], j = axes[1], k = axes[2];
    const double sign = j == (i + 1) % 3 ? 1.0 : -1.0; // even or odd axis order
    const double s = std::fmax(-1.0, std::fmin(1.0, sign * at(r, i, k)));
    Angles a{};
    a[1] = std::asin(s) * kDegrees;
    if (std::fabs(s) < 1.0 - 1e-12) {
        a[0] = std::atan2(-sign * at(r, j, k), at(r, k, k)) * kDegrees;
        a[2] = std::atan2(-sign * at(r, i, j), at(r, i, i)) * kDegrees;
    } else {
        // Gimbal lock: only a0 + a2 (or a0 - a2) is defined; keep a2 at its reference and solve
        // R_a(a0) = r * (R_b(a1) R_c(a2))^T.
        a[2] = reference[2];
        const glm::dmat3 rest = matrixFromEuler({axes[1], axes[2], axes[2]}, {a[1], a[2], 0.0});
        const glm::dmat3 first = r * glm::transpose(rest);
        const int p = (i + 1) % 3, q = (i + 2) % 3;
        a[0] = std::atan2(at(first, q, p), at(first, p, p)) * kDegrees;
    }
    // The other solution: (a0 + 180, 180 - a1, a2 + 180); choose the nearer, turns adjusted.
    Angles other{a[0] + 180.0, 180.0 - a[1], a[2] + 180.0};
    for (Angles* candidate : {&a, &other})
        for (int n = 0; n < 3; ++n)
            (*candidate)[static_cast<size_t>(n)] = nearestTurn((*candidate)[static_cast<size_t>(n)],
                                                               reference[static_cast<size_t>(n)]);
    return distance(other, reference) < distance(a, reference) ? other : a;
}

} // namespace kg::core
