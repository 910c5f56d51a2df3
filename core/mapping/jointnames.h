#pragma once
// Reading a joint name as a side and a body word: "mixamorig:LeftForeArm" is (left, "forearm"),
// "UpperArm_L" (left, "upperarm"), "lShldr" (left, "shldr"), "ShoulderLeft" (left, "shoulder"),
// "upperleg01.L" (left, "upperleg", index 1).

#include "notation/columns.h"

#include <string>
#include <string_view>

namespace kg::core {

struct JointName {
    Side side = Side::Centre;
    std::string word; // lowercase letters only, side and separators removed
    int index = -1;   // trailing number ("Spine1" -> 1, "neck01" -> 1), -1 when none
};

JointName parseJointName(std::string_view name);

} // namespace kg::core
