#pragma once
// Direction and level of a segment (docs/rules.md section 4): the 27 sectors, and the
// hysteresis that keeps a label until the segment is clearly past its sector's boundary.

#include "mapping/resolvedmapping.h"
#include "notation/settings.h"
#include "notation/symbolvalue.h"

#include <array>
#include <glm/vec3.hpp>
#include <utility>

namespace kg::core {

// A segment in the performer frame: l (left), u (up), f (forward), in any length unit.
struct PerformerVector {
    double l = 0, u = 0, f = 0;
};

// Classifies segments with the boundaries and hysteresis of `settings`.
class SectorClassifier {
public:
    explicit SectorClassifier(const NotationSettings& settings);

    // The plain label: place/middle when the length is below 1e-9 of `referenceLength`.
    SymbolValue plain(const PerformerVector& d, double referenceLength) const;
    // The label after hysteresis: `current` is kept until the segment is more than h degrees past
    // one of its sector's boundaries; then the plain label.
    SymbolValue next(const SymbolValue& current, const PerformerVector& d,
                     double referenceLength) const;

private:
    bool outside(const SymbolValue& current, const PerformerVector& d, double length) const;

    // Degrees as given, and the sines and cosines every frame compares against (no trigonometry
    // per frame: the notator runs at millions of frames a second).
    double m_level, m_place, m_h;
    double m_sinLevel = 0, m_sinPlace = 0, m_cosAzimuthLimit = 0;
    double m_sinBelow[3] = {}, m_sinAbove[3] = {}; // per level (high, middle, low), h included
    double m_sinLeaveHigh = 0, m_sinLeaveLow = 0;
    std::array<std::pair<double, double>, 9> m_centres{}; // sin and cos of each direction's azimuth
};

// The room's axes: up, front and left (left = up x front), for a Y-up or a Z-up file (the
// front is +Z, or -Y as Blender has it).
struct RoomAxes {
    glm::dvec3 up, front, left;
    explicit RoomAxes(UpAxis axis);
};

// The quantised facing with hysteresis (docs/rules.md section 3), frame after frame: k in 0..7,
// facing k*45 degrees to the left of the room's front. Compared as unit vectors against the
// eight room directions (no trigonometry per frame).
class FacingTracker {
public:
    FacingTracker(const RoomAxes& room, double hysteresisDegrees);
    // The facing of the next frame from its hip positions; `first` for frame 0. Where the hips
    // give no direction the previous raw facing is kept (the room's front at first).
    int next(const glm::dvec3& leftHip, const glm::dvec3& rightHip, bool first);

private:
    double dot(const std::pair<double, double>& d) const {
        return d.first * m_raw.first + d.second * m_raw.second;
    }
    int nearest() const;

    RoomAxes m_room;
    double m_cosLimit;
    std::array<std::pair<double, double>, 8> m_directions; // (front, left) of facing k
    std::pair<double, double> m_raw{1.0, 0.0};
    int m_k = 0;
};

} // namespace kg::core
