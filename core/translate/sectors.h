#pragma once
// Direction and level of a segment (conventions.md section 4): the 27 sectors, and the
// hysteresis that keeps a label until the segment is clearly past its sector's boundary.

#include "notation/settings.h"
#include "notation/symbolvalue.h"

#include <glm/vec3.hpp>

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
    SymbolValue next(const SymbolValue& current, const PerformerVector& d, double referenceLength) const;

private:
    bool outside(const SymbolValue& current, double azimuth, double elevation) const;

    double m_level;
    double m_place;
    double m_h;
};

// The quantised facing with hysteresis (conventions.md section 3): k in 0..7, facing k*45
// degrees to the left of the room's front.
int nearestFacing(double azimuthDegrees);
int nextFacing(int current, double azimuthDegrees, double hysteresisDegrees);

} // namespace kg::core
