#pragma once
// The OpenGL skeleton preview: bones as lines, joints as points, a ground grid (at the floor the
// notation measured, when it did) with the supporting feet marked on it; orbit (left
// drag), pan (right or middle drag, or Shift+left) and zoom (wheel) with the mouse.
// Create it only where openGlAvailable() is true.
//
// A QOpenGLWindow put in the layout with QWidget::createWindowContainer (widget()), not a
// QOpenGLWidget: a QOpenGLWidget makes Qt compose the whole main window with OpenGL on every
// frame, which on software GL (llvmpipe, as on the CI machines) cost about 15 ms a frame; a
// window of its own swaps only its own pixels. For the same reason the surface asks for no
// multisampling, which doubled the start-up on software GL.

#include "widgets/previewcamera.h"

#include <QOpenGLBuffer>
#include <QOpenGLFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLWindow>

#include <glm/vec3.hpp>
#include <vector>

namespace kg::widgets {

class SkeletonPreview : public QOpenGLWindow, protected QOpenGLFunctions {
    Q_OBJECT
public:
    // Makes the preview and the widget that holds it in a layout (a child of `parent`).
    explicit SkeletonPreview(QWidget* parent = nullptr);
    ~SkeletonPreview() override;
    QWidget* widget() const { return m_container; }

    // The bones to draw: parents[i] is node i's parent (-1 for roots). zUp: the file's up axis is
    // Z, so the view turns it to stand upright.
    void setHierarchy(std::vector<int> parents, bool zUp);
    // World positions of every node (the clip's units), in the order of setHierarchy.
    void setPose(const std::vector<glm::dvec3>& positions);
    // A second pose drawn faintly behind the first (the source motion); empty hides it.
    void setGhostPose(const std::vector<glm::dvec3>& positions);
    // Nodes drawn larger and in the highlight colour (the joints of a mapping row).
    void setHighlighted(std::vector<int> nodes);
    const std::vector<int>& highlighted() const { return m_highlighted; }
    // The pose drawn now, in view space (Y up).
    const std::vector<glm::vec3>& joints() const { return m_joints; }
    // Points the camera at the current pose and puts the ground grid at `groundHeight` (view Y).
    void frameFigure(float groundHeight);
    // Whether the camera travels along the floor with the figure from pose to pose (a walk
    // stays in view; the grid stays put in the room, so the figure is still seen to travel).
    void setFollowFigure(bool on) { m_follow = on; }
    bool followsFigure() const { return m_follow; }
    // Moves the ground grid to `height` (view Y): the floor the notation measured.
    void setFloor(float height);
    float floor() const { return m_ground; }
    // Points of the feet that carry weight, marked on the floor below them; empty: none.
    void setContacts(const std::vector<glm::dvec3>& positions);
    const std::vector<glm::vec3>& contacts() const { return m_contacts; }
    PreviewCamera& camera() { return m_camera; }

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
    void upload(const std::vector<glm::vec3>& vertices, const QColor& color); // bind, fill, colour
    void drawLines(const std::vector<glm::vec3>& vertices, const QColor& color, float width);
    void drawPoints(const std::vector<glm::vec3>& vertices, const QColor& color, float size);
    std::vector<glm::vec3> toView(const std::vector<glm::dvec3>& positions) const;
    std::vector<glm::vec3> boneVertices(const std::vector<glm::vec3>& joints) const;
    void rebuildGrid();

    QOpenGLShaderProgram m_program;
    QOpenGLBuffer m_buffer{QOpenGLBuffer::VertexBuffer};
    bool m_ready = false;
    PreviewCamera m_camera;
    std::vector<int> m_parents;
    bool m_zUp = false;
    std::vector<glm::vec3> m_joints; // view space (Y up)
    bool m_follow = true;
    std::vector<glm::vec3> m_ghost;
    std::vector<int> m_highlighted;
    std::vector<glm::vec3> m_grid;
    std::vector<glm::vec3> m_contacts; // view space, on the floor
    float m_ground = 0.0f;
    float m_figureSize = 2.0f;
    QPoint m_lastMouse;
    QWidget* m_container = nullptr;
};

} // namespace kg::widgets
