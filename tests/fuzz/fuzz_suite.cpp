// The LabanotationSuite JSON score reader on any bytes: never a crash; an accepted score turns
// into symbols for a score.

#include "notation/suitescore.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace kg::core;
    Result<SuiteScore> suite = readSuiteScoreText(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
    if (!suite)
        return 0;
    Score score;
    score.source.frames = 300;
    score.source.frameTime = 1.0 / 30;
    score.settings.framesPerBeat = 15;
    for (const auto& [name, key] : suiteColumnNames())
        (void)suiteSymbols(*suite, key, score, score.endTick());
    return 0;
}
