// The BVH reader on any bytes: never a crash; what it accepts writes and reads back the same.

#include "bvh/bvhreader.h"
#include "bvh/bvhwriter.h"
#include "bvh/skeleton.h"
#include "kinematics/forwardkinematics.h"
#include "mapping/mappingsuggest.h"

#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace kg::core;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    Result<Clip> clip = readBvhText(text, "fuzz.bvh");
    if (!clip)
        return 0;
    Result<Clip> again = readBvhText(writeBvhText(*clip), "again.bvh");
    if (!again || !sameContent(*clip, *again))
        std::abort(); // writing what was read must give it back
    Result<Skeleton> skeleton = compileSkeleton(*clip);
    if (!skeleton)
        std::abort(); // a clip the reader accepts always compiles
    if (clip->frameCount > 0) {
        std::vector<glm::dvec3> positions(skeleton->size());
        std::vector<glm::dmat3> rotations(skeleton->size());
        if (!ForwardKinematicsJob{
                &*skeleton, {clip->frame(0), clip->channelCount()}, positions, rotations}
                 .run())
            std::abort();
    }
    (void)suggestMapping(*clip);
    return 0;
}
