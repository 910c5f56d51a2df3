#pragma once
// The notator's measurement, frame after frame from frame 0: the performer's facing, and for
// every mapped column its segment in the performer frame and its label with hysteresis
// (docs/rules.md sections 3 and 4). The notator turns the label changes into symbols; the
// synthesizer keeps the directions and labels of the source as what "unchanged" means. One
// measurement for both, so they can never disagree.

#include "kinematics/batchkinematics.h"
#include "notate/performerframe.h"
#include "notation/settings.h"

#include <array>
#include <optional>
#include <vector>

namespace kg::core {

// One column in one frame.
struct ColumnMeasure {
    glm::dvec3 performer{0.0}; // the segment (distal minus proximal) in the performer frame
    SymbolValue label;
    bool changed = false; // the label differs from the previous frame's (always, in frame 0)
};

class FrameLabeller {
public:
    static constexpr std::size_t kLanes = BatchForwardKinematics::kLanes;

    // Checks that the mapping resolves on the clip and, for the torso frame, that the upper arms
    // and the torso are mapped (ErrorCode::Invalid naming what is missing). The clip and the
    // skeleton compiled from it must outlive the labeller.
    static Result<FrameLabeller> create(const Clip& clip, const Skeleton& skeleton,
                                        const JointMapping& mapping,
                                        const NotationSettings& settings);

    // The mapped columns, in staff order: measure()'s second index.
    const std::vector<ResolvedMapping::Segment>& segments() const { return m_mapping.segments; }
    // Measures the next up to kLanes frames; returns how many (0 after the last frame).
    std::size_t next();
    // The first frame of the batch next() measured last.
    std::size_t batchStart() const { return m_start; }
    // Of frame batchStart() + lane: the quantised facing (0..7) and a column's measure.
    int facing(std::size_t lane) const { return m_facing[lane]; }
    const ColumnMeasure& measure(std::size_t lane, std::size_t segment) const {
        return m_measures[lane * m_mapping.segments.size() + segment];
    }

private:
    FrameLabeller(const Clip& clip, const Skeleton& skeleton, ResolvedMapping mapping,
                  const NotationSettings& settings, std::optional<TorsoJoints> torso);
    void measureFrame(std::size_t lane);

    const Clip* m_clip;
    ResolvedMapping m_mapping;
    std::optional<TorsoJoints> m_torso;
    std::array<PerformerBasis, 8> m_facingBases; // the room frame for each facing k
    BatchForwardKinematics m_kinematics;
    SectorClassifier m_classify;
    FacingTracker m_facingTracker;
    std::vector<double> m_referenceLength; // per column: its length in frame 0
    std::vector<SymbolValue> m_current;    // per column: the label of the last frame measured
    std::vector<ColumnMeasure> m_measures; // lane * columns + column
    std::array<int, kLanes> m_facing{};
    std::size_t m_start = 0, m_next = 0;
};

} // namespace kg::core
