// The orbit camera: framing, orbit limits and zoom.

#include "testsupport.h"
#include "widgets/previewcamera.h"

#include <glm/geometric.hpp>

TEST_CASE("the camera frames a figure and keeps it in view while orbiting", "[camera]") {
    kg::widgets::PreviewCamera camera;
    camera.frame({-0.5f, 0.0f, -0.2f}, {0.5f, 1.8f, 0.2f});
    CHECK(camera.target().y == Approx(0.9f));
    const float framed = camera.distance();
    CHECK(framed > 1.8f);
    camera.orbit(0.0f, 10000.0f); // pitch is clamped below the pole
    const glm::mat4 view = camera.view();
    const glm::vec4 target = view * glm::vec4(camera.target(), 1.0f);
    CHECK(std::abs(target.x) < 1e-4f);
    CHECK(std::abs(target.y) < 1e-4f);
    CHECK(target.z == Approx(-framed).epsilon(1e-4));
    camera.zoom(1.0f);
    CHECK(camera.distance() == Approx(framed * 0.9f));
    camera.pan(100.0f, 0.0f, 500.0f);
    CHECK(camera.target().y == Approx(0.9f).margin(1e-3));
}
