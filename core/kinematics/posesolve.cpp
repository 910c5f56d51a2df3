#include "kinematics/posesolve.h"

#include <Eigen/Geometry>

namespace kg::core {

glm::dmat3 rotationBetween(const glm::dvec3& from, const glm::dvec3& to) {
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(
        Eigen::Vector3d(from.x, from.y, from.z), Eigen::Vector3d(to.x, to.y, to.z));
    const Eigen::Matrix3d m = q.toRotationMatrix();
    glm::dmat3 out;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            out[c][r] = m(r, c);
    return out;
}

} // namespace kg::core
