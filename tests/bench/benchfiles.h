#pragma once
// Inputs the benchmarks build: the largest shared file, and one of about 100 MB made from it.

#include <string>

namespace kg::bench {

// ../shared/bvh/cmu31_01_03_ladder_large.bvh (exits with a message when it is missing).
std::string ladderPath();
// ../shared/bvh/NAME (exits with a message when it is missing).
std::string sharedBvhPath(const std::string& name);
// A file of about `megabytes` MB: the ladder's hierarchy and its frames repeated (cached in /tmp).
std::string largeFilePath(int megabytes = 100);

} // namespace kg::bench
