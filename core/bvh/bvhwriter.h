#pragma once
// Writing a Clip as BVH text (bvh.md "Write"): LF, tab indentation, each joint's channel
// order, the frame time text as read, numbers in their shortest round-trip form.

#include "bvh/clip.h"
#include "util/result.h"

#include <string>

namespace kg::core {

// The BVH text of `clip`. Reading it back gives a clip with sameContent() true.
std::string writeBvhText(const Clip& clip);

// Writes the clip to `path` atomically (temporary file, flush, rename).
Status writeBvhFile(const Clip& clip, const std::string& path);

// Appends the shortest text that reads back as exactly `value`.
void appendShortest(std::string& out, double value);

} // namespace kg::core
