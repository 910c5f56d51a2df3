#include "widgets/skeletonpreview.h"

#include <QMouseEvent>
#include <QWheelEvent>
#include <QWidget>

#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

namespace kg::widgets {
namespace {

// GLSL that compiles on desktop GL 2.1+ (compatibility) and GLES 2.
const char* const kVertexShader = R"(
attribute highp vec3 position;
uniform highp mat4 mvp;
uniform mediump float pointSize;
void main() {
    gl_Position = mvp * vec4(position, 1.0);
    gl_PointSize = pointSize;
}
)";

const char* const kFragmentShader = R"(
uniform lowp vec4 color;
void main() { gl_FragColor = color; }
)";

const QColor kBackground(38, 41, 46);
const QColor kGridColor(78, 84, 92);
const QColor kBoneColor(230, 232, 236);
const QColor kJointColor(255, 176, 64);
const QColor kHighlightColor(80, 200, 255);
const QColor kGhostColor(140, 150, 170, 90);
const QColor kContactColor(90, 220, 120);

} // namespace

SkeletonPreview::SkeletonPreview(QWidget* parent)
    : m_container(QWidget::createWindowContainer(this, parent)) {
    m_container->setObjectName(QStringLiteral("skeletonPreview"));
    m_container->setMinimumSize(320, 240);
    m_container->setToolTip(
        tr("Drag to orbit, right-drag or Shift+drag to pan, wheel to zoom, double-click to frame"));
}

SkeletonPreview::~SkeletonPreview() {
    makeCurrent();
    m_buffer.destroy();
    doneCurrent();
}

void SkeletonPreview::setHierarchy(std::vector<int> parents, bool zUp) {
    m_parents = std::move(parents);
    m_zUp = zUp;
    m_joints.clear();
    m_ghost.clear();
    m_highlighted.clear();
    update();
}

void SkeletonPreview::setPose(const std::vector<glm::dvec3>& positions) {
    std::vector<glm::vec3> joints = toView(positions);
    if (m_follow && !m_joints.empty() && joints.size() == m_joints.size()) {
        // The first node (the root) carries the figure through the room.
        m_camera.travel(joints.front() - m_joints.front());
        rebuildGrid();
    }
    m_joints = std::move(joints);
    update();
}

void SkeletonPreview::setGhostPose(const std::vector<glm::dvec3>& positions) {
    m_ghost = toView(positions);
    update();
}

void SkeletonPreview::setHighlighted(std::vector<int> nodes) {
    m_highlighted = std::move(nodes);
    update();
}

std::vector<glm::vec3> SkeletonPreview::toView(const std::vector<glm::dvec3>& positions) const {
    std::vector<glm::vec3> out;
    out.reserve(positions.size());
    for (const glm::dvec3& p : positions)
        out.push_back(m_zUp ? glm::vec3(p.x, p.z, -p.y) : glm::vec3(p));
    return out;
}

void SkeletonPreview::frameFigure(float groundHeight) {
    if (m_joints.empty())
        return;
    glm::vec3 low = m_joints.front();
    glm::vec3 high = low;
    for (const glm::vec3& p : m_joints) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    m_ground = groundHeight;
    m_figureSize = std::max({high.x - low.x, high.y - low.y, high.z - low.z, 1e-3f});
    m_camera.frame(low, high);
    rebuildGrid();
    update();
}

void SkeletonPreview::setFloor(float height) {
    m_ground = height;
    for (glm::vec3& p : m_contacts)
        p.y = height;
    rebuildGrid();
    update();
}

void SkeletonPreview::setContacts(const std::vector<glm::dvec3>& positions) {
    m_contacts = toView(positions);
    for (glm::vec3& p : m_contacts)
        p.y = m_ground;
    update();
}

void SkeletonPreview::rebuildGrid() {
    // A square of 2 x 10 cells around the figure's feet, each cell a fifth of the figure's size.
    m_grid.clear();
    const float cell = m_figureSize / 5.0f;
    // On whole cells of the room: a camera that travels moves the square, not its lines.
    const glm::vec3 centre(std::round(m_camera.target().x / cell) * cell, m_ground,
                           std::round(m_camera.target().z / cell) * cell);
    const int half = 10;
    for (int i = -half; i <= half; ++i) {
        const float d = static_cast<float>(i) * cell;
        const float extent = static_cast<float>(half) * cell;
        m_grid.push_back(centre + glm::vec3(d, 0, -extent));
        m_grid.push_back(centre + glm::vec3(d, 0, extent));
        m_grid.push_back(centre + glm::vec3(-extent, 0, d));
        m_grid.push_back(centre + glm::vec3(extent, 0, d));
    }
}

