#pragma once
// Random edits of a score for property tests (undo, crash recovery): any of the five kinds, on
// any column, some of which the score must refuse.

#include "notation/scoreedit.h"

#include <random>

namespace kg::test {

// A random edit of the score as it is now (it may be refused: a move onto the end, say).
inline core::Edit randomEdit(const core::Score& score, std::mt19937& random) {
    using namespace core;
    auto pick = [&](std::size_t n) {
        return std::uniform_int_distribution<std::size_t>(0, n - 1)(random);
    };
    const ScoreColumn& column = score.columns[pick(score.columns.size())];
    const SymbolValue value{static_cast<Direction>(pick(9)), static_cast<Level>(pick(3))};
    const std::int64_t grid = score.settings.gridTicks();
    if (column.symbols.empty() || pick(6) == 0) { // insert into a gap, if there is one
        const std::int64_t at =
            static_cast<std::int64_t>(pick(static_cast<std::size_t>(score.endTick() / grid))) *
            grid;
        std::int64_t end = std::min(at + 2 * grid, score.endTick());
        for (const Symbol& s : column.symbols)
            if (s.start >= at)
                end = std::min(end, s.start);
        return InsertEdit{column.key,
                          Symbol{0, at, std::max<std::int64_t>(end - at, 1), value, {}}};
    }
    const Symbol& s = column.symbols[pick(column.symbols.size())];
    switch (pick(5)) {
    case 0:
        return SetValueEdit{column.key, s.id, value};
    case 1:
        return MoveEdit{column.key, s.id, (static_cast<std::int64_t>(pick(5)) - 2) * grid};
    case 2:
        return ResizeEdit{column.key, s.id, s.start,
                          std::max<std::int64_t>(grid, s.duration - grid)};
    case 3:
        return DeleteEdit{column.key, s.id};
    default:
        return SetValueEdit{column.key, s.id, SymbolValue{s.value.direction, value.level}};
    }
}

} // namespace kg::test
