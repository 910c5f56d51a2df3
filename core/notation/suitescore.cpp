#include "notation/suitescore.h"

#include "util/atomicfile.h"
#include "util/json.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>

namespace kg::core {

const std::vector<std::pair<std::string_view, ColumnKey>>& suiteColumnNames() {
    static const std::vector<std::pair<std::string_view, ColumnKey>> names = {
        {"head", {Side::Centre, BodyPart::Head}},
        {"right elbow", {Side::Right, BodyPart::UpperArm}},
        {"right wrist", {Side::Right, BodyPart::LowerArm}},
        {"left elbow", {Side::Left, BodyPart::UpperArm}},
        {"left wrist", {Side::Left, BodyPart::LowerArm}}};
    return names;
}

namespace {

using nlohmann::json;

const std::pair<std::string_view, Direction> kDirections[] = {
    {"Place", Direction::Place},
    {"Forward", Direction::Forward},
    {"Backward", Direction::Backward},
    {"Left", Direction::Left},
    {"Right", Direction::Right},
    {"Left Forward", Direction::LeftForward},
    {"Right Forward", Direction::RightForward},
    {"Left Backward", Direction::LeftBackward},
    {"Right Backward", Direction::RightBackward}};
const std::pair<std::string_view, Level> kLevels[] = {
    {"High", Level::High}, {"Normal", Level::Middle}, {"Low", Level::Low}};

// ["Right Forward", "High"]
std::optional<SymbolValue> valueFromJson(const json& pair) {
    if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string())
        return std::nullopt;
    SymbolValue value;
    bool direction = false, level = false;
    for (const auto& [name, d] : kDirections)
        if (pair[0] == name) {
            value.direction = d;
            direction = true;
        }
    for (const auto& [name, l] : kLevels)
        if (pair[1] == name) {
            value.level = l;
            level = true;
        }
    return direction && level ? std::optional(value) : std::nullopt;
}

json valueJson(const SymbolValue& value) {
    std::string_view direction, level;
    for (const auto& [name, d] : kDirections)
        if (d == value.direction)
            direction = name;
    for (const auto& [name, l] : kLevels)
        if (l == value.level)
            level = name;
    return json::array({std::string(direction), std::string(level)});
}

// Its times are strings of a decimal number of milliseconds ("67", "34.0").
std::optional<double> milliseconds(const json& keyframe) {
    auto it = keyframe.find("start time");
    if (it == keyframe.end() || !it->is_array() || it->empty() || !(*it)[0].is_string())
        return std::nullopt;
    const std::string text = (*it)[0].get<std::string>();
    double ms = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), ms);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(ms) || ms < 0)
        return std::nullopt;
    return ms;
}

// Keeps each keyframe out of the parse as it ends, in file order (the keys may repeat).
struct KeyframeCollector {
    std::string name;
    std::vector<std::pair<std::string, json>> keyframes;
    bool operator()(int depth, json::parse_event_t event, json& parsed) {
        if (event == json::parse_event_t::key && depth == 1 && name.empty())
            name = parsed.get<std::string>();
        if (event == json::parse_event_t::key && depth == 2)
            keyframes.push_back({parsed.get<std::string>(), json()});
        if (event == json::parse_event_t::object_end && depth == 2 && !keyframes.empty()) {
            keyframes.back().second = std::move(parsed);
            return false;
        }
        return true;
    }
};

Result<SuiteScore> readCollected(const json& root, KeyframeCollector& collected,
                                 const std::string& file) {
    if (!root.is_object() || root.size() != 1 || collected.name.empty())
        return jsonError(file, "", "must be an object with one member, the gesture's keyframes");
    SuiteScore suite;
    suite.name = collected.name;
    for (std::size_t i = 0; i < collected.keyframes.size(); ++i) {
        const auto& [key, keyframe] = collected.keyframes[i];
        const std::string at =
            "/" + suite.name + "/" + key + " (keyframe " + std::to_string(i) + ")";
        if (!keyframe.is_object())
            return jsonError(file, at, "must be an object");
        SuiteKeyframe out;
        const std::optional<double> ms = milliseconds(keyframe);
        if (!ms)
            return jsonError(file, at + "/start time",
                             "must be [\"milliseconds\"] with a number of milliseconds");
        out.milliseconds = *ms;
        if (!suite.keyframes.empty() && *ms < suite.keyframes.back().milliseconds)
            return jsonError(file, at + "/start time", "is before the keyframe before it");
        for (const auto& [name, column] : suiteColumnNames()) {
            auto it = keyframe.find(std::string(name));
            if (it == keyframe.end())
                continue;
            const std::optional<SymbolValue> value = valueFromJson(*it);
            if (!value)
                return jsonError(file, at + "/" + std::string(name),
                                 "must be [direction, level], such as [\"Right Forward\", "
                                 "\"High\"]");
            out.values.push_back({column, *value});
        }
        suite.keyframes.push_back(std::move(out));
    }
    if (suite.keyframes.empty())
        return jsonError(file, "/" + suite.name, "has no keyframes");
    return suite;
}

