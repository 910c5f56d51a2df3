// kg-make-sample OUT.bvh: writes the bundled sample motion. A test checks that the file in
// resources/ is exactly what this program writes.

#include "choreography.h"

#include "bvh/bvhwriter.h"

#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: kg-make-sample OUT.bvh\n");
        return 1;
    }
    kg::core::Status written = kg::core::writeBvhFile(kg::samplegen::makeSampleClip(), argv[1]);
    if (!written) {
        std::fprintf(stderr, "%s\n", written.error().format("error").c_str());
        return 2;
    }
    return 0;
}
