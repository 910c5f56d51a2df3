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
                              const std::optional<TorsoJoints>& torso,
                              const std::vector<int>& alsoSolved) {
    std::vector<int> wanted = alsoSolved;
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
                                            const NotationSettings& settings, bool keepTraces,
                                            const std::vector<int>& alsoSolved) {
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
    FrameLabeller labeller(clip, skeleton, std::move(resolved).value(), settings, torso,
                           alsoSolved);
    if (keepTraces)
        for (const ResolvedMapping::Segment& segment : labeller.segments())
            labeller.m_traces.push_back({segment.column, std::vector<glm::dvec3>(clip.frameCount),
                                         std::vector<SymbolValue>(clip.frameCount)});
    return labeller;
}

FrameLabeller::FrameLabeller(const Clip& clip, const Skeleton& skeleton, ResolvedMapping mapping,
                             const NotationSettings& settings, std::optional<TorsoJoints> torso,
                             const std::vector<int>& alsoSolved)
    : m_clip(&clip), m_mapping(std::move(mapping)), m_torso(torso),
      m_kinematics(skeleton, wantedJoints(m_mapping, m_torso, alsoSolved)), m_classify(settings),
      m_facingTracker(RoomAxes(m_mapping.up), settings.facingHysteresisDegrees),
      m_referenceLength(m_mapping.segments.size(), 1.0), m_current(m_mapping.segments.size()),
      m_facingOut(clip.frameCount), m_changes(m_mapping.segments.size()) {
    const RoomAxes room(m_mapping.up);
    for (int k = 0; k < 8; ++k)
        m_facingBases[static_cast<std::size_t>(k)] = facingBasis(room, k);
}

Status FrameLabeller::run(const std::function<bool(double)>& progress, FrameObserver* observer) {
    constexpr std::size_t kLanes = BatchForwardKinematics::kLanes;
    const std::size_t frames = m_clip->frameCount;
    const std::size_t stride = m_clip->channelCount(); // once: it counts every node's channels
    for (std::size_t batch = 0; batch < frames; batch += kLanes) {
        if (progress && batch % 4096 == 0 &&
            !progress(static_cast<double>(batch) / static_cast<double>(frames)))
            return cancelledError();
        const std::size_t lanes = std::min(kLanes, frames - batch);
        const double* rows[kLanes];
        for (std::size_t lane = 0; lane < lanes; ++lane)
            rows[lane] = m_clip->frames.data() + (batch + lane) * stride;
        m_kinematics.run(std::span<const double* const>(rows, lanes));
        for (std::size_t lane = 0; lane < lanes; ++lane) {
            measureFrame(batch + lane, static_cast<int>(lane));
            if (observer)
                observer->observe(batch + lane, m_kinematics, static_cast<int>(lane));
        }
    }
    return Done{};
}

void FrameLabeller::measureFrame(std::size_t f, int lane) {
    auto at = [&](int node) { return m_kinematics.position(node, lane); };
    const int k = m_mapping.leftHip >= 0
                      ? m_facingTracker.next(at(m_mapping.leftHip), at(m_mapping.rightHip), f == 0)
                      : 0;
    m_facingOut[f] = static_cast<std::uint8_t>(k);
    const PerformerBasis& roomBasis = m_facingBases[static_cast<std::size_t>(k)];
    const PerformerBasis torsoFrame =
        m_torso ? torsoBasis(at(m_torso->leftShoulder), at(m_torso->rightShoulder),
                             at(m_torso->spineMiddle), roomBasis)
                : roomBasis;
    const bool tracing = !m_traces.empty();
    const std::size_t columns = m_mapping.segments.size();
    for (std::size_t s = 0; s < columns; ++s) {
        const ResolvedMapping::Segment& segment = m_mapping.segments[s];
        const glm::dvec3 d = at(segment.distal) - at(segment.proximal);
        const bool torsoColumn = segment.column.part == BodyPart::Torso;
        const glm::dvec3 p = (torsoColumn ? roomBasis : torsoFrame).toPerformer(d);
        const PerformerVector v{p.x, p.y, p.z};
        SymbolValue label;
        if (f == 0) {
            m_referenceLength[s] = glm::length(d) > 0.0 ? glm::length(d) : 1.0;
            label = m_classify.plain(v, m_referenceLength[s]);
        } else {
            label = m_classify.next(m_current[s], v, m_referenceLength[s]);
        }
        if (f == 0 || !(label == m_current[s]))
            m_changes[s].push_back({static_cast<std::int64_t>(f), label});
        m_current[s] = label;
        if (tracing) {
            const double length = glm::length(p);
            m_traces[s].performerDirection[f] = length > 0 ? p / length : glm::dvec3(0.0);
            m_traces[s].label[f] = label;
        }
    }
}

} // namespace kg::core
