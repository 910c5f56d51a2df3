#include "capture/kinectcsv.h"

#include "bvh/linereader.h"
#include "util/atomicfile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

namespace kg::core {

const std::array<std::string_view, kKinectJoints>& kinectJointNames() {
    static const std::array<std::string_view, kKinectJoints> names = {
        "SpineBase",     "SpineMid",    "Neck",      "Head",          "ShoulderLeft",
        "ElbowLeft",     "WristLeft",   "HandLeft",  "ShoulderRight", "ElbowRight",
        "WristRight",    "HandRight",   "HipLeft",   "KneeLeft",      "AnkleLeft",
        "FootLeft",      "HipRight",    "KneeRight", "AnkleRight",    "FootRight",
        "SpineShoulder", "HandTipLeft", "ThumbLeft", "HandTipRight",  "ThumbRight"};
    return names;
}

namespace {

constexpr std::size_t kFields = 1 + 4 * kKinectJoints;
constexpr double kTicksPerSecond = 1e7;
constexpr double kLongestGapSeconds = 10;
constexpr double kFarthestMetres = 1e4;

struct CapturedFrame {
    std::int64_t time = 0;
    std::array<glm::dvec3, kKinectJoints> position{};
    std::array<std::uint8_t, kKinectJoints> state{};
};

std::string_view trimmed(std::string_view text) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t'))
        text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t'))
        text.remove_suffix(1);
    return text;
}

// Field `field` of a line (0: the timestamp; then x, y, z and state of each joint) into `frame`.
Status parseField(std::string_view text, std::size_t field, int lineNumber, int column,
                  const std::string& file, CapturedFrame& frame) {
    const char* begin = text.data();
    const char* end = begin + text.size();
    const std::size_t joint = (field - 1) / 4, part = (field - 1) % 4;
    const bool good = !text.empty();
    if (field == 0) {
        auto [stop, ec] = std::from_chars(begin, end, frame.time);
        if (!good || ec != std::errc() || stop != end)
            return syntaxError(file, lineNumber, column,
                               "the timestamp '" + std::string(text) + "' is not a whole number");
        return Done{};
    }
    const std::string jointName(kinectJointNames()[joint]);
    if (part == 3) {
        int state = -1;
        auto [stop, ec] = std::from_chars(begin, end, state);
        if (!good || ec != std::errc() || stop != end || state < 0 || state > 2)
            return syntaxError(file, lineNumber, column,
                               "the tracking state of " + jointName + " must be 0, 1 or 2, not '" +
                                   std::string(text) + "'");
        frame.state[joint] = static_cast<std::uint8_t>(state);
        return Done{};
    }
    double value = 0;
    auto [stop, ec] = std::from_chars(begin, end, value);
    if (!good || ec != std::errc() || stop != end || !std::isfinite(value))
        return syntaxError(file, lineNumber, column,
                           "the coordinate '" + std::string(text) + "' of " + jointName +
                               " is not a number");
    if (std::fabs(value) > kFarthestMetres) // beyond any room: a broken file
        return syntaxError(file, lineNumber, column,
                           "the coordinate '" + std::string(text) + "' of " + jointName +
                               " is out of range (metres, at most 10000 from the sensor)");
    frame.position[joint][static_cast<int>(part)] = value;
    return Done{};
}

// One line: a timestamp and 25 joints (x, y, z, state); a trailing comma is allowed.
Result<CapturedFrame> parseLine(std::string_view line, int lineNumber, const std::string& file) {
    CapturedFrame frame;
    std::size_t field = 0, at = 0;
    while (at <= line.size()) {
        std::size_t comma = line.find(',', at);
        if (comma == std::string_view::npos)
            comma = line.size();
        const std::string_view text = trimmed(line.substr(at, comma - at));
        const int column = static_cast<int>(at) + 1;
        const bool last = comma == line.size();
        if (text.empty() && last && field == kFields)
            break; // the trailing comma the suite writes
        if (field >= kFields)
            return syntaxError(file, lineNumber, column,
                               "more than " + std::to_string(kFields) +
                                   " values (a timestamp and 25 joints of x, y, z and a state)");
        if (Status parsed = parseField(text, field, lineNumber, column, file, frame); !parsed)
            return parsed.error();
        ++field;
        if (last)
            break;
        at = comma + 1;
    }
    if (field < kFields)
        return syntaxError(
            file, lineNumber, static_cast<int>(line.size()) + 1,
            "expected " + std::to_string(kFields) +
                " values (a timestamp and 25 joints of x, y, z and a state), found " +
                std::to_string(field));
    return frame;
}

// Joints not tracked in a frame take the position interpolated in time between that joint's
// tracked frames before and after (the nearest one at either end).
Status fillUntracked(std::vector<CapturedFrame>& frames, PositionCapture& out,
                     const std::string& file) {
    for (std::size_t j = 0; j < kKinectJoints; ++j) {
        std::vector<std::size_t> tracked;
        for (std::size_t f = 0; f < frames.size(); ++f) {
            if (frames[f].state[j] != 0)
                tracked.push_back(f);
            out.inferredSamples += frames[f].state[j] == 1 ? 1 : 0;
        }
        if (tracked.empty())
            return Error{.code = ErrorCode::Value,
                         .message =
                             std::string(kinectJointNames()[j]) + " is not tracked in any frame",
                         .file = file};
        std::size_t next = 0;
        for (std::size_t f = 0; f < frames.size(); ++f) {
            while (next < tracked.size() && tracked[next] < f)
                ++next;
            if (frames[f].state[j] != 0)
                continue;
            ++out.untrackedSamples;
            const std::size_t after = tracked[std::min(next, tracked.size() - 1)];
            const std::size_t before = next > 0 ? tracked[next - 1] : after;
            const double span = static_cast<double>(frames[after].time - frames[before].time);
            const double t =
                span > 0 ? static_cast<double>(frames[f].time - frames[before].time) / span : 0.0;
            frames[f].position[j] = frames[before].position[j] +
                                    t * (frames[after].position[j] - frames[before].position[j]);
        }
    }
    return Done{};
}

// The sensor's foot joint (the toe) snaps between two estimates for runs of frames while the
// ankle stands still, marked tracked throughout (docs/capture.md): a foot sample that leaves
// its place beside the ankle by more than kFootSnap while the ankle has moved less than
// kAnkleStill since the last sample kept is held at the offset kept. A foot that moves with its
// ankle (a step) is kept as it comes.
constexpr double kFootSnap = 0.03;   // metres
constexpr double kAnkleStill = 0.02; // metres

void holdSnappingFeet(std::vector<CapturedFrame>& frames, PositionCapture& out) {
    constexpr std::size_t kAnkle[2] = {14, 18}, kFoot[2] = {15, 19}; // left, right
    for (int side = 0; side < 2; ++side) {
        const std::size_t ankle = kAnkle[side], foot = kFoot[side];
        glm::dvec3 kept = frames[0].position[foot] - frames[0].position[ankle];
        glm::dvec3 keptAnkle = frames[0].position[ankle];
        for (std::size_t f = 1; f < frames.size(); ++f) {
            const glm::dvec3 a = frames[f].position[ankle];
            const glm::dvec3 offset = frames[f].position[foot] - a;
            if (glm::distance(offset, kept) > kFootSnap &&
                glm::distance(a, keptAnkle) < kAnkleStill) {
                frames[f].position[foot] = a + kept;
                ++out.heldFootSamples;
                continue;
            }
            kept = offset;
            keptAnkle = a;
        }
    }
}

// The time between frames: the mean of the spacings that are not gaps (the timestamps jitter by
// a few per cent around the sensor's 30 Hz; a gap is above 1.5 times the median).
double frameStep(const std::vector<double>& steps) {
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                     sorted.end());
    const double typical = sorted[sorted.size() / 2];
    double sum = 0;
    std::size_t count = 0;
    for (double s : steps)
        if (s <= 1.5 * typical) {
            sum += s;
            ++count;
        }
    return sum / static_cast<double>(count);
}

