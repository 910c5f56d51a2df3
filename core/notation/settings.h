#pragma once
// The settings of the notation (docs/rules.md sections 3 to 5), stored in every score so that a
// score re-notates the same.

#include "util/result.h"

#include <cstdint>

namespace kg::core {

inline constexpr std::int64_t kTicksPerBeat = 480;

// How directions are measured (docs/rules.md section 4 and docs/capture.md): against gravity
// and the hips' facing (the default), or in a frame that tilts with the torso, forward being the
// normal of the shoulders and spine-mid plane (the LabanotationSuite's way).
enum class DirectionFrame : std::uint8_t { Room, Torso };

struct NotationSettings {
    int framesPerBeat = 60; // whole frames per beat
    int beatsPerBar = 4;
    int subdivision = 4;            // boundaries snap to 1/subdivision beat; must divide 480
    double hysteresisDegrees = 5.0; // h: how far past a sector boundary a segment must go
    double facingHysteresisDegrees = 10.0;
    double levelBoundaryDegrees = 22.5; // elevation between middle and high/low
    double placeBoundaryDegrees = 67.5; // elevation between high/low and place
    DirectionFrame directionFrame = DirectionFrame::Room;
    friend bool operator==(const NotationSettings&, const NotationSettings&) = default;

    // The defaults for a clip: frames per beat = 0.5 s * fps, rounded half up (120 BPM).
    static NotationSettings defaultsFor(double frameTimeSeconds);
    // Ticks between grid points (480 / subdivision).
    std::int64_t gridTicks() const { return kTicksPerBeat / subdivision; }
    // Names the first setting out of range (ErrorCode::Invalid), or Done.
    Status validate() const;
};

// The tick of frame `frame`: frame * 480 / framesPerBeat, rounded half up to a whole tick.
std::int64_t frameTick(std::int64_t frame, int framesPerBeat);
// The tick of a boundary at frame `frame`, snapped to the grid (the nearest point, a tie to the
// earlier one).
std::int64_t snappedFrameTick(std::int64_t frame, const NotationSettings& settings);

} // namespace kg::core
