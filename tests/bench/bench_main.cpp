#include "benchfiles.h"

#include "bvh/bvhwriter.h"
#include "util/atomicfile.h"

#include <benchmark/benchmark.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace kg::bench {

std::string ladderPath() {
    return sharedBvhPath("cmu31_01_03_ladder_large.bvh");
}

std::string sharedBvhPath(const std::string& name) {
    std::string path = std::string(KG_SHARED_DIR) + "/bvh/" + name;
    if (!std::filesystem::exists(path)) {
        std::fprintf(stderr, "kg_bench: %s is missing (set KG_SHARED_DIR)\n", path.c_str());
        std::exit(2);
    }
    return path;
}

std::string largeFilePath(int megabytes) {
    std::string path = (std::filesystem::temp_directory_path() /
                        ("kg-bench-" + std::to_string(megabytes) + "mb.bvh"))
                           .string();
    if (std::filesystem::exists(path))
        return path;
    std::string text = core::readWholeFile(ladderPath()).value();
    std::size_t motion = text.find("MOTION");
    std::size_t data = text.find('\n', text.find("Frame Time")) + 1;
    std::string frames = text.substr(data);
    if (!frames.empty() && frames.back() != '\n')
        frames += '\n';
    std::size_t copies = (static_cast<std::size_t>(megabytes) << 20) / frames.size() + 1;
    std::size_t lines = 0;
    for (char c : frames)
        lines += c == '\n' ? 1 : 0;
    std::string out = text.substr(0, motion) + "MOTION\nFrames: " + std::to_string(lines * copies) +
                      "\nFrame Time: .0083333\n";
    out.reserve(out.size() + frames.size() * copies);
    for (std::size_t i = 0; i < copies; ++i)
        out += frames;
    (void)core::writeFileAtomically(path, out).ok();
    return path;
}

} // namespace kg::bench

BENCHMARK_MAIN();
