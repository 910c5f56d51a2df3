#pragma once
// Two-bone inverse kinematics for a leg (docs/synthesis.md "Planted feet"): where the knee goes so
// that the ankle reaches a target, the thigh and the lower leg keeping their lengths.

#include <glm/vec3.hpp>

namespace kg::core {

// The knee's position for the ankle at `target`: in the plane through the hip, the target and
// the direction `pole` (the knee bends toward it). Out of reach, the leg points straight at the
// target; too near (closer than the two lengths' difference), as folded as it goes.
glm::dvec3 kneeFor(const glm::dvec3& hip, double thigh, double shin, const glm::dvec3& target,
                   const glm::dvec3& pole);

} // namespace kg::core
