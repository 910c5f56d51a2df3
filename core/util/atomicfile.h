#pragma once
// Crash-safe file replacement: write a temporary file beside the target, flush it to disk,
// then rename it over the target. A reader sees the old file or the new one, never a mix.

#include "util/result.h"

#include <string>
#include <string_view>

namespace kg::core {

// Writes `content` to `path` atomically. On failure the old file (if any) is untouched and the
// temporary file is removed; the Error names the path and the system's reason.
Status writeFileAtomically(const std::string& path, std::string_view content);

// Reads a whole file into memory. Fails with ErrorCode::Io naming the path.
Result<std::string> readWholeFile(const std::string& path);

} // namespace kg::core