std::vector<glm::vec3> SkeletonPreview::boneVertices(const std::vector<glm::vec3>& joints) const {
    std::vector<glm::vec3> lines;
    const std::size_t n = std::min(joints.size(), m_parents.size());
    lines.reserve(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        if (m_parents[i] < 0)
            continue;
        lines.push_back(joints[static_cast<size_t>(m_parents[i])]);
        lines.push_back(joints[i]);
    }
    return lines;
}

void SkeletonPreview::initializeGL() {
    initializeOpenGLFunctions();
    m_ready = m_program.addShaderFromSourceCode(QOpenGLShader::Vertex, kVertexShader) &&
              m_program.addShaderFromSourceCode(QOpenGLShader::Fragment, kFragmentShader) &&
              (m_program.bindAttributeLocation("position", 0), m_program.link()) &&
              m_buffer.create();
    if (!m_ready)
        qWarning("skeleton preview: %s", qPrintable(m_program.log()));
}

void SkeletonPreview::upload(const std::vector<glm::vec3>& vertices, const QColor& color) {
    m_buffer.bind();
    m_buffer.allocate(vertices.data(), static_cast<int>(vertices.size() * sizeof(glm::vec3)));
    m_program.setAttributeBuffer(0, GL_FLOAT, 0, 3);
    m_program.enableAttributeArray(0);
    m_program.setUniformValue("color", color);
}

void SkeletonPreview::drawLines(const std::vector<glm::vec3>& vertices, const QColor& color,
                                float width) {
    if (vertices.empty())
        return;
    upload(vertices, color);
    glLineWidth(width);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(vertices.size()));
}

void SkeletonPreview::drawPoints(const std::vector<glm::vec3>& vertices, const QColor& color,
                                 float size) {
    if (vertices.empty())
        return;
    upload(vertices, color);
    m_program.setUniformValue("pointSize", size * static_cast<float>(devicePixelRatio()));
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(vertices.size()));
}

void SkeletonPreview::paintGL() {
    glClearColor(kBackground.redF(), kBackground.greenF(), kBackground.blueF(), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!m_ready)
        return;
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
#ifdef GL_PROGRAM_POINT_SIZE
    glEnable(GL_PROGRAM_POINT_SIZE); // desktop GL: let the shader set the point size
#endif
    const float aspect = static_cast<float>(width()) / static_cast<float>(std::max(height(), 1));
    const glm::mat4 mvp = m_camera.projection(aspect) * m_camera.view();
    m_program.bind();
    m_program.setUniformValue("mvp", QMatrix4x4(glm::value_ptr(mvp)).transposed());
    drawLines(m_grid, kGridColor, 1.0f);
    drawPoints(m_contacts, kContactColor, 10.0f);
    drawLines(boneVertices(m_ghost), kGhostColor, 2.0f);
    drawLines(boneVertices(m_joints), kBoneColor, 2.0f);
    drawPoints(m_joints, kJointColor, 6.0f);
    std::vector<glm::vec3> highlighted;
    for (int node : m_highlighted)
        if (node >= 0 && static_cast<std::size_t>(node) < m_joints.size())
            highlighted.push_back(m_joints[static_cast<size_t>(node)]);
    glDisable(GL_DEPTH_TEST);
    drawPoints(highlighted, kHighlightColor, 12.0f);
    m_program.release();
}

void SkeletonPreview::mousePressEvent(QMouseEvent* event) {
    m_lastMouse = event->position().toPoint();
}

void SkeletonPreview::mouseMoveEvent(QMouseEvent* event) {
    const QPoint now = event->position().toPoint();
    const QPoint delta = now - m_lastMouse;
    m_lastMouse = now;
    const bool panning =
        (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) ||
        ((event->buttons() & Qt::LeftButton) && (event->modifiers() & Qt::ShiftModifier));
    if (panning)
        m_camera.pan(static_cast<float>(delta.x()), static_cast<float>(delta.y()),
                     static_cast<float>(height()));
    else if (event->buttons() & Qt::LeftButton)
        m_camera.orbit(static_cast<float>(delta.x()), static_cast<float>(delta.y()));
    else
        return;
    update();
}

void SkeletonPreview::wheelEvent(QWheelEvent* event) {
    m_camera.zoom(static_cast<float>(event->angleDelta().y()) / 120.0f);
    update();
}

void SkeletonPreview::mouseDoubleClickEvent(QMouseEvent*) {
    frameFigure(m_ground);
}

} // namespace kg::widgets
