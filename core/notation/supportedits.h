#pragma once
// Edits that keep the weight consistent (docs/supports.md section 1): while a leg carries weight
// its gesture columns are empty. A gesture written where the leg supports frees that leg: its
// supports there are cut, and that needs the other foot on the floor throughout (else the edit
// is refused, saying so). A support written where the leg has gestures empties those.

#include "notation/scoreedit.h"

#include <vector>

namespace kg::core {

// The edits that carry out `edit` on `score` with the weight kept consistent: the cuts of the
// supports (or gestures) it displaces, then `edit` itself. `{edit}` when nothing is displaced.
// Fails (ErrorCode::Invalid) when a gesture would free a leg while the other foot is off the
// floor, or across a turn on both feet, and when a step would last past the other foot's next
// step or land inside it (a step ends at the next touch-down of either foot, so it could not be
// notated back); nothing is applied here. A step moved, or its start dragged, moves its touch-down
// (retimeStep below) rather than being refused.
Result<std::vector<Edit>> editsKeepingWeight(const Score& score, const Edit& edit);

// A step's touch-down moved to `start` (the step moved, or its start dragged; `end` is the end
// the edit gives it) keeps the weight on a foot throughout, as the notation reads steps (until
// the next touch-down of either foot): the other foot's step it now lands inside ends there; the
// other foot's step that ended where it landed before lasts until it lands now; a moved step
// (`moved`) still ends at the other foot's touch-down it ended at, and no step lasts past the
// other foot's next touch-down. `otherFoot` holds the other foot's edits (to apply first), `end`
// the step's end. Nullopt when `id` is not a step of a foot's column or its start stays; fails
// when the touch-down would pass one of the other foot's.
struct StepRetiming {
    std::vector<Edit> otherFoot;
    std::int64_t end = 0;
};
Result<std::optional<StepRetiming>> retimeStep(const Score& score, const ColumnKey& column,
                                               std::uint64_t id, std::int64_t start,
                                               std::int64_t end, bool moved);

// Applies `edit` as editsKeepingWeight expands it; the inverses in the order to undo them (last
// applied first). On a refusal the score is unchanged.
Result<std::vector<Edit>> applyKeepingWeight(Score& score, const Edit& edit);

} // namespace kg::core
