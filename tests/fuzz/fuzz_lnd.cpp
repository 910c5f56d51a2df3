// The score reader on any bytes: never a crash; what it accepts saves and loads back the same.

#include "notation/lndfile.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace kg::core;
    Result<Score> score =
        loadScoreText(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.lnd");
    if (!score)
        return 0;
    Result<Score> again = loadScoreText(scoreText(*score), "again.lnd");
    if (!again || !(*again == *score))
        std::abort();
    return 0;
}
