#pragma once
// Opening a motion of either kind: a BVH file, or a position capture (a Kinect v2 CSV, by its
// .csv extension) rebuilt into a clip. Everything after opening sees only the clip.

#include "bvh/bvhreader.h"

namespace kg::core {

// Whether `path` names a position capture (ends in .csv, any case).
bool isPositionCapturePath(const std::string& path);

Result<Clip> readMotionText(std::string_view text, const std::string& path,
                            const BvhReadOptions& options = {});
Result<Clip> readMotionFile(const std::string& path, const BvhReadOptions& options = {});

} // namespace kg::core
