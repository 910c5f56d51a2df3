#pragma once
// Copy and paste of symbols: what a copy holds (times relative to its first symbol) and the
// edits that paste it at a tick, into the columns it came from or into another column of the
// same side. Pasting replaces what lay under it: symbols inside the pasted span are deleted,
// symbols reaching into it are shortened.

#include "notation/scoreedit.h"

#include <optional>
#include <string>
#include <vector>

namespace kg::core {

struct CopiedSymbol {
    ColumnKey column;
    std::int64_t offset = 0; // ticks after the first copied symbol's start
    std::int64_t duration = 0;
    SymbolValue value;
    friend bool operator==(const CopiedSymbol&, const CopiedSymbol&) = default;
};

struct SymbolRef {
    ColumnKey column;
    std::uint64_t id = 0;
    friend bool operator==(const SymbolRef&, const SymbolRef&) = default;
    friend bool operator<(const SymbolRef& a, const SymbolRef& b) {
        return a.column < b.column || (a.column == b.column && a.id < b.id);
    }
};

// The symbols named (those that exist), in time order.
std::vector<CopiedSymbol> copySymbols(const Score& score, const std::vector<SymbolRef>& symbols);

// The edits that paste `copied` with its first symbol at `tick`. With `target`, symbols that all
// came from one column go to `target` instead (which must be on the same side, or the centre
// for centre columns). Parts past the end of the motion are cut off.
Result<std::vector<Edit>> pasteEdits(const Score& score, const std::vector<CopiedSymbol>& copied,
                                     std::int64_t tick, std::optional<ColumnKey> target);

// The edits that clear ticks [begin, end) of `column`: deletes and shortenings.
std::vector<Edit> clearEdits(const Score& score, const ColumnKey& column, std::int64_t begin,
                             std::int64_t end);

// The clipboard's text form (JSON) and back; nullopt for text that is not a copy of symbols.
std::string copiedText(const std::vector<CopiedSymbol>& copied);
std::optional<std::vector<CopiedSymbol>> parseCopiedText(std::string_view text);

} // namespace kg::core
