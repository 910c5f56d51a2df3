#pragma once
// Proposing a joint mapping for a clip: names first (sides spelled any common way, the words of
// CMU, Mixamo, Bandai Namco, MakeHuman, Second Life, HumanIK and Kinect skeletons), then the
// shape of the hierarchy where names fail.

#include "mapping/resolvedmapping.h"

#include <string>
#include <vector>

namespace kg::core {

struct MappingSuggestion {
    JointMapping mapping;
    std::string family;              // the skeleton family recognised, e.g. "CMU / cgspeed"
    double confidence = 0.0;         // 0 to 1: the share of columns mapped, topology counting half
    bool sure = false;               // every column mapped by name and the result resolves
    std::vector<ColumnKey> unmapped; // columns that could not be mapped
    std::vector<ColumnKey> byTopology; // columns mapped from the hierarchy's shape, not names
};

// A suggestion for `clip` (never fails; an unrecognisable skeleton gives an empty mapping).
MappingSuggestion suggestMapping(const Clip& clip);

} // namespace kg::core
