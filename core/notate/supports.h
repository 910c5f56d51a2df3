#pragma once
// Measuring the weight (docs/supports.md section 2): where each foot is on the floor, the steps
// (touch-downs, their direction of travel and the supporting leg's level), the holds while the
// body is still, and the turns of the whole body. Frames only: snapping to the beat grid and
// writing symbols is the notator's part. Every threshold scales with the leg's rest length, so
// any unit and skeleton size reads the same.

#include "mapping/resolvedmapping.h"
#include "notate/sectors.h"
#include "notate/supportsampler.h"
#include "notation/score.h"
#include "notation/settings.h"
#include "notation/symbolvalue.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace kg::core {

struct Skeleton;

// A step: that foot takes weight, travelling in `value.direction`; `value.level` is the leg's.
struct SupportStep {
    Side side = Side::Left;
    FrameRange frames; // [first, end)
    SymbolValue value;
};

// The weight kept on a foot while the body is still.
struct SupportHold {
    Side side = Side::Left;
    FrameRange frames; // [first, end)
};

// A turn of the whole body: `eighths` of a full turn, counter-clockwise seen from above when
// `counterClockwise`. On `side`'s foot, or on both feet (or in the air) when Side::Centre.
struct SupportTurn {
    Side side = Side::Centre;
    FrameRange frames; // [first, end)
    int eighths = 0;
    bool counterClockwise = true;
};

struct SupportMeasure {
    double leg = 0;               // the unit of every threshold, in the file's length unit
    double floor = 0;             // height of the floor along the up axis
    std::vector<char> contact[2]; // per foot (0 left, 1 right), per frame: on the floor
    std::vector<char> still;      // per frame: the root stands still (runs of half a beat on)
    std::vector<SupportStep> steps;
    std::vector<SupportHold> holds;
    std::vector<SupportTurn> turns;
};

struct SupportInput {
    const Clip* clip = nullptr;
    const Skeleton* skeleton = nullptr;       // compiled from *clip
    const ResolvedMapping* mapping = nullptr; // needs both thighs, lower legs and feet
    NotationSettings settings; // frames per beat, the facing's hysteresis, the thresholds
    const std::vector<std::uint8_t>* facing = nullptr; // the quantised facing of every frame
};

// A measured support on the beat grid, as the score will hold it.
struct SupportSymbol {
    ColumnKey column;       // L.support or R.support; `support` (no side) for a turn on both feet
    std::int64_t start = 0; // ticks, snapped as gesture boundaries are (docs/rules.md 5)
    std::int64_t duration = 0; // ticks
    SymbolValue value;         // a step's direction/level, a hold or a turn
    FrameRange source;         // the frames measured
};

// The steps, holds and turns on the grid: each start and end snapped to the nearest grid point
// (a tie to the earlier; frame 0 at tick 0, the last frame's end unsnapped); what snaps to
// nothing is dropped. Ordered by column (left, right, both) and start.
std::vector<SupportSymbol> snapSupports(const SupportMeasure& measure,
                                        const NotationSettings& settings, std::int64_t frames);

// The value of a step over frames [first, end) of sampled motion (`end` > `first`), by section
// 2's rules: the pelvis's travel from `first` to `end` seen from `facing`, the leg's median bend
// and pitch. Synthesis asks it whether the source already reads as an edited step.
SymbolValue measuredStep(const SupportSampler& sampled, const RoomAxes& room, int facing, int side,
                         std::size_t first, std::size_t end, const SupportSettings& settings,
                         double leg);

// What the weight does in every frame. Fails (ErrorCode::Invalid) when the legs are not mapped
// or the clip has no frames.
Result<SupportMeasure> measureSupports(const SupportInput& input);
// The same from frames already sampled (during the labeller's pass: the notator's way).
Result<SupportMeasure> measureSupports(const SupportInput& input, const SupportSampler& sampled);

} // namespace kg::core
