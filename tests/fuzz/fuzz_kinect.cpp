// The Kinect CSV reader on any bytes: never a crash; an accepted capture rebuilds into a clip
// that compiles and writes and reads back as BVH.

#include "bvh/bvhreader.h"
#include "bvh/bvhwriter.h"
#include "bvh/skeleton.h"
#include "capture/kinectcsv.h"
#include "capture/positionskeleton.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace kg::core;
    Result<PositionCapture> capture =
        readKinectCsvText(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    if (!capture || capture->frameCount > 100000)
        return 0;
    const Clip clip = clipFromPositions(*capture);
    if (!compileSkeleton(clip) || !readBvhText(writeBvhText(clip), "fuzz.bvh"))
        std::abort();
    return 0;
}
