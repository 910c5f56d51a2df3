#pragma once
// Reading input files for the subcommands, printing refusals as "file:line:col: error: ...".

#include "args.h"

#include "bvh/bvhreader.h"

#include <optional>
#include <string>

namespace kg::cli {

// The reader options from --position-rule; nullopt (message printed) when the value is wrong.
std::optional<core::BvhReadOptions> readOptions(const Args& args);

// Reads a BVH file; on failure prints the error and returns nullopt.
std::optional<core::Clip> loadClip(const std::string& path, const core::BvhReadOptions& options);

} // namespace kg::cli