// Grid frame `g` (at time `t`) from the captured frames around it, `k` the one at or before.
void fillGridFrame(const std::vector<CapturedFrame>& frames, std::size_t k, double t, double step,
                   glm::dvec3* row, PositionCapture& out) {
    const CapturedFrame& a = frames[k];
    const CapturedFrame& b = frames[std::min(k + 1, frames.size() - 1)];
    const double da = t - static_cast<double>(a.time), db = static_cast<double>(b.time) - t;
    if (std::min(da, std::fabs(db)) > step / 2)
        ++out.filledFrames;
    if (da <= step / 4 || b.time == a.time) {
        std::copy(a.position.begin(), a.position.end(), row);
    } else if (std::fabs(db) <= step / 4) {
        std::copy(b.position.begin(), b.position.end(), row);
    } else {
        const double w = da / static_cast<double>(b.time - a.time);
        for (std::size_t j = 0; j < kKinectJoints; ++j)
            row[j] = a.position[j] + w * (b.position[j] - a.position[j]);
    }
}

// Says how many frames were filled in how many gaps, where any were.
void warnOfGaps(const std::vector<double>& steps, double step, PositionCapture& out) {
    if (out.filledFrames == 0)
        return;
    std::size_t gaps = 0;
    double longestGap = 0;
    for (double gap : steps)
        if (gap > 1.5 * step) {
            ++gaps;
            longestGap = std::max(longestGap, gap);
        }
    char text[160];
    std::snprintf(text, sizeof text,
                  "%zu frames filled in %zu gaps in time (the longest %.0f ms), so that "
                  "frames are %.1f ms apart",
                  out.filledFrames, gaps, longestGap / 1e4, step / 1e4);
    out.warnings.push_back({text, 0});
}

