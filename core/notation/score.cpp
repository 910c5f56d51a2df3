#include "notation/score.h"

#include <algorithm>
#include <cstdio>

namespace kg::core {

ScoreColumn* Score::column(const ColumnKey& key) {
    for (ScoreColumn& c : columns)
        if (c.key == key)
            return &c;
    return nullptr;
}

const ScoreColumn* Score::column(const ColumnKey& key) const {
    return const_cast<Score*>(this)->column(key);
}

std::size_t Score::symbolCount() const {
    std::size_t count = 0;
    for (const ScoreColumn& c : columns)
        count += c.symbols.size();
    return count;
}

const Symbol* symbolAt(const ScoreColumn& column, std::int64_t tick) {
    auto it = std::upper_bound(column.symbols.begin(), column.symbols.end(), tick,
                               [](std::int64_t t, const Symbol& s) { return t < s.start; });
    if (it == column.symbols.begin())
        return nullptr;
    --it;
    return tick < it->end() ? &*it : nullptr;
}

std::span<const Symbol> symbolsOver(const ScoreColumn& column, std::int64_t from, std::int64_t to) {
    const std::vector<Symbol>& all = column.symbols;
    const auto first = std::partition_point(all.begin(), all.end(),
                                            [&](const Symbol& s) { return s.end() <= from; });
    const auto last =
        std::partition_point(first, all.end(), [&](const Symbol& s) { return s.start < to; });
    return {first, last};
}

const Symbol* findSymbol(const ScoreColumn& column, std::uint64_t id) {
    for (const Symbol& s : column.symbols)
        if (s.id == id)
            return &s;
    return nullptr;
}

Score withSourceSymbols(Score notated, const Score& source) {
    std::uint64_t nextId = source.nextId;
    for (ScoreColumn& column : notated.columns) {
        const ScoreColumn* original = source.column(column.key);
        for (Symbol& s : column.symbols) {
            const Symbol* same = original ? symbolAt(*original, s.start) : nullptr;
            if (same && sameWriting(*same, s)) {
                s = *same;
            } else {
                s.id = nextId++;
                s.source.reset();
            }
        }
    }
    notated.nextId = nextId;
    return notated;
}

} // namespace kg::core
