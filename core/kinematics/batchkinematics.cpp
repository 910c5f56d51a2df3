#include "kinematics/batchkinematics.h"

#include "kinematics/rotation.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

// The vectors below never cross a library boundary: the compilers' note that passing them by
// value would change the ABI without AVX does not apply.
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wpsabi"
#elif defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace kg::core {
namespace {

// Four doubles in one register (gcc and clang vector extensions; AVX2 in the x86-64-v3 clone,
// two SSE2 halves otherwise).
// aligned(8): the workspace is a std::vector<double>, so loads and stores must not assume 32.
using Vec4 = double __attribute__((vector_size(32), aligned(8)));
using Int4 = std::int64_t __attribute__((vector_size(32)));

[[gnu::always_inline]] inline Vec4 broadcast(double v) {
    return Vec4{v, v, v, v};
}

// sinCosDegrees on four lanes (see rotation.h); lanes with |x| >= 1e9 are redone one by one.
[[gnu::always_inline]] inline void sinCos4(Vec4 degrees, Vec4& sine, Vec4& cosine) {
    const Vec4 shift = broadcast(6755399441055744.0);
    const Vec4 shifted = degrees * (1.0 / 90.0) + shift;
    const Vec4 quarters = shifted - shift;
    Int4 q;
    std::memcpy(&q, &shifted, sizeof q); // the low mantissa bits hold the integer
    const Vec4 x = (degrees - quarters * 90.0) * kDegreesToRadians;
    Vec4 s, c;
    sinCosPolynomials(x, s, c);
    const Int4 swap = (q & 1) != 0;
    const Vec4 sv = swap ? c : s;
    const Vec4 cv = swap ? s : c;
    sine = ((q & 2) != 0) ? -sv : sv;
    cosine = (((q + 1) & 2) != 0) ? -cv : cv;
    for (int lane = 0; lane < 4; ++lane)
        if (!(std::fabs(degrees[lane]) < 1e9)) {
            double ls = 0, lc = 0;
            sinCosDegrees(degrees[lane], ls, lc);
            sine[lane] = ls;
            cosine[lane] = lc;
        }
}

struct Mat4 {
    Vec4 m[3][3]; // m[column][row], as glm
};

// Columns I and J of m turned by the angle whose sine and cosine are given.
template <int I, int J> [[gnu::always_inline]] inline void mix(Mat4& m, Vec4 s, Vec4 c) {
    for (int r = 0; r < 3; ++r) {
        const Vec4 a = m.m[I][r], b = m.m[J][r];
        m.m[I][r] = a * c + b * s;
        m.m[J][r] = b * c - a * s;
    }
}

[[gnu::always_inline]] inline void rotate(Mat4& m, std::uint8_t axis, Vec4 s, Vec4 c) {
    switch (axis) {
    case 0:
        mix<1, 2>(m, s, c);
        break;
    case 1:
        mix<2, 0>(m, s, c);
        break;
    default:
        mix<0, 1>(m, s, c);
        break;
    }
}

[[gnu::always_inline]] inline Vec4 gather(std::span<const double* const> rows, int channel) {
    Vec4 v;
    for (int lane = 0; lane < 4; ++lane)
        v[lane] = rows[static_cast<std::size_t>(lane) < rows.size() ? static_cast<std::size_t>(lane)
                                                                    : rows.size() - 1][channel];
    return v;
}

#if defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__) && !defined(KG_NO_TARGET_CLONES)
__attribute__((target_clones("default", "arch=x86-64-v3")))
#endif
void solveFour(const Skeleton& s, const std::vector<int>& order, const std::vector<bool>& rotationUsed,
               std::span<const double* const> rows, double* positionsOut, double* rotationsOut) {
    auto* positions = reinterpret_cast<Vec4*>(positionsOut);
    auto* rotations = reinterpret_cast<Mat4*>(rotationsOut);
    const bool add = s.positionRule == PositionRule::Add;
    for (int i : order) {
        const SkeletonNode& node = s.nodes[static_cast<std::size_t>(i)];
        Vec4 t[3] = {broadcast(node.offset.x), broadcast(node.offset.y), broadcast(node.offset.z)};
        if (node.hasPosition)
            for (int axis = 0; axis < 3; ++axis)
                if (const int ch = node.positionChannel[static_cast<std::size_t>(axis)]; ch >= 0)
                    t[axis] = add ? t[axis] + gather(rows, ch) : gather(rows, ch);
        Vec4* p = positions + 3 * i;
        if (node.parent < 0) {
            p[0] = t[0], p[1] = t[1], p[2] = t[2];
        } else {
            const Mat4& w = rotations[node.parent];
            const Vec4* pp = positions + 3 * node.parent;
            for (int r = 0; r < 3; ++r)
                p[r] = pp[r] + w.m[0][r] * t[0] + w.m[1][r] * t[1] + w.m[2][r] * t[2];
        }
        if (!rotationUsed[static_cast<std::size_t>(i)])
            continue;
        Mat4 local{};
        for (int d = 0; d < 3; ++d)
            local.m[d][d] = broadcast(1.0);
        for (std::uint8_t k = 0; k < node.rotationCount; ++k) {
            Vec4 sine, cosine;
            sinCos4(gather(rows, node.rotationChannel[k]), sine, cosine);
            rotate(local, node.rotationAxis[k], sine, cosine);
        }
        Mat4& world = rotations[i];
        if (node.parent < 0) {
            world = local;
            continue;
        }
        const Mat4& parent = rotations[node.parent];
        if (node.rotationCount == 0) {
            world = parent;
            continue;
        }
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                world.m[c][r] = parent.m[0][r] * local.m[c][0] + parent.m[1][r] * local.m[c][1] +
                                parent.m[2][r] * local.m[c][2];
    }
}

} // namespace

BatchForwardKinematics::BatchForwardKinematics(const Skeleton& skeleton,
                                               std::span<const int> wanted)
    : m_skeleton(skeleton), m_rotationUsed(skeleton.size(), false),
      m_positions(skeleton.size() * 3 * kLanes, 0.0),
      m_rotations(skeleton.size() * 9 * kLanes, 0.0) {
    std::vector<bool> needed(skeleton.size(), wanted.empty());
    for (int node : wanted)
        for (int n = node; n >= 0 && !needed[static_cast<std::size_t>(n)];
             n = skeleton.nodes[static_cast<std::size_t>(n)].parent)
            needed[static_cast<std::size_t>(n)] = true;
    for (std::size_t i = 0; i < skeleton.size(); ++i) {
        if (!needed[i])
            continue;
        m_order.push_back(static_cast<int>(i));
        if (const int parent = skeleton.nodes[i].parent; parent >= 0)
            m_rotationUsed[static_cast<std::size_t>(parent)] = true;
    }
}

void BatchForwardKinematics::run(std::span<const double* const> rows) {
    if (rows.empty())
        return;
    solveFour(m_skeleton, m_order, m_rotationUsed,
              rows.first(std::min<std::size_t>(rows.size(), kLanes)), m_positions.data(),
              m_rotations.data());
}

} // namespace kg::core
