#pragma once
// What synthesis with planted feet reads of the source (docs/synthesis.md "Planted feet"): the
// weight as the notator measured it (contacts, steps, the floor, the leg's length), the samples
// it was measured from, and per frame the hip, ankle and toe of each leg and the foot's world
// rotation, in single precision (a tenth of a millimetre on a body of metres). Measured once,
// when the synthesizer is made.

#include "mapping/resolvedmapping.h"
#include "notate/supports.h"
#include "notation/score.h"

#include <array>
#include <glm/gtc/quaternion.hpp>
#include <optional>
#include <vector>

namespace kg::core {

struct Skeleton;

struct FootTrack {
    std::vector<glm::vec3> hip, ankle,
        toe;                         // toe: the foot's tip, its point farthest from the ankle
    std::vector<glm::quat> rotation; // the ankle joint's world rotation (the foot's)
};

struct WeightSource {
    SupportSampler sampled;
    SupportMeasure measure;
    RoomAxes room{UpAxis::Y};
    std::array<FootTrack, 2> feet;         // 0 left, 1 right
    std::array<double, 2> thigh{}, shin{}; // lengths at frame 0
    std::array<double, 2> stride{};        // mean travel of the foot's steps, or half a leg
    std::array<double, 2>
        clearance{}; // median height of the lowest point above the floor in contact
    int mover = -1;  // the node whose position channels carry the body (no rotated ancestor)
    bool moverTurns = false; // it has three rotation channels too: an edited turn can turn it
    // Per foot, the frames after which it lands in the source's score (sorted): the frame before
    // each supported span begins. Set by the synthesizer, which has the score.
    std::array<std::vector<std::int64_t>, 2> landings;
};

// The frames after which each foot lands in `score` (see WeightSource::landings).
std::array<std::vector<std::int64_t>, 2> landingFrames(const Score& score);

struct WeightSourceInput {
    const Clip* clip = nullptr;
    const Skeleton* skeleton = nullptr; // compiled from *clip
    const ResolvedMapping* mapping = nullptr;
    NotationSettings settings;
    const std::vector<std::uint8_t>* facing = nullptr;
};

// Nullopt when the feet cannot be planted on this skeleton: a leg not mapped, a hip, knee or
// ankle without three rotation channels, or no node above the pelvis that carries all three
// position channels with no rotation above it. Synthesis then keeps the capture's legs.
std::optional<WeightSource> measureWeightSource(const WeightSourceInput& input);

// How the source foot turned on the floor over frames [first, end).
struct FootSwivel {
    // Where along the foot (0 the ankle, 1 the tip) it moved least while it turned (a foot
    // swivels on its ball, or its heel): the point a turn on it goes round. The middle where it
    // turned less than 10 degrees on the floor there.
    float pivot = 0.5f;
    double degrees = 0.0; // how far it turned on the floor, counter-clockwise positive
};
FootSwivel footSwivel(const FootTrack& track, const std::vector<char>& contact, std::int64_t first,
                      std::int64_t end, const glm::dvec3& up);

} // namespace kg::core
