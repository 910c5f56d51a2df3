#include "capture/motionfile.h"

#include "capture/kinectcsv.h"
#include "capture/positionskeleton.h"

#include <algorithm>
#include <cctype>

namespace kg::core {

bool isPositionCapturePath(const std::string& path) {
    if (path.size() < 4)
        return false;
    std::string tail = path.substr(path.size() - 4);
    std::transform(tail.begin(), tail.end(), tail.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return tail == ".csv";
}

Result<Clip> readMotionText(std::string_view text, const std::string& path,
                            const BvhReadOptions& options) {
    if (!isPositionCapturePath(path))
        return readBvhText(text, path, options);
    Result<PositionCapture> capture = readKinectCsvText(text, path);
    if (!capture)
        return capture.error();
    return clipFromPositions(*capture);
}

Result<Clip> readMotionFile(const std::string& path, const BvhReadOptions& options) {
    if (!isPositionCapturePath(path))
        return readBvhFile(path, options);
    Result<PositionCapture> capture = readKinectCsvFile(path);
    if (!capture)
        return capture.error();
    return clipFromPositions(*capture);
}

} // namespace kg::core
