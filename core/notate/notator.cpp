#include "notate/notator.h"

#include "kinematics/batchkinematics.h"
#include "notate/performerframe.h"
#include "notate/sectors.h"

#include <array>
#include <cmath>
#include <glm/geometric.hpp>

namespace kg::core {
namespace {

Error invalid(const std::string& why) {
    return Error{.code = ErrorCode::Invalid, .message = "notation: " + why};
}

struct Run {
    SymbolValue value;
    std::int64_t firstFrame, endFrame, startTick, endTick;
};

} // namespace

std::vector<Symbol> segmentChanges(const std::vector<LabelChange>& changes, std::int64_t frames,
                                   const NotationSettings& settings, std::uint64_t& nextId) {
    const std::int64_t endTick = frameTick(frames, settings.framesPerBeat);
    std::vector<Run> runs;
    runs.reserve(changes.size());
    for (const LabelChange& change : changes) {
        const std::int64_t tick =
            change.frame == 0 ? 0 : std::min(snappedFrameTick(change.frame, settings), endTick);
        if (!runs.empty()) {
            runs.back().endFrame = change.frame;
            runs.back().endTick = tick;
        }
        runs.push_back({change.value, change.frame, frames, tick, endTick});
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
        if (!symbols.empty() && symbols.back().value == run.value &&
            symbols.back().end() == run.startTick) {
            symbols.back().duration = run.endTick - symbols.back().start;
            symbols.back().source->end = run.endFrame;
            continue;
        }
        const std::int64_t first =
            symbols.empty() && orphanFrames >= 0 ? orphanFrames : run.firstFrame;
        symbols.push_back({nextId++, run.startTick, run.endTick - run.startTick, run.value,
                           FrameRange{first, run.endFrame}});
    }
    return symbols;
}

std::vector<Symbol> segmentLabels(const std::vector<SymbolValue>& labels,
                                  const NotationSettings& settings, std::uint64_t& nextId) {
    std::vector<LabelChange> changes;
    for (std::size_t f = 0; f < labels.size(); ++f)
        if (f == 0 || !(labels[f] == labels[f - 1]))
            changes.push_back({static_cast<std::int64_t>(f), labels[f]});
    return segmentChanges(changes, static_cast<std::int64_t>(labels.size()), settings, nextId);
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
    Score score;
    std::vector<ColumnLabels> columns;
    if (Status s = classifyFrames(score, columns); !s)
        return s.error();
    const auto frames = static_cast<std::int64_t>(clip->frameCount);
    for (const ColumnLabels& c : columns)
        score.columns.push_back(
            {c.column, segmentChanges(c.changes, frames, settings, score.nextId)});
    if (progress)
        progress(1.0);
    return score;
}

Result<std::vector<NotatorJob::ColumnLabels>> NotatorJob::labels() const {
    Score score;
    std::vector<ColumnLabels> columns;
    if (Status s = classifyFrames(score, columns); !s)
        return s.error();
    return columns;
}

Status NotatorJob::classifyFrames(Score& score, std::vector<ColumnLabels>& columns) const {
    if (Status s = validate(); !s)
        return s.error();
    const ResolvedMapping resolved = resolveMapping(*mapping, *clip).value();
    const RoomAxes room(mapping->up);
    const std::size_t frames = clip->frameCount;
    const std::size_t stride = clip->channelCount();
    score.source = source;
    score.source.frames = static_cast<std::int64_t>(frames);
    score.source.frameTimeText = clip->frameTimeText;
    score.source.frameTime = clip->frameTime;
    score.mapping = *mapping;
    score.settings = settings;
    score.facing.resize(frames);
    std::array<PerformerBasis, 8> facingBases; // the room frame for each facing k
    for (int k = 0; k < 8; ++k)
        facingBases[static_cast<std::size_t>(k)] = facingBasis(room, k);
    std::optional<TorsoJoints> torso;
    if (settings.directionFrame == DirectionFrame::Torso) {
        std::vector<int> parents;
        for (const SkeletonNode& node : skeleton->nodes)
            parents.push_back(node.parent);
        torso = torsoJoints(resolved, parents);
        if (!torso)
            return invalid("the torso frame needs both upper arms and the torso mapped");
    }

    // Only the mapped joints and the hips are solved (with their ancestors), four frames at a time.
    std::vector<int> wanted;
    for (const ResolvedMapping::Segment& segment : resolved.segments)
        wanted.insert(wanted.end(), {segment.proximal, segment.distal});
    const bool hasHips = resolved.leftHip >= 0;
    if (hasHips)
        wanted.insert(wanted.end(), {resolved.leftHip, resolved.rightHip});
    if (torso)
        wanted.push_back(torso->spineMiddle);
    BatchForwardKinematics kinematics(*skeleton, wanted);
    // Per column, the frames where the label changes (the runs), and the label now.
    std::vector<std::vector<LabelChange>> changes(resolved.segments.size());
    std::vector<SymbolValue> current(resolved.segments.size());
    std::vector<double> referenceLength(resolved.segments.size(), 1.0);
    const SectorClassifier classify(settings);
    FacingTracker facing(room, settings.facingHysteresisDegrees);
    for (std::size_t batch = 0; batch < frames; batch += BatchForwardKinematics::kLanes) {
        if (progress && batch % 4096 == 0 &&
            !progress(static_cast<double>(batch) / static_cast<double>(frames)))
            return Error{.code = ErrorCode::Invalid, .message = "notation: cancelled"};
        const std::size_t lanes =
            std::min<std::size_t>(BatchForwardKinematics::kLanes, frames - batch);
        const double* rows[BatchForwardKinematics::kLanes];
        for (std::size_t lane = 0; lane < lanes; ++lane)
            rows[lane] = clip->frames.data() + (batch + lane) * stride;
        kinematics.run(std::span<const double* const>(rows, lanes));
        for (std::size_t lane = 0; lane < lanes; ++lane) {
            const std::size_t f = batch + lane;
            const int l = static_cast<int>(lane);
            const int k = hasHips ? facing.next(kinematics.position(resolved.leftHip, l),
                                                kinematics.position(resolved.rightHip, l), f == 0)
                                  : 0;
            score.facing[f] = static_cast<std::uint8_t>(k);
            const PerformerBasis& roomBasis = facingBases[static_cast<std::size_t>(k)];
            const PerformerBasis torsoFrame =
                torso ? torsoBasis(kinematics.position(torso->leftShoulder, l),
                                   kinematics.position(torso->rightShoulder, l),
                                   kinematics.position(torso->spineMiddle, l), roomBasis)
                      : roomBasis;
            for (std::size_t s = 0; s < resolved.segments.size(); ++s) {
                const glm::dvec3 d = kinematics.position(resolved.segments[s].distal, l) -
                                     kinematics.position(resolved.segments[s].proximal, l);
                const bool torsoColumn = resolved.segments[s].column.part == BodyPart::Torso;
                const glm::dvec3 p = (torsoColumn ? roomBasis : torsoFrame).toPerformer(d);
                const PerformerVector v{p.x, p.y, p.z};
                SymbolValue label;
                if (f == 0) {
                    referenceLength[s] = glm::length(d) > 0.0 ? glm::length(d) : 1.0;
                    label = classify.plain(v, referenceLength[s]);
                } else {
                    label = classify.next(current[s], v, referenceLength[s]);
                }
                if (f == 0 || !(label == current[s]))
                    changes[s].push_back({static_cast<std::int64_t>(f), label});
                current[s] = label;
            }
        }
    }
    for (std::size_t s = 0; s < resolved.segments.size(); ++s)
        columns.push_back({resolved.segments[s].column, std::move(changes[s])});
    return Done{};
}

} // namespace kg::core
