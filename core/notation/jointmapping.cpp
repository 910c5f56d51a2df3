#include "notation/jointmapping.h"

#include "util/atomicfile.h"
#include "util/json.h"

#include <nlohmann/json.hpp>

namespace kg::core {
namespace {

constexpr std::string_view kFormat = "kinetograph-mapping";

} // namespace

std::string_view upAxisName(UpAxis up) {
    return up == UpAxis::Y ? "Y" : "Z";
}

nlohmann::json mappingToJson(const JointMapping& mapping) {
    nlohmann::json columns = nlohmann::json::object();
    for (const auto& [key, joints] : mapping.columns)
        columns[columnKeyText(key)] = {{"proximal", joints.proximal}, {"distal", joints.distal}};
    nlohmann::json json = {
        {"format", kFormat},
        {"version", 1},
        {"name", mapping.name},
        {"up_axis", std::string(upAxisName(mapping.up))},
        {"position_rule", mapping.positionRule
                              ? std::string(positionRuleName(*mapping.positionRule))
                              : std::string("detect")},
        {"facing", {{"left_hip", mapping.leftHip}, {"right_hip", mapping.rightHip}}},
        {"columns", columns}};
    return json;
}

Result<JointMapping> mappingFromJson(const nlohmann::json& json, const std::string& file) {
    if (Result<long long> version = requireFormat(json, kFormat, 1, file); !version)
        return version.error();
    JointMapping mapping;
    if (auto name = json.find("name"); name != json.end()) {
        if (!name->is_string())
            return jsonError(file, "/name", "must be a string");
        mapping.name = name->get<std::string>();
    }
    Result<std::string> up = requireString(json, "up_axis", file, "");
    if (!up)
        return up.error();
    if (*up != "Y" && *up != "Z")
        return jsonError(file, "/up_axis", "must be \"Y\" or \"Z\", not \"" + *up + "\"");
    mapping.up = *up == "Y" ? UpAxis::Y : UpAxis::Z;
    if (auto rule = json.find("position_rule"); rule != json.end()) {
        const std::string text = rule->is_string() ? rule->get<std::string>() : std::string();
        if (text == "replace" || text == "add")
            mapping.positionRule = text == "add" ? PositionRule::Add : PositionRule::Replace;
        else if (text != "detect")
            return jsonError(file, "/position_rule", "must be \"replace\", \"add\" or \"detect\"");
    }
    if (auto facing = json.find("facing"); facing != json.end()) {
        if (!facing->is_object())
            return jsonError(file, "/facing", "must be an object");
        for (auto [key, target] :
             {std::pair{"left_hip", &mapping.leftHip}, std::pair{"right_hip", &mapping.rightHip}})
            if (facing->contains(key)) {
                Result<std::string> joint = requireString(*facing, key, file, "/facing");
                if (!joint)
                    return joint.error();
                *target = *joint;
            }
    }
    auto columns = json.find("columns");
    if (columns == json.end() || !columns->is_object())
        return jsonError(file, "/columns", columns == json.end() ? "missing" : "must be an object");
    for (const auto& [text, joints] : columns->items()) {
        const std::string path = "/columns/" + text;
        std::optional<ColumnKey> key = parseColumnKey(text);
        if (!key || key->part == BodyPart::Support)
            return jsonError(file, path, "unknown column \"" + text + "\"");
        if (!joints.is_object())
            return jsonError(file, path, "must be an object with \"proximal\" and \"distal\"");
        Result<std::string> proximal = requireString(joints, "proximal", file, path);
        if (!proximal)
            return proximal.error();
        Result<std::string> distal = requireString(joints, "distal", file, path);
        if (!distal)
            return distal.error();
        mapping.columns[*key] = {*proximal, *distal};
    }
    return mapping;
}

Result<JointMapping> loadMappingFile(const std::string& path) {
    Result<std::string> text = readWholeFile(path);
    if (!text)
        return text.error();
    Result<nlohmann::json> json = parseJson(*text, path);
    if (!json)
        return json.error();
    return mappingFromJson(*json, path);
}

Status saveMappingFile(const JointMapping& mapping, const std::string& path) {
    return writeFileAtomically(path, dumpJson(mappingToJson(mapping), 2) + "\n");
}

} // namespace kg::core
