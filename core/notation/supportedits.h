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
// notated back); nothing is applied here.
Result<std::vector<Edit>> editsKeepingWeight(const Score& score, const Edit& edit);

// Applies `edit` as editsKeepingWeight expands it; the inverses in the order to undo them (last
// applied first). On a refusal the score is unchanged.
Result<std::vector<Edit>> applyKeepingWeight(Score& score, const Edit& edit);

} // namespace kg::core
