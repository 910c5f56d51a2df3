#include "synthesis/weightsource.h"

#include "util/median.h"

#include "bvh/skeleton.h"
#include "kinematics/forwardkinematics.h"
#include "notation/supportspans.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace kg::core {
namespace {

bool turnsFreely(const Skeleton& skeleton, int node) {
    return node >= 0 && skeleton.nodes[static_cast<std::size_t>(node)].rotationCount == 3;
}

// The highest node on the pelvis's path from the root that has all three position channels and
// no rotation channels above it: moving it moves the whole body, in world axes.
int moverOf(const Skeleton& skeleton, int pelvis) {
    std::vector<int> path;
    for (int n = pelvis; n >= 0; n = skeleton.nodes[static_cast<std::size_t>(n)].parent)
        path.insert(path.begin(), n);
    for (int n : path) {
        const SkeletonNode& node = skeleton.nodes[static_cast<std::size_t>(n)];
        if (std::ranges::all_of(node.positionChannel, [](int c) { return c >= 0; }))
            return n;
        if (node.rotationCount > 0)
            return -1;
    }
    return -1;
}

void trackFeet(WeightSource& out, const Clip& clip, const Skeleton& skeleton) {
    std::vector<glm::dvec3> positions(skeleton.size());
    std::vector<glm::dmat3> rotations(skeleton.size());
    for (FootTrack& track : out.feet)
        for (auto* v : {&track.hip, &track.ankle, &track.toe})
            v->reserve(clip.frameCount);
    for (std::size_t f = 0; f < clip.frameCount; ++f) {
        const ForwardKinematicsJob job{
            .skeleton = &skeleton,
            .channels = {clip.frames.data() + f * skeleton.channelCount, skeleton.channelCount},
            .positions = positions,
            .rotations = rotations};
        (void)job.run(); // the skeleton was compiled from this clip
        for (int side = 0; side < 2; ++side) {
            const SupportLeg& leg = out.sampled.leg(side);
            if (f == 0) {
                auto at = [&](int n) { return positions[static_cast<std::size_t>(n)]; };
                out.thigh[static_cast<std::size_t>(side)] = glm::length(at(leg.knee) - at(leg.hip));
                out.shin[static_cast<std::size_t>(side)] =
                    glm::length(at(leg.ankle) - at(leg.knee));
            }
            FootTrack& track = out.feet[static_cast<std::size_t>(side)];
            track.hip.emplace_back(positions[static_cast<std::size_t>(leg.hip)]);
            track.ankle.emplace_back(positions[static_cast<std::size_t>(leg.ankle)]);
            // The foot's tip: the point farthest from the ankle (the toe, or an end site past it).
            glm::dvec3 tip = positions[static_cast<std::size_t>(leg.toe)];
            const glm::dvec3 ankle = positions[static_cast<std::size_t>(leg.ankle)];
            for (int n : leg.footPoints)
                if (glm::length(positions[static_cast<std::size_t>(n)] - ankle) >
                    glm::length(tip - ankle))
                    tip = positions[static_cast<std::size_t>(n)];
            track.toe.emplace_back(tip);
            track.rotation.emplace_back(
                glm::quat_cast(rotations[static_cast<std::size_t>(leg.ankle)]));
        }
    }
}

void measureHabits(WeightSource& out) {
    const SupportMeasure& m = out.measure;
    for (int side = 0; side < 2; ++side) {
        double travel = 0;
        int steps = 0;
        for (const SupportStep& step : m.steps) {
            if ((step.side == Side::Left) != (side == 0) ||
                step.value.direction == Direction::Place)
                continue;
            const auto last = static_cast<std::size_t>(std::min<std::int64_t>(
                step.frames.end, static_cast<std::int64_t>(out.sampled.pelvis.size()) - 1));
            glm::dvec3 d =
                glm::dvec3(out.sampled.pelvis[last]) -
                glm::dvec3(out.sampled.pelvis[static_cast<std::size_t>(step.frames.first)]);
            d -= out.room.up * glm::dot(d, out.room.up);
            travel += glm::length(d);
            ++steps;
        }
        out.stride[static_cast<std::size_t>(side)] = steps > 0 ? travel / steps : 0.5 * m.leg;
        std::vector<float> above;
        for (std::size_t f = 0; f < m.contact[side].size(); ++f)
            if (m.contact[side][f])
                above.push_back(out.sampled.lowest[static_cast<std::size_t>(side)][f] -
                                static_cast<float>(m.floor));
        double clearance = 0;
        if (!above.empty())
            clearance = std::max(0.0f, upperMedian(above));
        out.clearance[static_cast<std::size_t>(side)] = clearance;
    }
}

} // namespace

