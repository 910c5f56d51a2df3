#pragma once
// The operations on a score that the editor and the command-line tool share. Each one checks
// that it can apply (the symbol exists, symbols of a column never overlap, everything stays
// inside the motion) and returns the edit that undoes it; a refused edit changes nothing.

#include "notation/score.h"

#include <variant>

namespace kg::core {

struct SetValueEdit {
    ColumnKey column;
    std::uint64_t id = 0;
    SymbolValue value;
};
struct MoveEdit { // shift in time by `delta` ticks (signed)
    ColumnKey column;
    std::uint64_t id = 0;
    std::int64_t delta = 0;
};
struct ResizeEdit { // new start and duration (dragging either edge)
    ColumnKey column;
    std::uint64_t id = 0;
    std::int64_t start = 0;
    std::int64_t duration = 0;
};
struct InsertEdit { // symbol.id 0: the score gives it the next id
    ColumnKey column;
    Symbol symbol;
};
struct DeleteEdit {
    ColumnKey column;
    std::uint64_t id = 0;
};

using Edit = std::variant<SetValueEdit, MoveEdit, ResizeEdit, InsertEdit, DeleteEdit>;

// Applies `edit` to `score`; returns the inverse edit, or an ErrorCode::Invalid error (the score
// is then unchanged).
Result<Edit> applyEdit(Score& score, const Edit& edit);

// The column an edit touches and the tick range it changes (old and new spans together).
struct EditSpan {
    ColumnKey column;
    std::int64_t begin = 0;
    std::int64_t end = 0;
};
// Where `edit` would change `score` (call before applying it). Empty span when unknown.
EditSpan editSpan(const Score& score, const Edit& edit);

} // namespace kg::core
