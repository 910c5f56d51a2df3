#pragma once
// An orbit camera for the skeleton preview: yaw and pitch around a target, a distance, panning
// in the view plane. Angles in degrees, lengths in the clip's units. No Qt, no GL.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace kg::widgets {

class PreviewCamera {
public:
    // Frames a figure whose bounds are [low, high] (world, Y up), seen from the front-right.
    void frame(const glm::vec3& low, const glm::vec3& high);
    // Mouse drags in pixels of a view `height` pixels high.
    void orbit(float dxPixels, float dyPixels);
    void pan(float dxPixels, float dyPixels, float viewHeightPixels);
    // Wheel steps (120 per notch in Qt): positive zooms in.
    void zoom(float steps);
    // Moves the target (and the eye with it) by `delta` along the ground (its Y ignored): a
    // camera that follows a walking figure.
    void travel(const glm::vec3& delta) { m_target += glm::vec3(delta.x, 0.0f, delta.z); }

    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
    float distance() const { return m_distance; }
    glm::vec3 target() const { return m_target; }

private:
    glm::vec3 eye() const;

    glm::vec3 m_target{0.0f, 1.0f, 0.0f};
    float m_yaw = 30.0f;   // around the up axis, 0 = looking from +Z (the performer's front)
    float m_pitch = 12.0f; // above the horizon
    float m_distance = 4.0f;
    float m_fovDegrees = 40.0f;
};

} // namespace kg::widgets
