#include "bvh/bvhreader.h"

#include "bvh/bvhparse.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>

namespace kg::core {

namespace bvhparse {

std::string_view trim(std::string_view text) {
    std::size_t begin = 0;
    std::size_t end = text.size();
    while (begin < end && isBlank(text[begin]))
        ++begin;
    while (end > begin && isBlank(text[end - 1]))
        --end;
    return text.substr(begin, end - begin);
}

static char lower(char c) {
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && startsWithIgnoringCase(a, b);
}

bool startsWithIgnoringCase(std::string_view text, std::string_view prefix) {
    if (text.size() < prefix.size())
        return false;
    for (std::size_t i = 0; i < prefix.size(); ++i)
        if (lower(text[i]) != lower(prefix[i]))
            return false;
    return true;
}

} // namespace bvhparse

namespace {

// A non-root joint's position channels "near zero" relative to its OFFSET in every frame.
bool positionsNearZero(const Clip& clip, std::size_t node, std::size_t firstChannel) {
    const ClipNode& n = clip.nodes[node];
    double offsetLength = glm::length(n.offset);
    if (offsetLength < 1e-9)
        return false;
    const std::size_t stride = clip.channelCount();
    for (std::size_t f = 0; f < clip.frameCount; ++f)
        for (std::size_t c = 0; c < n.channels.size(); ++c)
            if (isPosition(n.channels[c]) &&
                std::fabs(clip.frames[f * stride + firstChannel + c]) > 1e-3 * offsetLength)
                return false;
    return true;
}

std::size_t countNonRootPositionJoints(const Clip& clip) {
    std::size_t count = 0;
    for (const ClipNode& node : clip.nodes) {
        bool hasPosition = false;
        for (Channel c : node.channels)
            hasPosition = hasPosition || isPosition(c);
        count += (node.parent >= 0 && hasPosition) ? 1 : 0;
    }
    return count;
}

void finish(Clip& clip, const BvhReadOptions& options) {
    std::size_t joints = countNonRootPositionJoints(clip);
    bool detected = !options.positionRule.has_value();
    clip.positionRule = detected ? detectPositionRule(clip) : *options.positionRule;
    if (joints == 0)
        return;
    std::string how = clip.positionRule == PositionRule::Add
                          ? "read as deltas added to the OFFSET (add rule"
                          : "read as replacing the OFFSET (replace rule";
    how += detected ? (clip.positionRule == PositionRule::Add
                           ? ", detected: their values are near zero where the "
                             "OFFSET is not)"
                           : ", the default)")
                    : ", chosen by the user)";
    clip.warnings.push_back({"position channels on " + std::to_string(joints) + " non-root joint" +
                                 (joints == 1 ? " " : "s ") + how,
                             0});
}

Result<Clip> readFrom(LineReader& lines, const std::string& file, const BvhReadOptions& options) {
    Clip clip;
    if (Status s = bvhparse::parseHierarchy(lines, file, clip); !s)
        return s.error();
    if (Status s = bvhparse::parseMotion(lines, file, clip, options.progress); !s)
        return s.error();
    finish(clip, options);
    return clip;
}

} // namespace

PositionRule detectPositionRule(const Clip& clip) {
    std::size_t nearZero = 0;
    std::size_t candidates = 0;
    std::size_t channel = 0;
    for (std::size_t i = 0; i < clip.nodes.size(); ++i) {
        const ClipNode& node = clip.nodes[i];
        bool hasPosition = false;
        for (Channel c : node.channels)
            hasPosition = hasPosition || isPosition(c);
        if (node.parent >= 0 && hasPosition && glm::length(node.offset) >= 1e-9 &&
            clip.frameCount > 0) {
            ++candidates;
            nearZero += positionsNearZero(clip, i, channel) ? 1 : 0;
        }
        channel += node.channels.size();
    }
    return candidates > 0 && nearZero * 2 > candidates ? PositionRule::Add : PositionRule::Replace;
}

Result<Clip> readBvhText(std::string_view text, const std::string& fileName,
                         const BvhReadOptions& options) {
    LineReader lines(text);
    return readFrom(lines, fileName, options);
}

Result<Clip> readBvhFile(const std::string& path, const BvhReadOptions& options) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file)
        return Error{.code = ErrorCode::Io,
                     .message = std::string("cannot open: ") + std::strerror(errno),
                     .file = path};
    LineReader lines(file);
    Result<Clip> result = readFrom(lines, path, options);
    std::fclose(file);
    return result;
}

} // namespace kg::core
