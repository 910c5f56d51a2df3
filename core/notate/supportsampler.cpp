#include "notate/supportsampler.h"

#include "bvh/skeleton.h"
#include "util/memoryhint.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace kg::core {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

std::optional<SupportLeg> legOf(const ResolvedMapping& mapping, const Skeleton& skeleton,
                                Side side) {
    SupportLeg leg;
    for (const ResolvedMapping::Segment& s : mapping.segments) {
        if (s.column.side != side)
            continue;
        if (s.column.part == BodyPart::Thigh)
            std::tie(leg.hip, leg.knee) = std::pair{s.proximal, s.distal};
        else if (s.column.part == BodyPart::LowerLeg)
            leg.ankle = s.distal;
        else if (s.column.part == BodyPart::Foot)
            leg.toe = s.distal;
    }
    if (leg.hip < 0 || leg.ankle < 0 || leg.toe < 0)
        return std::nullopt;
    leg.footPoints = {leg.ankle, leg.toe};
    for (std::size_t n = static_cast<std::size_t>(leg.toe) + 1; n < skeleton.size(); ++n)
        for (int p = skeleton.nodes[n].parent; p >= 0; p = skeleton.nodes[p].parent)
            if (p == leg.toe) {
                leg.footPoints.push_back(static_cast<int>(n));
                break;
            }
    return leg;
}

// Room for `n` values, filled in frame order (no zeroing pass), advised huge pages first.
template <class T> void reserveFrames(std::vector<T>& values, std::size_t n) {
    values.reserve(n);
    adviseHugePages(values.data(), n * sizeof(T));
}

} // namespace

std::optional<SupportSampler> SupportSampler::create(const Clip& clip, const Skeleton& skeleton,
                                                     const ResolvedMapping& mapping) {
    std::optional<SupportLeg> left = legOf(mapping, skeleton, Side::Left);
    std::optional<SupportLeg> right = legOf(mapping, skeleton, Side::Right);
    if (!left || !right)
        return std::nullopt;
    // Some exporters' root is a reference node that stays put (Bandai Namco's joint_Root).
    int pelvis = 0;
    for (const ResolvedMapping::Segment& s : mapping.segments)
        if (s.column.part == BodyPart::Torso)
            pelvis = s.proximal;
    return SupportSampler(clip, mapping, *left, *right, pelvis);
}

SupportSampler::SupportSampler(const Clip& clip, const ResolvedMapping& mapping, SupportLeg left,
                               SupportLeg right, int pelvisJoint)
    : m_frames(clip.frameCount), m_frameTime(clip.frameTime), m_room(mapping.up),
      m_leftHip(mapping.leftHip), m_rightHip(mapping.rightHip),
      m_pelvis(pelvisJoint), m_legs{std::move(left), std::move(right)} {
    for (int side = 0; side < 2; ++side)
        for (std::vector<float>* values :
             {&lowest[side], &lowestSpeed[side], &kneeCosine[side], &footRise[side]})
            reserveFrames(*values, m_frames);
    reserveFrames(pelvis, m_frames);
    reserveFrames(rawFacing, m_frames);
    for (std::vector<glm::dvec3>& w : m_window)
        w.resize(m_legs[0].footPoints.size() + m_legs[1].footPoints.size());
}

std::vector<int> SupportSampler::joints() const {
    std::vector<int> joints = {m_pelvis};
    for (const SupportLeg& leg : m_legs) {
        joints.insert(joints.end(), {leg.hip, leg.knee, leg.ankle, leg.toe});
        joints.insert(joints.end(), leg.footPoints.begin(), leg.footPoints.end());
    }
    if (m_leftHip >= 0)
        joints.insert(joints.end(), {m_leftHip, m_rightHip});
    return joints;
}

