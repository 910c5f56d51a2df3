#include "widgets/motiondocument.h"

#include "bvh/bvhreader.h"
#include "kinematics/forwardkinematics.h"

#include <algorithm>

namespace kg::widgets {

MotionDocument::MotionDocument(QObject* parent) : QObject(parent) {}

core::Status MotionDocument::openBvh(const QString& path) {
    return adopt(core::readBvhFile(path.toStdString()), path);
}

core::Status MotionDocument::openBvhText(const QByteArray& text, const QString& name) {
    return adopt(
        core::readBvhText(std::string_view(text.constData(), static_cast<size_t>(text.size())),
                          name.toStdString()),
        name);
}

core::Status MotionDocument::adopt(core::Result<core::Clip> clip, const QString& path) {
    if (!clip)
        return clip.error();
    core::Result<core::Skeleton> skeleton = core::compileSkeleton(*clip);
    if (!skeleton) {
        core::Error error = skeleton.error();
        error.file = path.toStdString();
        return error;
    }
    // Only now, with everything read, replace what was open.
    m_clip = std::move(clip).value();
    m_skeleton = std::move(skeleton).value();
    m_path = path;
    m_hasClip = true;
    m_positions.assign(m_skeleton.size(), glm::dvec3(0.0));
    m_rotations.assign(m_skeleton.size(), glm::dmat3(1.0));
    emit clipChanged();
    return core::Done{};
}

const std::vector<glm::dvec3>& MotionDocument::positionsAt(int frame) {
    if (!m_hasClip || m_clip.frameCount == 0) {
        std::fill(m_positions.begin(), m_positions.end(), glm::dvec3(0.0));
        return m_positions;
    }
    const auto f = static_cast<std::size_t>(std::clamp(frame, 0, frameCount() - 1));
    core::ForwardKinematicsJob job{
        &m_skeleton, {m_clip.frame(f), m_clip.channelCount()}, m_positions, m_rotations};
    (void)job.run(); // the sizes are ours and always right
    return m_positions;
}

} // namespace kg::widgets
