#pragma once
// Reading BVH text into a Clip, as ../shared/spec/bvh.md lists what to accept and refuse.

#include "bvh/clip.h"
#include "util/result.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace kg::core {

struct BvhReadOptions {
    // nullopt: detect the rule (docs/rules.md section 1); otherwise apply the one given.
    std::optional<PositionRule> positionRule;
    // Called now and then while the frames are read, with the share read (0 to 1); returning
    // false stops the reading, which then fails with "cancelled" (an editor's Cancel).
    std::function<bool(double)> progress;
};

// Reads a BVH file, streaming it (memory stays near the size of the frames as doubles).
// Refusals carry ErrorCode, message, file, line and column; nothing half-read is returned.
Result<Clip> readBvhFile(const std::string& path, const BvhReadOptions& options = {});

// Reads BVH text held in memory; `fileName` is used in messages only.
Result<Clip> readBvhText(std::string_view text, const std::string& fileName,
                         const BvhReadOptions& options = {});

// Applies the detection of docs/rules.md section 1 to a clip: Add when the position channels
// of non-root joints hold values near zero where their OFFSET is not, Replace otherwise.
PositionRule detectPositionRule(const Clip& clip);

} // namespace kg::core
