#pragma once
// The bundled sample (1,200 frames at 120 fps: ten seconds) repeated `copies` times and written
// to `path`: a long capture for the editor's tests and benches, built rather than stored.

#include "bvh/bvhreader.h"
#include "bvh/bvhwriter.h"

#include <string>
#include <vector>

namespace kg::test {

inline bool writeTiledSample(int copies, const std::string& path) {
    core::Result<core::Clip> read =
        core::readBvhFile(std::string(KG_SOURCE_DIR) + "/resources/sample/kinetograph_sample.bvh");
    if (!read)
        return false;
    core::Clip clip = std::move(read).value();
    const std::vector<double> once = clip.frames;
    for (int i = 1; i < copies; ++i)
        clip.frames.insert(clip.frames.end(), once.begin(), once.end());
    clip.frameCount *= static_cast<std::size_t>(copies);
    return core::writeBvhFile(clip, path).ok();
}

} // namespace kg::test
