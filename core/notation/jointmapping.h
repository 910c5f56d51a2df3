#pragma once
// The joint mapping: which joints give each column's segment, the hips for the facing, the up
// axis and the position-channel rule. Stored by joint name (End Sites as "<parent>_End"), so a
// preset can be used on any clip whose names match; mapping/resolvedmapping.h turns it into the
// node indices of one clip. Part of the score (it is saved in every score file).

#include "bvh/clip.h"
#include "notation/columns.h"
#include "util/result.h"

#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

namespace kg::core {

enum class UpAxis { Y, Z };

struct SegmentJoints {
    std::string proximal;
    std::string distal; // must descend from proximal
    friend bool operator==(const SegmentJoints&, const SegmentJoints&) = default;
};

struct JointMapping {
    std::string name;                           // e.g. "CMU / cgspeed"; free text
    std::map<ColumnKey, SegmentJoints> columns; // columns left out are not mapped
    std::string leftHip;                        // facing joints; empty = proximal of L.thigh
    std::string rightHip;                       //                and of R.thigh
    UpAxis up = UpAxis::Y;
    std::optional<PositionRule> positionRule; // nullopt: detect when reading
    friend bool operator==(const JointMapping&, const JointMapping&) = default;
};

// JSON form (the preset files of templates/mappings/): format "kinetograph-mapping", version 1.
nlohmann::json mappingToJson(const JointMapping& mapping);
// Reads a mapping from JSON; the error names the file and the JSON path that is wrong.
Result<JointMapping> mappingFromJson(const nlohmann::json& json, const std::string& file);
Result<JointMapping> loadMappingFile(const std::string& path);
Status saveMappingFile(const JointMapping& mapping, const std::string& path);

std::string_view upAxisName(UpAxis up);

} // namespace kg::core
