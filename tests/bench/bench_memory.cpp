// Peak memory of reading one BVH file, as a ratio to the size of its frames as doubles.
// usage: kg_bench_memory FILE.bvh

#include "bvh/bvhreader.h"

#include <cstdio>
#include <sys/resource.h>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: kg_bench_memory FILE.bvh\n");
        return 1;
    }
    rusage before{};
    getrusage(RUSAGE_SELF, &before);
    kg::core::Result<kg::core::Clip> clip = kg::core::readBvhFile(argv[1]);
    if (!clip) {
        std::fprintf(stderr, "%s\n", clip.error().format("error").c_str());
        return 2;
    }
    rusage after{};
    getrusage(RUSAGE_SELF, &after);
    const double framesMb = static_cast<double>(clip->frames.size() * sizeof(double)) / (1 << 20);
    const double peakMb = static_cast<double>(after.ru_maxrss) / 1024.0; // ru_maxrss is in KiB
    const double startMb = static_cast<double>(before.ru_maxrss) / 1024.0;
    std::printf("frames as doubles: %.1f MiB\npeak RSS: %.1f MiB (%.1f MiB before reading)\nratio "
                "peak/frames: %.3f\n",
                framesMb, peakMb, startMb, peakMb / framesMb);
    return 0;
}
