#include "notate/framelabeller.h"

#include <glm/geometric.hpp>

namespace kg::core {
namespace {

Error invalid(const std::string& why) {
    return Error{.code = ErrorCode::Invalid, .message = "notation: " + why};
}

// Only the mapped joints, the hips and the torso frame's joints are solved (with their
// ancestors).
std::vector<int> wantedJoints(const ResolvedMapping& mapping,
                              const std::optional<TorsoJoints>& torso) {
    std::vector<int> wanted;
    for (const ResolvedMapping::Segment& segment : mapping.segments)
        wanted.insert(wanted.end(), {segment.proximal, segment.distal});
    if (mapping.leftHip >= 0)
        wanted.insert(wanted.end(), {mapping.leftHip, mapping.rightHip});
    if (torso)
        wanted.push_back(torso->spineMiddle);
    return wanted;
}

} // namespace

Result<FrameLabeller> FrameLabeller::create(const Clip& clip, const Skeleton& skeleton,
                                            const JointMapping& mapping,
                                            const NotationSettings& settings) {
    Result<ResolvedMapping> resolved = resolveMapping(mapping, clip);
    if (!resolved)
        return invalid(resolved.error().message);
    std::optional<TorsoJoints> torso;
    if (settings.directionFrame == DirectionFrame::Torso) {
        std::vector<int> parents;
        for (const SkeletonNode& node : skeleton.nodes)
            parents.push_back(node.parent);
        torso = torsoJoints(*resolved, parents);
        if (!torso)
            return invalid("the torso frame needs both upper arms and the torso mapped");
    }
    return FrameLabeller(clip, skeleton, std::move(resolved).value(), settings, torso);
}

FrameLabeller::FrameLabeller(const Clip& clip, const Skeleton& skeleton, ResolvedMapping mapping,
                             const NotationSettings& settings, std::optional<TorsoJoints> torso)
    : m_clip(&clip), m_mapping(std::move(mapping)), m_torso(torso),
      m_kinematics(skeleton, wantedJoints(m_mapping, m_torso)), m_classify(settings),
      m_facingTracker(RoomAxes(m_mapping.up), settings.facingHysteresisDegrees),
      m_referenceLength(m_mapping.segments.size(), 1.0), m_current(m_mapping.segments.size()),
      m_measures(kLanes * m_mapping.segments.size()) {
    const RoomAxes room(m_mapping.up);
    for (int k = 0; k < 8; ++k)
        m_facingBases[static_cast<std::size_t>(k)] = facingBasis(room, k);
}

std::size_t FrameLabeller::next() {
    const std::size_t frames = m_clip->frameCount;
    if (m_next >= frames)
        return 0;
    m_start = m_next;
    const std::size_t lanes = std::min(kLanes, frames - m_start);
    const double* rows[kLanes];
    for (std::size_t lane = 0; lane < lanes; ++lane)
        rows[lane] = m_clip->frame(m_start + lane);
    m_kinematics.run(std::span<const double* const>(rows, lanes));
    for (std::size_t lane = 0; lane < lanes; ++lane)
        measureFrame(lane);
    m_next = m_start + lanes;
    return lanes;
}

void FrameLabeller::measureFrame(std::size_t lane) {
    const bool first = m_start + lane == 0;
    const int l = static_cast<int>(lane);
    auto at = [&](int node) { return m_kinematics.position(node, l); };
    const int k = m_mapping.leftHip >= 0
                      ? m_facingTracker.next(at(m_mapping.leftHip), at(m_mapping.rightHip), first)
                      : 0;
    m_facing[lane] = k;
    const PerformerBasis& roomBasis = m_facingBases[static_cast<std::size_t>(k)];
    const PerformerBasis torsoFrame =
        m_torso ? torsoBasis(at(m_torso->leftShoulder), at(m_torso->rightShoulder),
                             at(m_torso->spineMiddle), roomBasis)
                : roomBasis;
    for (std::size_t s = 0; s < m_mapping.segments.size(); ++s) {
        const ResolvedMapping::Segment& segment = m_mapping.segments[s];
        const glm::dvec3 d = at(segment.distal) - at(segment.proximal);
        const bool torsoColumn = segment.column.part == BodyPart::Torso;
        ColumnMeasure& m = m_measures[lane * m_mapping.segments.size() + s];
        m.performer = (torsoColumn ? roomBasis : torsoFrame).toPerformer(d);
        const PerformerVector v{m.performer.x, m.performer.y, m.performer.z};
        if (first) {
            m_referenceLength[s] = glm::length(d) > 0.0 ? glm::length(d) : 1.0;
            m.label = m_classify.plain(v, m_referenceLength[s]);
        } else {
            m.label = m_classify.next(m_current[s], v, m_referenceLength[s]);
        }
        m.changed = first || !(m.label == m_current[s]);
        m_current[s] = m.label;
    }
}

} // namespace kg::core
