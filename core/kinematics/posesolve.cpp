#include "kinematics/posesolve.h"

#include <Eigen/Geometry>

namespace kg::core {
namespace {

glm::dmat3 fromEigen(const Eigen::Matrix3d& m) {
    glm::dmat3 out;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            out[c][r] = m(r, c);
    return out;
}

Eigen::Matrix3d toEigen(const glm::dmat3& m) {
    Eigen::Matrix3d out;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            out(r, c) = m[c][r];
    return out;
}

} // namespace

glm::dmat3 rotationBetween(const glm::dvec3& from, const glm::dvec3& to) {
    return fromEigen(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d(from.x, from.y, from.z),
                                                        Eigen::Vector3d(to.x, to.y, to.z))
                         .toRotationMatrix());
}

glm::dmat3 partOf(const glm::dmat3& r, double fraction) {
    Eigen::AngleAxisd turn(toEigen(r));
    turn.angle() *= fraction;
    return fromEigen(turn.toRotationMatrix());
}

} // namespace kg::core
