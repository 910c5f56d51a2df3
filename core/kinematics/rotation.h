#pragma once
// Rotation channels to matrices: angles in degrees, applied in the file's order about the
// joint's local axes, so "Zrotation Xrotation Yrotation" gives R = Rz * Rx * Ry.

#include <cmath>
#include <cstdint>
#include <glm/mat3x3.hpp>

namespace kg::core {

inline constexpr double kDegreesToRadians = 3.14159265358979323846 / 180.0;

// sin(x) and cos(x) for |x| <= pi/4 radians: Cephes' polynomials, in Estrin's scheme (three
// short independent chains instead of one long Horner chain). T: double, or a vector of doubles.
template <class T> inline void sinCosPolynomials(const T& x, T& sine, T& cosine) {
    const T z = x * x;
    const T z2 = z * z;
    const T z4 = z2 * z2;
    const T sinPoly = (-1.66666666666666307295E-1 + z * 8.33333333332211858878E-3) +
                      z2 * (-1.98412698295895385996E-4 + z * 2.75573136213857245213E-6) +
                      z4 * (-2.50507477628578072866E-8 + z * 1.58962301576546568060E-10);
    const T cosPoly = (4.16666666666665929218E-2 + z * -1.38888888888730564116E-3) +
                      z2 * (2.48015872888517045348E-5 + z * -2.75573141792967388112E-7) +
                      z4 * (2.08757008419747316778E-9 + z * -1.13585365213876817300E-11);
    sine = x + x * z * sinPoly;
    cosine = 1.0 - 0.5 * z + z2 * cosPoly;
}

// sin and cos of an angle in degrees, within 2 ulp of the exact values. Why not std::sin and
// std::cos: glibc's sincos took half of the forward-kinematics time, and an angle in degrees
// reduces exactly to a quarter turn, leaving two short polynomials (Cephes' coefficients for
// |x| <= pi/4). Tested against std::sin/std::cos in test_rotation.cpp.
inline void sinCosDegrees(double degrees, double& sine, double& cosine) {
    if (!(std::fabs(degrees) < 1e9)) // keep the quarter-turn count exact (fmod is exact)
        degrees = std::fmod(degrees, 360.0);
    constexpr double kRoundShift = 6755399441055744.0; // 1.5 * 2^52: adding it rounds to an integer
    const double quarters = (degrees * (1.0 / 90.0) + kRoundShift) - kRoundShift;
    const double x = (degrees - quarters * 90.0) * kDegreesToRadians; // |x| <= pi/4
    double s = 0.0, c = 0.0;
    sinCosPolynomials(x, s, c);
    // q quarter turns plus x: sin = (s, c, -s, -c)[q mod 4], cos = (c, -s, -c, s)[q mod 4],
    // written as selects that compile without branches (the quadrant is unpredictable).
    const long long q = static_cast<long long>(quarters);
    const double sv = (q & 1) ? c : s;
    const double cv = (q & 1) ? s : c;
    sine = (q & 2) ? -sv : sv;
    cosine = ((q + 1) & 2) ? -cv : cv;
}

// The two columns a rotation about Axis mixes: X mixes Y and Z, Y mixes Z and X, Z mixes X and Y.
template <int Axis> inline constexpr int kFirstMixed = (Axis + 1) % 3;
template <int Axis> inline constexpr int kSecondMixed = (Axis + 2) % 3;

// Columns i and j of m turned by the angle whose sine and cosine are given.
template <int I, int J> inline void mixColumns(glm::dmat3& m, double s, double c) {
    const glm::dvec3 a = m[I];
    const glm::dvec3 b = m[J];
    m[I] = a * c + b * s;
    m[J] = b * c - a * s;
}

// m = m * R_axis(degrees): a rotation about X mixes columns Y and Z, and so on. The switch keeps
// column indices constant so the matrix can stay in registers.
inline void rotateLocal(glm::dmat3& m, std::uint8_t axis, double degrees) {
    double s = 0.0;
    double c = 1.0;
    sinCosDegrees(degrees, s, c);
    switch (axis) {
    case 0:
        mixColumns<kFirstMixed<0>, kSecondMixed<0>>(m, s, c);
        break;
    case 1:
        mixColumns<kFirstMixed<1>, kSecondMixed<1>>(m, s, c);
        break;
    default:
        mixColumns<kFirstMixed<2>, kSecondMixed<2>>(m, s, c);
        break;
    }
}

// Rx * Ry * Rz style product of three axis rotations with the axes known at compile time, from
// each angle's sine and cosine: the first factor is written directly, the others mix columns.
template <int A, int B, int C>
inline glm::dmat3 threeAxisRotation(const double (&s)[3], const double (&c)[3]) {
    glm::dmat3 m(1.0);
    constexpr int i = kFirstMixed<A>;
    constexpr int j = kSecondMixed<A>;
    m[i][i] = c[0];
    m[i][j] = s[0];
    m[j][i] = -s[0];
    m[j][j] = c[0];
    mixColumns<kFirstMixed<B>, kSecondMixed<B>>(m, s[1], c[1]);
    mixColumns<kFirstMixed<C>, kSecondMixed<C>>(m, s[2], c[2]);
    return m;
}

} // namespace kg::core