// The frames on an even grid at the capture's own spacing: a captured frame within a
// quarter step of a grid point is taken as it is, other grid points are interpolated.
Status resample(const std::vector<CapturedFrame>& frames, PositionCapture& out,
                const std::string& file) {
    std::vector<double> steps;
    for (std::size_t f = 1; f < frames.size(); ++f)
        steps.push_back(static_cast<double>(frames[f].time) -
                        static_cast<double>(frames[f - 1].time));
    const double step = frameStep(steps);
    out.frameTime = step / kTicksPerSecond;
    const double total =
        static_cast<double>(frames.back().time) - static_cast<double>(frames.front().time);
    const double gridFrames = std::round(total / step) + 1;
    if (gridFrames > 20.0 * static_cast<double>(frames.size()) + 100.0)
        return Error{.code = ErrorCode::Value,
                     .message = "the timestamps are too irregular for an even frame rate (" +
                                std::to_string(frames.size()) + " lines would need " +
                                std::to_string(static_cast<long long>(gridFrames)) + " frames)",
                     .file = file};
    out.frameCount = static_cast<std::size_t>(gridFrames);
    out.positions.resize(out.frameCount * kKinectJoints);
    std::size_t k = 0;
    for (std::size_t g = 0; g < out.frameCount; ++g) {
        const double t =
            std::min(static_cast<double>(frames.front().time) + static_cast<double>(g) * step,
                     static_cast<double>(frames.back().time));
        while (k + 2 < frames.size() && static_cast<double>(frames[k + 1].time) <= t)
            ++k;
        fillGridFrame(frames, k, t, step, out.positions.data() + g * kKinectJoints, out);
    }
    warnOfGaps(steps, step, out);
    return Done{};
}

} // namespace

Result<PositionCapture> readKinectCsvText(std::string_view text, const std::string& fileName) {
    LineReader lines(text);
    std::vector<CapturedFrame> frames;
    std::string_view line;
    while (lines.next(line)) {
        if (line.find_first_not_of(" \t") == std::string_view::npos)
            continue;
        Result<CapturedFrame> frame = parseLine(line, lines.lineNumber(), fileName);
        if (!frame)
            return frame.error();
        if (!frames.empty() && frame->time <= frames.back().time)
            return syntaxError(fileName, lines.lineNumber(), 1,
                               "the timestamp " + std::to_string(frame->time) +
                                   " is not after the one before (" +
                                   std::to_string(frames.back().time) + ")");
        // In doubles: two far-apart 64-bit timestamps must not overflow their difference.
        if (!frames.empty() &&
            static_cast<double>(frame->time) - static_cast<double>(frames.back().time) >
                kLongestGapSeconds * kTicksPerSecond)
            return syntaxError(fileName, lines.lineNumber(), 1,
                               "the timestamp jumps more than " +
                                   std::to_string(static_cast<int>(kLongestGapSeconds)) +
                                   " s after the line before: a gap that long is not filled");
        frames.push_back(*frame);
    }
    if (frames.size() < 2)
        return Error{.code = ErrorCode::Structure,
                     .message = "a capture needs at least two frames, this one has " +
                                std::to_string(frames.size()),
                     .file = fileName,
                     .line = lines.lineNumber()};
    PositionCapture out;
    out.capturedFrames = frames.size();
    if (Status filled = fillUntracked(frames, out, fileName); !filled)
        return filled.error();
    holdSnappingFeet(frames, out);
    if (Status resampled = resample(frames, out, fileName); !resampled)
        return resampled.error();
    if (out.untrackedSamples > 0)
        out.warnings.push_back(
            {std::to_string(out.untrackedSamples) +
                 " joint samples not tracked, filled from the frames around them",
             0});
    if (out.inferredSamples > 0)
        out.warnings.push_back(
            {std::to_string(out.inferredSamples) + " joint samples inferred by the sensor", 0});
    if (out.heldFootSamples > 0)
        out.warnings.push_back({std::to_string(out.heldFootSamples) +
                                    " foot samples held beside a still ankle (the sensor's foot "
                                    "joint jumped)",
                                0});
    return out;
}

Result<PositionCapture> readKinectCsvFile(const std::string& path) {
    Result<std::string> text = readWholeFile(path);
    if (!text)
        return text.error();
    return readKinectCsvText(*text, path);
}

} // namespace kg::core
