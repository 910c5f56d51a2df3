#pragma once
// The JSON scores of Microsoft's LabanotationSuite (its robot player reads them): keyframes with
// a start time in milliseconds and a direction and level for the head and each arm's two
// segments. Its "elbow" is the upper arm (shoulder to elbow), its "wrist" the lower arm (elbow
// to wrist). Read in file order: its key numbers have gaps and its first two keyframes share the
// key "Position0", which a JSON object would lose.

#include "notation/score.h"
#include "notation/scoreedit.h"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace kg::core {

struct SuiteKeyframe {
    double milliseconds = 0;
    std::vector<std::pair<ColumnKey, SymbolValue>> values; // the columns it gives, in its order
};

struct SuiteScore {
    std::string name; // the gesture's name, the file's one top-level key
    std::vector<SuiteKeyframe> keyframes;
};

// The suite's names of the five columns it has ("right elbow" is R.upper_arm).
const std::vector<std::pair<std::string_view, ColumnKey>>& suiteColumnNames();

Result<SuiteScore> readSuiteScoreText(std::string_view text, const std::string& file);
Result<SuiteScore> readSuiteScoreFile(const std::string& path);

// The symbols of `key` a suite score gives: each keyframe's value from its time until the next
// keyframe's (the first from the start), the last until `endTick`; equal neighbours merged.
// Milliseconds become ticks with the score's frame time and frames per beat.
std::vector<Symbol> suiteSymbols(const SuiteScore& suite, const ColumnKey& key, const Score& score,
                                 std::int64_t endTick);

// The edits that replace the symbols of `score`'s columns by those the suite score gives (the
// score notated here from the same capture, so that synthesis turns the suite's notation into
// motion): each old symbol deleted, each new one inserted. The suite's columns that the score
// does not have go to `missing`.
std::vector<Edit> suiteEdits(const SuiteScore& suite, const Score& score,
                             std::vector<ColumnKey>& missing);
// The same edits applied to `score`; returns the columns it does not have.
std::vector<ColumnKey> applySuiteScore(const SuiteScore& suite, Score& score);

// The suite's JSON for `score`: a keyframe at every symbol start of any of the five columns,
// with every column's value there (a column the score lacks is written as the suite's rest:
// arms Place Low, head Forward Normal). Durations are the time to the next keyframe, -1 last.
std::string suiteScoreText(const Score& score, const std::string& name);

} // namespace kg::core
