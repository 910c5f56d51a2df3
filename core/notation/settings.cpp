#include "notation/settings.h"

#include <cmath>
#include <string>

namespace kg::core {
namespace {
Error invalid(const std::string& message) {
    return Error{.code = ErrorCode::Invalid, .message = message};
}
} // namespace

NotationSettings NotationSettings::defaultsFor(double frameTimeSeconds) {
    NotationSettings settings;
    const double fps = frameTimeSeconds > 0 ? 1.0 / frameTimeSeconds : 30.0;
    settings.framesPerBeat = std::max(1, static_cast<int>(std::floor(0.5 * fps + 0.5)));
    return settings;
}

Status NotationSettings::validate() const {
    if (framesPerBeat < 1 || framesPerBeat > 100000)
        return invalid("frames per beat must be between 1 and 100000, not " +
                       std::to_string(framesPerBeat));
    if (beatsPerBar < 1 || beatsPerBar > 64)
        return invalid("beats per bar must be between 1 and 64, not " +
                       std::to_string(beatsPerBar));
    if (subdivision < 1 || subdivision > 480 || kTicksPerBeat % subdivision != 0)
        return invalid("the subdivision must divide 480 (1, 2, 3, 4, 5, 6, 8, ...), not " +
                       std::to_string(subdivision));
    if (!(hysteresisDegrees >= 0 && hysteresisDegrees < 22.5))
        return invalid("the hysteresis must be at least 0 and below 22.5 degrees");
    if (!(facingHysteresisDegrees >= 0 && facingHysteresisDegrees < 22.5))
        return invalid("the facing hysteresis must be at least 0 and below 22.5 degrees");
    if (!(levelBoundaryDegrees > 0 && levelBoundaryDegrees < placeBoundaryDegrees &&
          placeBoundaryDegrees < 90))
        return invalid("the level boundaries must satisfy 0 < level < place < 90 degrees");
    return Done{};
}

std::int64_t frameTick(std::int64_t frame, int framesPerBeat) {
    return (2 * frame * kTicksPerBeat + framesPerBeat) /
           (2 * static_cast<std::int64_t>(framesPerBeat));
}

std::int64_t snappedFrameTick(std::int64_t frame, const NotationSettings& settings) {
    const std::int64_t numerator = frame * kTicksPerBeat;
    const std::int64_t denominator =
        static_cast<std::int64_t>(settings.framesPerBeat) * settings.gridTicks();
    std::int64_t points = numerator / denominator;
    if (2 * (numerator % denominator) > denominator)
        ++points;
    return points * settings.gridTicks();
}

} // namespace kg::core
