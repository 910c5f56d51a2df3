#pragma once
// Internal steps of the BVH reader (see bvhreader.h for the public entry points).

#include "bvh/clip.h"
#include "bvh/linereader.h"
#include "util/result.h"

#include <functional>
#include <string>
#include <string_view>

namespace kg::core::bvhparse {

// Whitespace between tokens: space, tab, vertical tab, form feed.
inline bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}
std::string_view trim(std::string_view text);
bool equalsIgnoringCase(std::string_view a, std::string_view b);
bool startsWithIgnoringCase(std::string_view text, std::string_view prefix);

// Reads from the first line through the MOTION keyword: nodes, names, offsets, channels.
// Duplicate names become warnings in clip.warnings.
Status parseHierarchy(LineReader& lines, const std::string& file, Clip& clip);

// Reads "Frames:", "Frame Time:" and the frame lines that follow MOTION.
Status parseMotion(LineReader& lines, const std::string& file, Clip& clip,
                   const std::function<bool(double)>& progress = {});

} // namespace kg::core::bvhparse
