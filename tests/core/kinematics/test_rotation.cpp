// sinCosDegrees against the C library, over the whole range of angles mocap files hold.

#include "testsupport.h"

#include "kinematics/rotation.h"

#include <random>

TEST_CASE("sine and cosine in degrees agree with std::sin and std::cos", "[kinematics]") {
    std::mt19937_64 random(42);
    std::uniform_real_distribution<double> small(-720.0, 720.0);
    std::uniform_real_distribution<double> large(-1e12, 1e12);
    double worst = 0.0;
    auto check = [&](double degrees) {
        double s = 0, c = 0;
        kg::core::sinCosDegrees(degrees, s, c);
        const double r = std::fmod(degrees, 360.0) * kg::core::kDegreesToRadians;
        worst = std::max({worst, std::abs(s - std::sin(r)), std::abs(c - std::cos(r))});
    };
    for (int i = 0; i < 200000; ++i)
        check(small(random));
    for (int i = 0; i < 1000; ++i)
        check(large(random));
    for (double exact : {0.0, 45.0, 90.0, -90.0, 180.0, 270.0, 360.0, -135.0, 1e300, -1e300})
        check(exact);
    CHECK(worst < 1e-15);
    double s = 0, c = 0;
    kg::core::sinCosDegrees(90.0, s, c);
    CHECK(s == 1.0);
    CHECK(c == 0.0);
    kg::core::sinCosDegrees(-180.0, s, c);
    CHECK(c == -1.0);
}
