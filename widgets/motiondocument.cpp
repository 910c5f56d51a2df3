#include "widgets/motiondocument.h"

#include "capture/motionfile.h"
#include "kinematics/forwardkinematics.h"
#include "notation/score.h"
#include "util/atomicfile.h"
#include "util/contenthash.h"

#include <algorithm>

namespace kg::widgets {

MotionDocument::MotionDocument(QObject* parent) : QObject(parent) {}

core::Status MotionDocument::openBvh(const QString& path) {
    // Read the bytes once: the reader parses them and the score records their hash.
    core::Result<std::string> bytes = core::readWholeFile(path.toStdString());
    if (!bytes)
        return bytes.error();
    return adopt(core::readMotionText(*bytes, path.toStdString()), path, core::contentHash(*bytes));
}

core::Status MotionDocument::openBvhText(const QByteArray& text, const QString& name) {
    const std::string_view bytes(text.constData(), static_cast<size_t>(text.size()));
    return adopt(core::readMotionText(bytes, name.toStdString()), name, core::contentHash(bytes));
}

core::Status MotionDocument::adopt(core::Result<core::Clip> clip, const QString& path,
                                   std::string hash) {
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
    m_hash = std::move(hash);
    m_hasClip = true;
    m_positions.assign(m_skeleton.size(), glm::dvec3(0.0));
    m_rotations.assign(m_skeleton.size(), glm::dmat3(1.0));
    emit changed({.what = ChangeEvent::What::Clip});
    return core::Done{};
}

void MotionDocument::setPositionRule(core::PositionRule rule) {
    if (!m_hasClip || m_clip.positionRule == rule)
        return;
    m_clip.positionRule = rule;
    m_skeleton = core::compileSkeleton(m_clip).value(); // compiled before: the rule cannot fail
    emit changed({.what = ChangeEvent::What::Clip});
}

const std::vector<glm::dvec3>& MotionDocument::positionsOf(const std::vector<double>& frames,
                                                           int frame) {
    return positionsIn(frames.data(), frame);
}

const std::vector<glm::dvec3>& MotionDocument::sourcePositionsAt(int frame) {
    return positionsIn(m_clip.frames.data(), frame);
}

const std::vector<glm::dvec3>& MotionDocument::positionsIn(const double* frames, int frame) {
    if (!m_hasClip || m_clip.frameCount == 0) {
        std::fill(m_positions.begin(), m_positions.end(), glm::dvec3(0.0));
        return m_positions;
    }
    const auto f = static_cast<std::size_t>(std::clamp(frame, 0, frameCount() - 1));
    const std::size_t stride = m_clip.channelCount();
    const core::ForwardKinematicsJob job{.skeleton = &m_skeleton,
                                         .channels = {frames + f * stride, stride},
                                         .positions = m_positions,
                                         .rotations = m_rotations};
    if (core::Status solved = job.run(); !solved) // the sizes are ours: never expected
        std::fill(m_positions.begin(), m_positions.end(), glm::dvec3(0.0));
    return m_positions;
}

} // namespace kg::widgets
