// The MOTION section: the frame count, the frame time and the frame lines.

#include "bvh/bvhparse.h"

#include "util/memoryhint.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace kg::core::bvhparse {
namespace {

// The next line with something on it; false at the end of the input.
bool nextNonBlank(LineReader& lines, std::string_view& line) {
    while (lines.next(line))
        if (!trim(line).empty())
            return true;
    return false;
}

// Splits "Keyword: value" (any case, any blanks, the colon optional glued to either side).
// Returns false when the line does not start with the keyword words given.
bool splitField(std::string_view line, std::initializer_list<std::string_view> words,
                std::string_view& value, int& valueColumn) {
    std::size_t pos = 0;
    for (std::string_view word : words) {
        while (pos < line.size() && isBlank(line[pos]))
            ++pos;
        if (!startsWithIgnoringCase(line.substr(pos), word))
            return false;
        pos += word.size();
    }
    while (pos < line.size() && isBlank(line[pos]))
        ++pos;
    if (pos >= line.size() || line[pos] != ':')
        return false;
    ++pos;
    while (pos < line.size() && isBlank(line[pos]))
        ++pos;
    value = trim(line.substr(pos));
    valueColumn = static_cast<int>(pos) + 1;
    return true;
}

Status readFrameCount(LineReader& lines, const std::string& file, Clip& clip) {
    std::string_view line;
    if (!nextNonBlank(lines, line))
        return syntaxError(file, lines.lineNumber(), 1,
                           "unexpected end of file: expected 'Frames:'");
    std::string_view value;
    int column = 1;
    if (!splitField(line, {"Frames"}, value, column))
        return syntaxError(file, lines.lineNumber(), 1, "expected 'Frames:' after MOTION");
    if (value.empty())
        return syntaxError(file, lines.lineNumber(), column, "'Frames:' has no number");
    long long count = 0;
    auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), count);
    if (ec == std::errc::result_out_of_range)
        return syntaxError(file, lines.lineNumber(), column,
                           "the frame count '" + std::string(value) + "' is too large");
    if (ec != std::errc() || end != value.data() + value.size())
        return syntaxError(file, lines.lineNumber(), column,
                           "the frame count '" + std::string(value) + "' is not a whole number");
    if (count < 0)
        return syntaxError(file, lines.lineNumber(), column,
                           "the frame count " + std::string(value) + " is negative");
    clip.frameCount = static_cast<std::size_t>(count);
    return Done{};
}

Status readFrameTime(LineReader& lines, const std::string& file, Clip& clip) {
    std::string_view line;
    if (!nextNonBlank(lines, line))
        return syntaxError(file, lines.lineNumber(), 1,
                           "unexpected end of file: expected 'Frame Time:'");
    std::string_view value;
    int column = 1;
    if (!splitField(line, {"Frame", "Time"}, value, column))
        return syntaxError(file, lines.lineNumber(), 1, "expected 'Frame Time:' after 'Frames:'");
    double seconds = 0.0;
    auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), seconds);
    if (value.empty() || ec != std::errc() || end != value.data() + value.size())
        return syntaxError(file, lines.lineNumber(), column,
                           "the frame time '" + std::string(value) + "' is not a number");
    if (!std::isfinite(seconds) || seconds <= 0.0)
        return syntaxError(file, lines.lineNumber(), column,
                           "the frame time " + std::string(value) +
                               " must be a finite number above zero");
    clip.frameTimeText.assign(value);
    clip.frameTime = seconds;
    return Done{};
}

std::string_view tokenAt(std::string_view line, std::size_t pos) {
    std::size_t end = pos;
    while (end < line.size() && !isBlank(line[end]))
        ++end;
    return line.substr(pos, end - pos);
}

std::size_t countValues(std::string_view line) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < line.size();) {
        while (i < line.size() && isBlank(line[i]))
            ++i;
        if (i < line.size())
            ++count;
        while (i < line.size() && !isBlank(line[i]))
            ++i;
    }
    return count;
}

