#pragma once
// Joint positions from a Kinect v2 capture as the LabanotationSuite writes it (the seed's
// "position-data file"): one line per frame, a timestamp in 100-nanosecond ticks, then 25
// joints as x, y, z in metres (camera space: y up, z away from the sensor) and a tracking state
// (2 tracked, 1 inferred, 0 not tracked). Frames are put on an even time grid: missing frames
// are filled, and joints that were not tracked are filled from their tracked neighbours in
// time. Both are reported.

#include "bvh/clip.h"
#include "util/result.h"

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace kg::core {

inline constexpr std::size_t kKinectJoints = 25;

// The Kinect SDK's names of the 25 joints, in the file's order.
const std::array<std::string_view, kKinectJoints>& kinectJointNames();

struct PositionCapture {
    double frameTime = 0;              // seconds between frames on the even grid
    std::size_t frameCount = 0;        // frames on the grid
    std::vector<glm::dvec3> positions; // frameCount * 25, metres, camera space
    std::size_t capturedFrames = 0;    // lines of the file
    std::size_t filledFrames = 0;      // grid frames no line was near (gaps in time)
    std::size_t inferredSamples = 0;   // joint samples the sensor marked as inferred
    std::size_t untrackedSamples = 0;  // joint samples not tracked, filled from neighbours
    std::size_t heldFootSamples = 0;   // foot samples that jumped beside a still ankle, held
    std::vector<Warning> warnings;     // what was filled, in words

    const glm::dvec3& at(std::size_t frame, std::size_t joint) const {
        return positions[frame * kKinectJoints + joint];
    }
};

Result<PositionCapture> readKinectCsvText(std::string_view text, const std::string& fileName);
Result<PositionCapture> readKinectCsvFile(const std::string& path);

} // namespace kg::core
