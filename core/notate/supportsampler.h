#pragma once
// What the measurement of the weight reads of every frame (docs/supports.md section 2), gathered
// as the joints are solved: per foot the height of its lowest point and that point's horizontal
// speed, the pelvis's position, the knee's bend and the foot's pitch, and the raw facing. A few
// numbers a frame instead of every joint's position (an hour at 120 fps: 17 MB, not 155), and
// gathered during the labeller's pass over the frames, so the joints are solved once. Kept in
// single precision: the thresholds they meet are tenths of a leg and whole degrees, and fresh
// memory costs more than the arithmetic here (zeroing 40 MB of doubles was a sixth of the time).

#include "mapping/resolvedmapping.h"
#include "notate/framelabeller.h"

#include <array>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

namespace kg::core {

struct Skeleton;

// The joints of one leg, and the points of its foot (the ankle, the toe and every node below).
struct SupportLeg {
    int hip = -1, knee = -1, ankle = -1, toe = -1;
    std::vector<int> footPoints;
};

class SupportSampler final : public FrameObserver {
public:
    // Nullopt when a thigh, lower leg or foot is not mapped. The centre of weight is followed at
    // the pelvis (the torso column's proximal joint; the root where the torso is not mapped).
    static std::optional<SupportSampler> create(const Clip& clip, const Skeleton& skeleton,
                                                const ResolvedMapping& mapping);
    // The joints observe() reads: the labeller solves them with its own.
    std::vector<int> joints() const;
    // Frames must come in order from 0 to the clip's last.
    void observe(std::size_t frame, const BatchForwardKinematics& kinematics, int lane) override;
    // Solves every frame itself, when no labeller pass carries it.
    void sampleAll(const Clip& clip, const Skeleton& skeleton);

    const SupportLeg& leg(int side) const { return m_legs[static_cast<std::size_t>(side)]; }
    int pelvisJoint() const { return m_pelvis; }

    // Per frame, after the last one was observed.
    std::array<std::vector<float>, 2> lowest;      // per foot: its lowest point's height
    std::array<std::vector<float>, 2> lowestSpeed; // that point's horizontal speed
    std::vector<glm::vec3> pelvis;                 // the pelvis's position
    std::array<std::vector<float>, 2> kneeCosine;  // cosine of the thigh-to-lower-leg angle
    std::array<std::vector<float>, 2> footRise;    // sine of the foot's angle above horizontal
    std::vector<float> rawFacing; // degrees left of the room's front, from the hips

private:
    SupportSampler(const Clip& clip, const ResolvedMapping& mapping, SupportLeg left,
                   SupportLeg right, int pelvisJoint);
    void finishSpeeds(std::size_t frame); // once the frame after it (if any) is in the window

    std::size_t m_frames;
    double m_frameTime;
    RoomAxes m_room;
    int m_leftHip, m_rightHip;
    int m_pelvis;
    std::array<SupportLeg, 2> m_legs;
    // The last three frames' foot points (both feet, left first) and lowest points, by frame % 3.
    std::array<std::vector<glm::dvec3>, 3> m_window;
    std::array<std::array<std::size_t, 2>, 3> m_lowestIndex{};
};

} // namespace kg::core