std::optional<WeightSource> measureWeightSource(const WeightSourceInput& in) {
    std::optional<SupportSampler> sampler =
        SupportSampler::create(*in.clip, *in.skeleton, *in.mapping);
    if (!sampler || in.clip->frameCount == 0)
        return std::nullopt;
    for (int side = 0; side < 2; ++side) {
        const SupportLeg& leg = sampler->leg(side);
        if (!turnsFreely(*in.skeleton, leg.hip) || !turnsFreely(*in.skeleton, leg.knee) ||
            !turnsFreely(*in.skeleton, leg.ankle))
            return std::nullopt;
    }
    const int mover = moverOf(*in.skeleton, sampler->pelvisJoint());
    if (mover < 0)
        return std::nullopt;
    sampler->sampleAll(*in.clip, *in.skeleton);
    const SupportInput support{.clip = in.clip,
                               .skeleton = in.skeleton,
                               .mapping = in.mapping,
                               .settings = in.settings,
                               .facing = in.facing};
    Result<SupportMeasure> measured = measureSupports(support, *sampler);
    if (!measured)
        return std::nullopt;
    WeightSource out{.sampled = std::move(*sampler),
                     .measure = std::move(*measured),
                     .room = RoomAxes(in.mapping->up)};
    out.mover = mover;
    out.moverTurns = in.skeleton->nodes[static_cast<std::size_t>(mover)].rotationCount == 3;
    trackFeet(out, *in.clip, *in.skeleton);
    measureHabits(out);
    return out;
}

// The share t that makes the frame-to-frame horizontal moves of ankle + t (tip - ankle) least in
// the sum of their squares, over the frames on which the foot is on the floor and turns by
// kTurning degrees or more (the others slide or roll it, or only jitter): a foot turning about a
// point of itself gives that point exactly.
FootSwivel footSwivel(const FootTrack& track, const std::vector<char>& contact, std::int64_t first,
                      std::int64_t end, const glm::dvec3& up) {
    constexpr double kTurning = 0.2, kTurned = 10.0;
    auto flat = [&](const glm::vec3& v) {
        const glm::dvec3 d(v);
        return d - up * glm::dot(d, up);
    };
    double across = 0, along = 0, turned = 0; // sums of dA.(dT - dA), |dT - dA|^2, |degrees|
    double degreesInAll = 0;
    for (auto f = static_cast<std::size_t>(std::max<std::int64_t>(first, 0) + 1);
         f < static_cast<std::size_t>(end) && f < contact.size(); ++f) {
        if (!contact[f] || !contact[f - 1])
            continue;
        const glm::dvec3 before = flat(track.toe[f - 1] - track.ankle[f - 1]);
        const glm::dvec3 after = flat(track.toe[f] - track.ankle[f]);
        const double degrees =
            std::atan2(glm::dot(glm::cross(before, after), up), glm::dot(before, after)) * 180.0 /
            std::numbers::pi;
        degreesInAll += degrees;
        if (std::abs(degrees) < kTurning)
            continue;
        const glm::dvec3 dA = flat(track.ankle[f] - track.ankle[f - 1]);
        const glm::dvec3 dT = flat(track.toe[f] - track.toe[f - 1]);
        across += glm::dot(dA, dT - dA);
        along += glm::dot(dT - dA, dT - dA);
        turned += std::abs(degrees);
    }
    if (turned < kTurned || along <= 0.0)
        return {.pivot = 0.5f, .degrees = degreesInAll};
    return {.pivot = static_cast<float>(std::clamp(-across / along, 0.0, 1.0)),
            .degrees = degreesInAll};
}

std::array<std::vector<std::int64_t>, 2> landingFrames(const Score& score) {
    std::array<std::vector<std::int64_t>, 2> out;
    for (int side = 0; side < 2; ++side)
        for (const TickSpan& span : supportedSpans(score, side == 0 ? Side::Left : Side::Right))
            if (const std::int64_t landing = firstFrameAt(span.begin, score.settings); landing > 0)
                out[static_cast<std::size_t>(side)].push_back(landing - 1);
    return out;
}

} // namespace kg::core
