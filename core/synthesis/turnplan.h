#pragma once
// How an edited score turns the body (docs/supports.md section 7, "Turns"): per frame of the
// weight plan's window, the turn of the whole body about the vertical that makes its facing
// follow the edited turn signs instead of the source's. A turn sign the two scores share turns
// nothing more (the capture turns as it did); one whose amount or sense the edit changed, or
// that it deleted, turns the body by the change (back by the whole turn), over the frames the
// capture turned in, as it turned there while only the sign's foot was on the floor (a smooth
// ramp where it did not turn then); one inserted where the column had none turns the body by
// its amount over the sign's own frames, on whichever feet stand. A turn moved or stretched
// keeps the capture's turn. Each frame's share goes about the support of the sign's column in
// that frame, where the turn so far has put it: the point of the foot that the capture's foot
// turned about in the sign's frames (its middle where it did not turn), the point between both
// feet, or under the pelvis in the air.

#include "notation/score.h"
#include "synthesis/weightplan.h"
#include "synthesis/weightsource.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace kg::core {

struct TurnPivot {
    glm::dvec3 at{0.0};    // as the rest of the plan puts the body, before its turn
    std::uint8_t feet = 0; // the feet it stands on: bit 1 left, 2 right; 0 in the air
};

struct TurnPlanInput {
    const WeightSource* source = nullptr;
    const Score* sourceNotation = nullptr;
    const Score* edited = nullptr;
    std::int64_t first = 0, end = 0; // the window's frames
    // Where a turn in the column stands at a frame, as the rest of the plan puts the body; a
    // foot it stands on, at the share of the way from its ankle to its tip given per foot.
    std::function<TurnPivot(Side column, std::int64_t frame, const std::array<float, 2>& shares)>
        pivot;
    // The feet on the floor at a frame (bit 1 left, 2 right).
    std::function<std::uint8_t(std::int64_t frame)> onFloor;
};

struct TurnPlan {
    std::vector<BodyTurn> turns; // per window frame; empty: the turn signs are the same
    // Per window frame: the feet turning ones pivot on (bits 1 left, 2 right; 4: on neither,
    // the feet stay where they stand; 8: on both, each swivelling in place).
    std::vector<std::uint8_t> pivots;
};

TurnPlan planTurns(const TurnPlanInput& input);

} // namespace kg::core
