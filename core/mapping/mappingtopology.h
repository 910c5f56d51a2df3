#pragma once
// The fallback of the mapping suggestion where joint names say nothing: limbs found from the
// shape of the hierarchy in the first frame (legs hang below the root, arms reach out sideways,
// the head is the highest leaf). Left is +X, as in a performer facing the room's front.

#include "mapping/resolvedmapping.h"

#include <vector>

namespace kg::core {

// Fills the columns of `mapping` that are still empty; returns the columns it filled.
std::vector<ColumnKey> mapByTopology(const Clip& clip, UpAxis up, JointMapping& mapping);

} // namespace kg::core
