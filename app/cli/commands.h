#pragma once
// The subcommands of kinetograph-cli. Each takes the arguments after its name and returns the
// exit code: 0 done, 1 wrong usage, 2 bad input.

#include <string>
#include <vector>

namespace kg::cli {

using Arguments = std::vector<std::string>;

int runInfo(const Arguments& args);
int runPositions(const Arguments& args);
int runConvert(const Arguments& args);
int runMapping(const Arguments& args);

} // namespace kg::cli
