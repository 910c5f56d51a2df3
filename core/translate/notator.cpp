#include "translate/notator.h"

#include "kinematics/forwardkinematics.h"
#include "translate/sectors.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace kg::core {
namespace {

constexpr double kRadians = 3.14159265358979323846 / 180.0;

Error invalid(const std::string& why) { return Error{ErrorCode::Invalid, "notation: " + why, {}, 0, 0}; }

// The room's axes: up, front and left (left = up x front), for a Y-up or a Z-up file.
struct RoomAxes {
    glm::dvec3 up, front, left;
    explicit RoomAxes(UpAxis axis)
        : up(axis == UpAxis::Y ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1)),
          front(axis == UpAxis::Y ? glm::dvec3(0, 0, 1) : glm::dvec3(0, -1, 0)), left(glm::cross(up, front)) {}
};

// Facing per frame (section 3), from the hips; the previous frame's when the hips say nothing.
class FacingTracker {
public:
    FacingTracker(const RoomAxes& room, double hysteresis) : m_room(room), m_hysteresis(hysteresis) {}

    int next(const glm::dvec3& leftHip, const glm::dvec3& rightHip, bool first) {
        const glm::dvec3 across = leftHip - rightHip;
        glm::dvec3 forward = glm::cross(across, m_room.up);
        forward -= m_room.up * glm::dot(forward, m_room.up);
        const double width = glm::length(across);
        if (glm::length(forward) >= 1e-6 * width && width > 0.0)
            m_azimuth = std::atan2(glm::dot(forward, m_room.left), glm::dot(forward, m_room.front)) / kRadians;
        m_k = first ? nearestFacing(m_azimuth) : nextFacing(m_k, m_azimuth, m_hysteresis);
        return m_k;
    }

private:
    const RoomAxes& m_room;
    double m_hysteresis;
    double m_azimuth = 0.0; // the room's front until the hips give a facing
    int m_k = 0;
};

struct Run {
    SymbolValue value;
    std::int64_t firstFrame, endFrame, startTick, endTick;
};

} // namespace

std::vector<Symbol> segmentLabels(const std::vector<SymbolValue>& labels, const NotationSettings& settings,
                                  std::uint64_t& nextId) {
    const auto frames = static_cast<std::int64_t>(labels.size());
    const std::int64_t endTick = frameTick(frames, settings.framesPerBeat);
    std::vector<Run> runs;
    for (std::int64_t f = 0; f < frames; ++f) {
        if (f > 0 && labels[static_cast<size_t>(f)] == runs.back().value)
            continue;
        const std::int64_t tick = f == 0 ? 0 : std::min(snappedFrameTick(f, settings), endTick);
        if (!runs.empty()) {
            runs.back().endFrame = f;
            runs.back().endTick = tick;
        }
        runs.push_back({labels[static_cast<size_t>(f)], f, frames, tick, endTick});
    }
    std::vector<Symbol> symbols;
    std::int64_t orphanFrames = -1; // frames of dropped runs before the first kept one
    for (const Run& run : runs) {
        if (run.endTick <= run.startTick) { // snapped to nothing: its frames join a neighbour
            if (!symbols.empty())
                symbols.back().source->end = run.endFrame;
            else if (orphanFrames < 0)
                orphanFrames = run.firstFrame;
            continue;
        }
        if (!symbols.empty() && symbols.back().value == run.value && symbols.back().end() == run.startTick) {
            symbols.back().duration = run.endTick - symbols.back().start;
            symbols.back().source->end = run.endFrame;
            continue;
        }
        const std::int64_t first = symbols.empty() && orphanFrames >= 0 ? orphanFrames : run.firstFrame;
        symbols.push_back({nextId++, run.startTick, run.endTick - run.startTick, run.value, FrameRange{first, run.endFrame}});
    }
    return symbols;
}

Status NotatorJob::validate() const {
    if (!clip || !skeleton || !mapping)
        return invalid("the clip, its skeleton and a mapping are needed");
    if (skeleton->size() != clip->nodes.size() || skeleton->channelCount != clip->channelCount())
        return invalid("the skeleton was not compiled from this clip");
    if (Status s = settings.validate(); !s)
        return invalid(s.error().message);
    if (Result<ResolvedMapping> resolved = resolveMapping(*mapping, *clip); !resolved)
        return invalid(resolved.error().message);
    return Done{};
}

Result<Score> NotatorJob::run() const {
    if (Status s = validate(); !s)
        return s.error();
    const ResolvedMapping resolved = resolveMapping(*mapping, *clip).value();
    const RoomAxes room(mapping->up);
    const std::size_t frames = clip->frameCount;
    const std::size_t stride = clip->channelCount();
    Score score;
    score.source = source;
    score.source.frames = static_cast<std::int64_t>(frames);
    score.source.frameTimeText = clip->frameTimeText;
    score.source.frameTime = clip->frameTime;
    score.mapping = *mapping;
    score.settings = settings;
    score.facing.resize(frames);

    std::vector<glm::dvec3> positions(skeleton->size());
    std::vector<glm::dmat3> rotations(skeleton->size());
    std::vector<std::vector<SymbolValue>> labels(resolved.segments.size(), std::vector<SymbolValue>(frames));
    std::vector<double> referenceLength(resolved.segments.size(), 1.0);
    const SectorClassifier classify(settings);
    FacingTracker facing(room, settings.facingHysteresisDegrees);
    const bool hasHips = resolved.leftHip >= 0;
    for (std::size_t f = 0; f < frames; ++f) {
        if (progress && f % 4096 == 0 && !progress(static_cast<double>(f) / static_cast<double>(frames)))
            return Error{ErrorCode::Invalid, "notation: cancelled", {}, 0, 0};
        ForwardKinematicsJob fk{skeleton, {clip->frames.data() + f * stride, stride}, positions, rotations};
        (void)fk.run(); // sizes checked by validate()
        const int k = hasHips ? facing.next(positions[static_cast<size_t>(resolved.leftHip)],
                                            positions[static_cast<size_t>(resolved.rightHip)], f == 0)
                              : 0;
        score.facing[f] = static_cast<std::uint8_t>(k);
        const double angle = k * 45.0 * kRadians;
        const glm::dvec3 forward = std::cos(angle) * room.front + std::sin(angle) * room.left;
        const glm::dvec3 left = glm::cross(room.up, forward);
        for (std::size_t s = 0; s < resolved.segments.size(); ++s) {
            const glm::dvec3 d = positions[static_cast<size_t>(resolved.segments[s].distal)] -
                                 positions[static_cast<size_t>(resolved.segments[s].proximal)];
            const PerformerVector v{glm::dot(d, left), glm::dot(d, room.up), glm::dot(d, forward)};
            if (f == 0) {
                referenceLength[s] = glm::length(d) > 0.0 ? glm::length(d) : 1.0;
                labels[s][f] = classify.plain(v, referenceLength[s]);
            } else {
                labels[s][f] = classify.next(labels[s][f - 1], v, referenceLength[s]);
            }
        }
    }
    for (std::size_t s = 0; s < resolved.segments.size(); ++s)
        score.columns.push_back({resolved.segments[s].column, segmentLabels(labels[s], settings, score.nextId)});
    if (progress)
        progress(1.0);
    return score;
}

} // namespace kg::core
