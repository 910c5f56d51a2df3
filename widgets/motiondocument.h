#pragma once
// The open motion: one QObject owning the clip and its compiled skeleton. Views listen to
// changed() (ChangeEvent::What::Clip); the core types stay passive (architecture.md practice 5).

#include "bvh/clip.h"
#include "bvh/skeleton.h"
#include "util/result.h"
#include "widgets/changeevent.h"

#include <QObject>
#include <QString>

#include <functional>
#include <glm/mat3x3.hpp>
#include <string>
#include <vector>

namespace kg::widgets {

// A motion read and checked, not open yet (MotionDocument::load).
struct LoadedMotion {
    core::Clip clip;
    core::Skeleton skeleton;
    QString path;
    std::string hash; // of the file's bytes
};

class MotionDocument : public QObject {
    Q_OBJECT
public:
    explicit MotionDocument(QObject* parent = nullptr);

    // Reads a BVH file. On failure returns the reader's error and keeps the clip that was open.
    core::Status openBvh(const QString& path);
    // Reads BVH text (e.g. the bundled sample from a resource); `name` is shown as its path.
    core::Status openBvhText(const QByteArray& text, const QString& name);
    // What openBvh reads, without touching the open document: safe on any thread (an editor
    // reads a long capture off its window's thread). `progress` as BvhReadOptions::progress.
    static core::Result<LoadedMotion> load(const QString& path,
                                           const std::function<bool(double)>& progress = {});
    // Replaces what is open with `loaded`.
    void adopt(LoadedMotion loaded);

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

    // World positions of every node at `frame` (clamped to the clip), in declaration order, of
    // the source motion as read; the edited motion's are ScoreDocument::positionsAt.
    const std::vector<glm::dvec3>& sourcePositionsAt(int frame);
    // The same of other channel frames in the clip's layout (`frames` holds frameCount rows).
    const std::vector<glm::dvec3>& positionsOf(const std::vector<double>& frames, int frame);

signals:
    void changed(const kg::widgets::ChangeEvent& event);

private:
    static core::Result<LoadedMotion> compile(core::Result<core::Clip> clip, const QString& path,
                                              std::string hash);
    const std::vector<glm::dvec3>& positionsIn(const double* frames, int frame);

    core::Clip m_clip;
    core::Skeleton m_skeleton;
    QString m_path;
    std::string m_hash;
    bool m_hasClip = false;
    std::vector<glm::dvec3> m_positions;
    std::vector<glm::dmat3> m_rotations;
};

} // namespace kg::widgets