// Parses one frame line into out[0..expected). Checks the count and every value.
Status parseFrameLine(std::string_view line, std::size_t frame, int lineNumber,
                      const std::string& file, double* out, std::size_t expected) {
    const char* begin = line.data();
    const char* end = begin + line.size();
    const char* p = begin;
    std::size_t count = 0;
    auto column = [&](const char* at) { return static_cast<int>(at - begin) + 1; };
    auto countError = [&](const char* at) {
        return syntaxError(file, lineNumber, column(at),
                           "frame " + std::to_string(frame) + " has " +
                               std::to_string(countValues(line)) + " values, expected " +
                               std::to_string(expected));
    };
    for (;;) {
        while (p != end && isBlank(*p))
            ++p;
        if (p == end)
            break;
        if (count == expected)
            return countError(p);
        const char* start = p;
        if (*p == '+')
            ++p;
        auto [stop, ec] = std::from_chars(p, end, out[count]);
        auto token = [&] {
            return std::string(tokenAt(line, static_cast<std::size_t>(start - begin)));
        };
        if (ec == std::errc::result_out_of_range)
            return syntaxError(file, lineNumber, column(start),
                               "the value '" + token() + "' is out of range");
        if (ec != std::errc())
            return syntaxError(file, lineNumber, column(start),
                               "the value '" + token() + "' is not a number");
        if (stop != end && !isBlank(*stop)) {
            bool glued =
                *stop == '-' || *stop == '+' || *stop == '.' || (*stop >= '0' && *stop <= '9');
            return syntaxError(file, lineNumber, column(stop),
                               glued ? "numbers run together in '" + token() +
                                           "': a blank is missing before column " +
                                           std::to_string(column(stop))
                                     : "the value '" + token() + "' is not a number");
        }
        if (!std::isfinite(out[count]))
            return syntaxError(file, lineNumber, column(start),
                               "the value '" + token() + "' is not a finite number");
        ++count;
        p = stop;
    }
    if (count != expected)
        return countError(end);
    return Done{};
}

} // namespace

Status parseMotion(LineReader& lines, const std::string& file, Clip& clip,
                   const std::function<bool(double)>& progress) {
    if (Status s = readFrameCount(lines, file, clip); !s)
        return s;
    if (Status s = readFrameTime(lines, file, clip); !s)
        return s;
    const std::size_t channels = clip.channelCount();
    // Reserve no more than the bytes left could hold (a value takes at least 2 bytes), so a
    // hostile frame count cannot make us allocate.
    std::size_t bound = lines.bytesLeftEstimate() / 2 + 1;
    std::size_t wanted = clip.frameCount * channels;
    if (channels == 0 || clip.frameCount <= bound / std::max<std::size_t>(channels, 1))
        clip.frames.reserve(std::min(wanted, bound));
    adviseHugePages(clip.frames.data(), clip.frames.capacity() * sizeof(double));
    std::string_view line;
    std::size_t frame = 0;
    while (frame < clip.frameCount && lines.next(line)) {
        // Blank lines between frames are skipped, except without channels: there every frame
        // is a blank line, and counting them keeps a hostile frame count from being believed.
        if (trim(line).empty() && channels > 0)
            continue;
        if (progress && frame % 4096 == 0 &&
            !progress(static_cast<double>(frame) / static_cast<double>(clip.frameCount)))
            return cancelledError(file, lines.lineNumber());
        std::size_t at = clip.frames.size();
        clip.frames.resize(at + channels);
        if (Status s = parseFrameLine(line, frame, lines.lineNumber(), file,
                                      clip.frames.data() + at, channels);
            !s)
            return s;
        ++frame;
    }
    if (lines.readFailed())
        return Error{.code = ErrorCode::Io,
                     .message = "read error",
                     .file = file,
                     .line = lines.lineNumber()};
    if (frame < clip.frameCount)
        return syntaxError(file, lines.lineNumber() + 1, 1,
                           "expected " + std::to_string(clip.frameCount) + " frames, found " +
                               std::to_string(frame));
    std::size_t ignored = 0;
    int firstIgnored = 0;
    while (lines.next(line))
        if (!trim(line).empty() && ignored++ == 0)
            firstIgnored = lines.lineNumber();
    if (ignored > 0)
        clip.warnings.push_back({std::to_string(ignored) + " line" + (ignored == 1 ? "" : "s") +
                                     " after the " + std::to_string(clip.frameCount) +
                                     " declared frames ignored",
                                 firstIgnored});
    return Done{};
}

} // namespace kg::core::bvhparse