void SupportSampler::observe(std::size_t f, const BatchForwardKinematics& k, int lane) {
    auto at = [&](int node) { return k.position(node, lane); };
    std::vector<glm::dvec3>& window = m_window[f % 3];
    std::size_t point = 0;
    for (int side = 0; side < 2; ++side) {
        const SupportLeg& leg = m_legs[static_cast<std::size_t>(side)];
        // The lowest of the foot's points (the first of equals).
        std::size_t best = point;
        double bestHeight = 0;
        for (std::size_t i = 0; i < leg.footPoints.size(); ++i, ++point) {
            window[point] = at(leg.footPoints[i]);
            const double h = glm::dot(window[point], m_room.up);
            if (i == 0 || h < bestHeight)
                std::tie(best, bestHeight) = std::pair{point, h};
        }
        lowest[side].push_back(static_cast<float>(bestHeight));
        m_lowestIndex[f % 3][side] = best;
        const glm::dvec3 hip = at(leg.hip), knee = at(leg.knee), ankle = at(leg.ankle);
        const glm::dvec3 thigh = knee - hip, shin = ankle - knee, foot = at(leg.toe) - ankle;
        // One square root each, not one per vector normalised (a tenth of this pass).
        kneeCosine[side].push_back(static_cast<float>(
            glm::dot(thigh, shin) / std::sqrt(glm::dot(thigh, thigh) * glm::dot(shin, shin))));
        footRise[side].push_back(
            static_cast<float>(glm::dot(foot, m_room.up) / std::sqrt(glm::dot(foot, foot))));
    }
    pelvis.push_back(glm::vec3(at(m_pelvis)));
    // The raw facing from the hips as the notator takes it (the last one where they give none).
    float raw = f > 0 ? rawFacing[f - 1] : 0.0f;
    if (m_leftHip >= 0) {
        const glm::dvec3 across = at(m_leftHip) - at(m_rightHip);
        glm::dvec3 forward = glm::cross(across, m_room.up);
        forward -= m_room.up * glm::dot(forward, m_room.up);
        if (!(glm::length(forward) < 1e-6 * glm::length(across) || glm::length(across) == 0.0))
            raw = static_cast<float>(
                std::atan2(glm::dot(forward, m_room.left), glm::dot(forward, m_room.front)) *
                kDegrees);
    }
    rawFacing.push_back(raw);
    if (f > 0)
        finishSpeeds(f - 1);
    if (f + 1 == m_frames)
        finishSpeeds(f);
}

// Horizontal speed of frame g's lowest point: central differences of that same point, one-sided
// at the first and the last frame. The window holds frames g - 1 to g + 1; frames are finished
// in order, so the speeds are appended.
void SupportSampler::finishSpeeds(std::size_t g) {
    const std::size_t a = g > 0 ? g - 1 : g, b = g + 1 < m_frames ? g + 1 : g;
    for (int side = 0; side < 2; ++side) {
        if (a == b) {
            lowestSpeed[side].push_back(0.0f);
            continue;
        }
        const std::size_t point = m_lowestIndex[g % 3][side];
        glm::dvec3 d = m_window[b % 3][point] - m_window[a % 3][point];
        d -= m_room.up * glm::dot(d, m_room.up);
        lowestSpeed[side].push_back(
            static_cast<float>(glm::length(d) / (static_cast<double>(b - a) * m_frameTime)));
    }
}

void SupportSampler::sampleAll(const Clip& clip, const Skeleton& skeleton) {
    const std::vector<int> wanted = joints();
    BatchForwardKinematics kinematics(skeleton, wanted);
    constexpr std::size_t kLanes = BatchForwardKinematics::kLanes;
    const std::size_t stride = clip.channelCount(); // once: it counts every node's channels
    for (std::size_t batch = 0; batch < clip.frameCount; batch += kLanes) {
        const std::size_t lanes = std::min(kLanes, clip.frameCount - batch);
        const double* rows[kLanes];
        for (std::size_t lane = 0; lane < lanes; ++lane)
            rows[lane] = clip.frames.data() + (batch + lane) * stride;
        kinematics.run(std::span<const double* const>(rows, lanes));
        for (std::size_t lane = 0; lane < lanes; ++lane)
            observe(batch + lane, kinematics, static_cast<int>(lane));
    }
}

} // namespace kg::core
