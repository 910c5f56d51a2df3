#pragma once
// The open motion: one QObject owning the clip and its compiled skeleton. Views listen to
// clipChanged(); the core types stay passive (architecture.md practice 5).

#include "bvh/clip.h"
#include "bvh/skeleton.h"
#include "util/result.h"

#include <QObject>
#include <QString>

#include <glm/mat3x3.hpp>
#include <string>
#include <vector>

namespace kg::widgets {

class MotionDocument : public QObject {
    Q_OBJECT
public:
    explicit MotionDocument(QObject* parent = nullptr);

    // Reads a BVH file. On failure returns the reader's error and keeps the clip that was open.
    core::Status openBvh(const QString& path);
    // Reads BVH text (e.g. the bundled sample from a resource); `name` is shown as its path.
    core::Status openBvhText(const QByteArray& text, const QString& name);

    bool hasClip() const { return m_hasClip; }
    const core::Clip& clip() const { return m_clip; }
    const core::Skeleton& skeleton() const { return m_skeleton; }
    QString path() const { return m_path; }
    int frameCount() const { return static_cast<int>(m_clip.frameCount); }
    // Seconds per frame (the file's Frame Time).
    double frameTime() const { return m_clip.frameTime; }

    // Reads the position channels by `rule` from now on (the mapping dialog's choice); the
    // clip counts as changed.
    void setPositionRule(core::PositionRule rule);
    // The content hash of the file's bytes (as a score records it).
    const std::string& contentHash() const { return m_hash; }

    // World positions of every node at `frame` (clamped to the clip), in declaration order: of
    // the edited motion where there is one, else of the source.
    const std::vector<glm::dvec3>& positionsAt(int frame);
    // The same of the source motion as read.
    const std::vector<glm::dvec3>& sourcePositionsAt(int frame);
    // Channel frames in the clip's layout that replace the source's in positionsAt (the
    // synthesized motion; not owned, must live until the next call); null: the source.
    void setEditedFrames(const std::vector<double>* frames) { m_edited = frames; }

signals:
    void clipChanged();

private:
    core::Status adopt(core::Result<core::Clip> clip, const QString& path, std::string hash);
    const std::vector<glm::dvec3>& positionsIn(const double* frames, int frame);

    core::Clip m_clip;
    core::Skeleton m_skeleton;
    QString m_path;
    std::string m_hash;
    const std::vector<double>* m_edited = nullptr;
    bool m_hasClip = false;
    std::vector<glm::dvec3> m_positions;
    std::vector<glm::dmat3> m_rotations;
};

} // namespace kg::widgets
