#include "notation/scoreclipboard.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <set>

namespace kg::core {

std::vector<CopiedSymbol> copySymbols(const Score& score, const std::vector<SymbolRef>& symbols) {
    std::vector<std::pair<const Symbol*, ColumnKey>> found;
    for (const SymbolRef& ref : symbols)
        if (const ScoreColumn* column = score.column(ref.column))
            if (const Symbol* s = findSymbol(*column, ref.id))
                found.emplace_back(s, ref.column);
    std::sort(found.begin(), found.end(),
              [](const auto& a, const auto& b) { return a.first->start < b.first->start; });
    std::vector<CopiedSymbol> copied;
    for (const auto& [s, key] : found)
        copied.push_back({key, s->start - found.front().first->start, s->duration, s->value});
    return copied;
}

std::vector<Edit> clearEdits(const Score& score, const ColumnKey& key, std::int64_t begin,
                             std::int64_t end) {
    std::vector<Edit> edits;
    const ScoreColumn* column = score.column(key);
    if (!column)
        return edits;
    for (const Symbol& s : column->symbols) {
        if (s.end() <= begin || s.start >= end)
            continue;
        if (s.start >= begin && s.end() <= end)
            edits.push_back(DeleteEdit{key, s.id});
        else if (s.start < begin) // reaches in from before: keep the part before
            edits.push_back(ResizeEdit{key, s.id, s.start, begin - s.start});
        else // reaches out after: keep the part after
            edits.push_back(ResizeEdit{key, s.id, end, s.end() - end});
    }
    return edits;
}

namespace {

Error refuse(const std::string& message) {
    return Error{.code = ErrorCode::Invalid, .message = message};
}

} // namespace

Result<std::vector<Edit>> pasteEdits(const Score& score, const std::vector<CopiedSymbol>& copied,
                                     std::int64_t tick, std::optional<ColumnKey> target) {
    if (copied.empty())
        return refuse("there is nothing to paste");
    std::set<ColumnKey> from;
    for (const CopiedSymbol& c : copied)
        from.insert(c.column);
    if (target && from.size() == 1) {
        if (target->side != from.begin()->side)
            return refuse("symbols of the " + columnKeyText(*from.begin()) +
                          " column paste only into columns of the same side, not " +
                          columnKeyText(*target));
    } else {
        target.reset();
    }
    // Clip each symbol to the motion, then clear what lies under it and insert.
    std::vector<Edit> edits;
    std::vector<InsertEdit> inserts;
    for (const CopiedSymbol& c : copied) {
        const ColumnKey key = target ? *target : c.column;
        if (!score.column(key))
            return refuse("the score has no column " + columnKeyText(key));
        const std::int64_t start = tick + c.offset;
        const std::int64_t end = std::min(start + c.duration, score.endTick());
        if (start < 0 || start >= end)
            continue;
        inserts.push_back({key, Symbol{0, start, end - start, c.value, std::nullopt}});
    }
    if (inserts.empty())
        return refuse("the paste lies after the end of the motion");
    // Each receiving column is cleared over the whole span it receives, gaps included.
    std::map<ColumnKey, std::pair<std::int64_t, std::int64_t>> spans;
    for (const InsertEdit& insert : inserts) {
        auto [it, fresh] =
            spans.try_emplace(insert.column, insert.symbol.start, insert.symbol.end());
        it->second.first = std::min(it->second.first, insert.symbol.start);
        it->second.second = std::max(it->second.second, insert.symbol.end());
    }
    for (const auto& [key, span] : spans) {
        std::vector<Edit> clear = clearEdits(score, key, span.first, span.second);
        edits.insert(edits.end(), clear.begin(), clear.end());
    }
    edits.insert(edits.end(), inserts.begin(), inserts.end());
    return edits;
}

std::string copiedText(const std::vector<CopiedSymbol>& copied) {
    nlohmann::json symbols = nlohmann::json::array();
    for (const CopiedSymbol& c : copied)
        symbols.push_back({{"column", columnKeyText(c.column)},
                           {"offset", c.offset},
                           {"duration", c.duration},
                           {"value", valueText(c.value)}});
    return nlohmann::json{{"format", "kinetograph-symbols"}, {"symbols", symbols}}.dump();
}

std::optional<std::vector<CopiedSymbol>> parseCopiedText(std::string_view text) {
    const nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
    if (!json.is_object() || json.value("format", "") != "kinetograph-symbols" ||
        !json.contains("symbols") || !json["symbols"].is_array())
        return std::nullopt;
    std::vector<CopiedSymbol> copied;
    for (const nlohmann::json& s : json["symbols"]) {
        if (!s.is_object() || !s.contains("column") || !s["column"].is_string() ||
            !s.contains("value") || !s["value"].is_string() || !s.contains("offset") ||
            !s["offset"].is_number_integer() || !s.contains("duration") ||
            !s["duration"].is_number_integer())
            return std::nullopt;
        const auto column = parseColumnKey(s["column"].get<std::string>());
        const auto value = parseValue(s["value"].get<std::string>());
        const auto offset = s["offset"].get<std::int64_t>();
        const auto duration = s["duration"].get<std::int64_t>();
        if (!column || !value || offset < 0 || duration <= 0)
            return std::nullopt;
        copied.push_back({*column, offset, duration, *value});
    }
    return copied;
}

} // namespace kg::core
