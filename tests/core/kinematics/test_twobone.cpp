// Two-bone inverse kinematics (core/kinematics/twobone): the knee that puts the ankle on target.

#include "testsupport.h"

#include "kinematics/twobone.h"

#include <glm/geometric.hpp>
#include <random>

using namespace kg::core;

TEST_CASE("the knee puts the ankle on any target within reach, bent toward the pole",
          "[kinematics]") {
    std::mt19937 random(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int trial = 0; trial < 1000; ++trial) {
        const glm::dvec3 hip(unit(random), 1.0 + unit(random), unit(random));
        const double thigh = 0.45 + 0.1 * unit(random), shin = 0.45 + 0.1 * unit(random);
        glm::dvec3 direction(unit(random), unit(random), unit(random));
        if (glm::length(direction) < 1e-3)
            continue;
        direction = glm::normalize(direction);
        const double reach =
            std::abs(thigh - shin) + 0.01 +
            (thigh + shin - std::abs(thigh - shin) - 0.02) * (0.5 + 0.5 * unit(random));
        const glm::dvec3 target = hip + direction * reach;
        const glm::dvec3 pole(unit(random), unit(random), unit(random));
        const glm::dvec3 knee = kneeFor(hip, thigh, shin, target, pole);
        INFO("trial " << trial);
        CHECK(std::abs(glm::length(knee - hip) - thigh) < 1e-9);
        CHECK(std::abs(glm::length(target - knee) - shin) < 1e-9);
        // The knee lies on the pole's side of the hip-to-target line.
        const glm::dvec3 across = pole - direction * glm::dot(pole, direction);
        if (glm::length(across) > 1e-3)
            CHECK(glm::dot(knee - hip, across) > -1e-9);
    }
}

TEST_CASE("out of reach the leg points straight at the target", "[kinematics]") {
    const glm::dvec3 hip(0, 1, 0), target(0, 1, 3);
    const glm::dvec3 knee = kneeFor(hip, 0.5, 0.4, target, {0, 0, 1});
    CHECK(glm::length(knee - glm::dvec3(0, 1, 0.5)) < 1e-12);
}
