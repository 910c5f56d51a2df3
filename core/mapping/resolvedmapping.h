#pragma once
// The joint mapping resolved on one clip: node indices, checked (every joint exists, each distal
// joint descends from its proximal one, the hips are there).

#include "bvh/clip.h"
#include "notation/jointmapping.h"
#include "util/result.h"

#include <string>
#include <vector>

namespace kg::core {

// The mapping as node indices of one clip, checked.
struct ResolvedMapping {
    struct Segment {
        ColumnKey column;
        int proximal = -1;
        int distal = -1;
    };
    std::vector<Segment> segments; // in staff order
    int leftHip = -1; // -1 (both): no hips, the performer faces the room's front throughout
    int rightHip = -1;
    UpAxis up = UpAxis::Y;
};

// Index of the node shown as `name` (its own name, or "<parent>_End"); -1 when none.
int findNode(const Clip& clip, const std::string& name);
// Checks the mapping against the clip: every joint exists, each distal joint descends from
// its proximal one, the hips exist (or can be taken from the thighs). The error names the column.
Result<ResolvedMapping> resolveMapping(const JointMapping& mapping, const Clip& clip);

} // namespace kg::core
