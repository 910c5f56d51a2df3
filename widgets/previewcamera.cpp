#include "widgets/previewcamera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace kg::widgets {

void PreviewCamera::frame(const glm::vec3& low, const glm::vec3& high) {
    m_target = (low + high) * 0.5f;
    const float size = std::max({high.x - low.x, high.y - low.y, high.z - low.z, 1e-3f});
    m_distance = size / (2.0f * std::tan(glm::radians(m_fovDegrees) * 0.5f)) * 1.6f;
}

void PreviewCamera::orbit(float dxPixels, float dyPixels) {
    m_yaw -= dxPixels * 0.4f;
    m_pitch = std::clamp(m_pitch + dyPixels * 0.4f, -89.0f, 89.0f);
}

void PreviewCamera::pan(float dxPixels, float dyPixels, float viewHeightPixels) {
    const glm::mat4 v = view();
    const glm::vec3 right(v[0][0], v[1][0], v[2][0]);
    const glm::vec3 up(v[0][1], v[1][1], v[2][1]);
    const float unitsPerPixel = 2.0f * m_distance * std::tan(glm::radians(m_fovDegrees) * 0.5f) /
                                std::max(viewHeightPixels, 1.0f);
    m_target += (-dxPixels * right + dyPixels * up) * unitsPerPixel;
}

void PreviewCamera::zoom(float steps) {
    m_distance = std::clamp(m_distance * std::pow(0.9f, steps), 1e-3f, 1e7f);
}

glm::vec3 PreviewCamera::eye() const {
    const float yaw = glm::radians(m_yaw);
    const float pitch = glm::radians(m_pitch);
    const glm::vec3 direction(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                              std::cos(pitch) * std::cos(yaw));
    return m_target + direction * m_distance;
}

glm::mat4 PreviewCamera::view() const {
    return glm::lookAt(eye(), m_target, glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 PreviewCamera::projection(float aspect) const {
    return glm::perspective(glm::radians(m_fovDegrees), std::max(aspect, 1e-3f), m_distance * 0.01f,
                            m_distance * 100.0f);
}

} // namespace kg::widgets
