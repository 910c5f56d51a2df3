#pragma once
// Ground truth for the notator and the synthesizer: motion built from a known score. Each
// column's segment points at the centre of its symbol's sector (in the performer frame of the
// scheduled facing), with optional smooth transitions around the boundaries and smooth jitter.

#include "bvh/clip.h"
#include "kinematics/eulerangles.h"
#include "mapping/resolvedmapping.h"
#include "notation/score.h"

#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace kg::test {

enum class Family { Cmu, Mixamo, Bandai };

struct KnownScore {
    // Per column, symbols covering the whole motion without gaps, starts on the grid.
    std::map<core::ColumnKey, std::vector<core::Symbol>> columns;
    std::vector<std::pair<std::int64_t, int>> turns; // (frame, facing k) from that frame on
};

struct GeneratorSpec {
    Family family = Family::Cmu;
    core::Axes order{2, 1, 0}; // every joint's rotation order (ZYX)
    core::UpAxis up = core::UpAxis::Y;
    int fps = 120;
    std::int64_t frames = 2400;
    double jitterDegrees = 0.0; // amplitude of the smooth jitter
    int transitionFrames = 0;   // frames either side of a boundary over which it turns
    std::uint64_t seed = 1;
};

// A random known score for `spec`: symbols of 1 to 8 grid steps, neighbours always different,
// torso values that keep the hips level enough to give a clear facing, and a few quarter turns.
KnownScore randomKnownScore(const GeneratorSpec& spec, const core::NotationSettings& settings);

// The motion of `known` on a skeleton of `spec.family`, every joint with `spec.order`.
core::Clip generateMotion(const GeneratorSpec& spec, const KnownScore& known,
                          const core::NotationSettings& settings);

// The skeleton of `spec.family` (Y up, facing +Z, left +X, centimetres, turned to `spec.up`),
// every joint with `spec.order`, its frames not yet written.
core::Clip hierarchy(const GeneratorSpec& spec);
// A direction or offset of the Y-up model in the clip's frame.
glm::dvec3 toWorld(const glm::dvec3& yUp, core::UpAxis up);
// The rotation by `radians` about the unit vector `axis` (Rodrigues).
glm::dmat3 aboutAxis(const glm::dvec3& axis, double radians);

// One leg's joints in `family`: the thigh's, the lower leg's and the foot's proximal joints and
// the toe (the foot's distal joint, with the toes' End Site below it).
struct LegJointNames {
    std::string hip, knee, ankle, toe;
};
LegJointNames legJointNames(Family family, core::Side side);

// The sector centre of a value as a unit vector in the performer frame (x left, y up, z forward):
// middle horizontal, high and low 45 degrees up and down, place/high up, place/low down.
glm::dvec3 sectorCentre(const core::SymbolValue& value);

} // namespace kg::test