// Ticks at `ms` milliseconds, within [0, 2^52] (a time far past any score's end, or not a number,
// would round to a tick no integer holds: the fuzzer's "start time" of 5e22 ms).
std::int64_t tickOf(double ms, const Score& score) {
    const double beats =
        ms / 1000.0 / (score.source.frameTime * static_cast<double>(score.settings.framesPerBeat));
    const double ticks = beats * static_cast<double>(kTicksPerBeat);
    if (!(ticks > 0.0))
        return 0;
    return static_cast<std::int64_t>(std::llround(std::min(ticks, 0x1p52)));
}

double millisecondsOf(std::int64_t tick, const Score& score) {
    return static_cast<double>(tick) / static_cast<double>(kTicksPerBeat) *
           static_cast<double>(score.settings.framesPerBeat) * score.source.frameTime * 1000.0;
}

} // namespace

Result<SuiteScore> readSuiteScoreText(std::string_view text, const std::string& file) {
    KeyframeCollector collected;
    Result<json> root = parseJson(text, file, std::ref(collected));
    if (!root)
        return root.error();
    return readCollected(*root, collected, file);
}

Result<SuiteScore> readSuiteScoreFile(const std::string& path) {
    Result<std::string> text = readWholeFile(path);
    if (!text)
        return text.error();
    return readSuiteScoreText(*text, path);
}

std::vector<Symbol> suiteSymbols(const SuiteScore& suite, const ColumnKey& key, const Score& score,
                                 std::int64_t endTick) {
    std::vector<Symbol> out;
    for (std::size_t i = 0; i < suite.keyframes.size(); ++i) {
        auto it = std::find_if(suite.keyframes[i].values.begin(), suite.keyframes[i].values.end(),
                               [&](const auto& v) { return v.first == key; });
        if (it == suite.keyframes[i].values.end())
            continue;
        const std::int64_t start =
            out.empty() ? 0 : std::min(tickOf(suite.keyframes[i].milliseconds, score), endTick);
        if (!out.empty()) {
            out.back().duration = start - out.back().start;
            if (out.back().duration <= 0) // two keyframes on one tick: the later one counts
                out.pop_back();
        }
        if (!out.empty() && out.back().value == it->second)
            continue;
        out.push_back({0, start, 0, it->second, std::nullopt});
    }
    if (!out.empty())
        out.back().duration = endTick - out.back().start;
    if (!out.empty() && out.back().duration <= 0)
        out.pop_back();
    return out;
}

std::vector<Edit> suiteEdits(const SuiteScore& suite, const Score& score,
                             std::vector<ColumnKey>& missing) {
    std::vector<Edit> edits;
    for (const auto& [name, key] : suiteColumnNames()) {
        const std::vector<Symbol> symbols = suiteSymbols(suite, key, score, score.endTick());
        if (symbols.empty())
            continue;
        const ScoreColumn* column = score.column(key);
        if (!column) {
            missing.push_back(key);
            continue;
        }
        for (const Symbol& old : column->symbols)
            edits.push_back(DeleteEdit{key, old.id});
        for (const Symbol& s : symbols)
            edits.push_back(InsertEdit{key, s});
    }
    return edits;
}

std::vector<ColumnKey> applySuiteScore(const SuiteScore& suite, Score& score) {
    // Deletes of existing ids, then inserts into the emptied columns: none can be refused. Apply
    // them to a copy, so that the score is replaced only when all of them went through.
    std::vector<ColumnKey> missing;
    Score edited = score;
    for (const Edit& edit : suiteEdits(suite, score, missing))
        if (!applyEdit(edited, edit))
            return missing; // never expected: the score is left as it was
    score = std::move(edited);
    return missing;
}

std::string suiteScoreText(const Score& score, const std::string& name) {
    std::vector<std::int64_t> starts;
    for (const auto& [suiteName, key] : suiteColumnNames())
        if (const ScoreColumn* column = score.column(key))
            for (const Symbol& s : column->symbols)
                starts.push_back(s.start);
    std::sort(starts.begin(), starts.end());
    starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
    auto valueAt = [&](const ColumnKey& key, std::int64_t tick) {
        SymbolValue rest = key.part == BodyPart::Head
                               ? SymbolValue{Direction::Forward, Level::Middle}
                               : SymbolValue{Direction::Place, Level::Low};
        if (const ScoreColumn* column = score.column(key))
            for (const Symbol& s : column->symbols)
                if (s.start <= tick)
                    rest = s.value; // a gap holds the symbol before it (docs/rules.md section 5)
        return rest;
    };
    nlohmann::ordered_json keyframes = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < starts.size(); ++i) {
        const double ms = millisecondsOf(starts[i], score);
        const double duration =
            i + 1 < starts.size() ? millisecondsOf(starts[i + 1], score) - ms : -1.0;
        nlohmann::ordered_json keyframe;
        keyframe["start time"] = {std::to_string(std::llround(ms))};
        keyframe["duration"] = {std::to_string(std::llround(duration))};
        for (const auto& [suiteName, key] : suiteColumnNames())
            keyframe[std::string(suiteName)] = valueJson(valueAt(key, starts[i]));
        keyframe["rotation"] = {"ToLeft", "0"}; // the suite's "no rotation"
        keyframes["Position" + std::to_string(i)] = std::move(keyframe);
    }
    nlohmann::ordered_json root;
    root[name] = std::move(keyframes);
    return root.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

} // namespace kg::core
