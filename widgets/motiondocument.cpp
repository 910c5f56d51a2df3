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
    core::Result<LoadedMotion> loaded = load(path);
    if (!loaded)
        return loaded.error();
    adopt(std::move(loaded).value());
    return core::Done{};
}

core::Status MotionDocument::openBvhText(const QByteArray& text, const QString& name) {
    const std::string_view bytes(text.constData(), static_cast<size_t>(text.size()));
    core::Result<LoadedMotion> loaded =
        compile(core::readMotionText(bytes, name.toStdString()), name, core::contentHash(bytes));
    if (!loaded)
        return loaded.error();
    adopt(std::move(loaded).value());
    return core::Done{};
}

core::Result<LoadedMotion> MotionDocument::load(const QString& path,
                                                const std::function<bool(double)>& progress) {
    // Read the bytes once: the reader parses them and the score records their hash.
    core::Result<std::string> bytes = core::readWholeFile(path.toStdString());
    if (!bytes)
        return bytes.error();
    return compile(core::readMotionText(*bytes, path.toStdString(), {.progress = progress}), path,
                   core::contentHash(*bytes));
}

core::Result<LoadedMotion> MotionDocument::compile(core::Result<core::Clip> clip,
                                                   const QString& path, std::string hash) {
    if (!clip)
        return clip.error();
    core::Result<core::Skeleton> skeleton = core::compileSkeleton(*clip);
    if (!skeleton) {
        core::Error error = skeleton.error();
        error.file = path.toStdString();
        return error;
    }
    return LoadedMotion{.clip = std::move(clip).value(),
                        .skeleton = std::move(skeleton).value(),
                        .path = path,
                        .hash = std::move(hash)};
}

void MotionDocument::adopt(LoadedMotion loaded) {
    m_clip = std::move(loaded.clip);
    m_skeleton = std::move(loaded.skeleton);
    m_path = loaded.path;
    m_hash = std::move(loaded.hash);
    m_hasClip = true;
    m_positions.assign(m_skeleton.size(), glm::dvec3(0.0));
    m_rotations.assign(m_skeleton.size(), glm::dmat3(1.0));
    emit changed({.what = ChangeEvent::What::Clip});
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
