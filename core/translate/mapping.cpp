#include "translate/mapping.h"

#include "util/atomicfile.h"
#include "util/json.h"

#include <nlohmann/json.hpp>

namespace kg::core {
namespace {

constexpr std::string_view kFormat = "kinetograph-mapping";

bool descends(const Clip& clip, int node, int ancestor) {
    for (int p = clip.nodes[static_cast<size_t>(node)].parent; p >= 0;
         p = clip.nodes[static_cast<size_t>(p)].parent)
        if (p == ancestor)
            return true;
    return false;
}

Error mappingError(const std::string& message) {
    return Error{ErrorCode::Invalid, message, {}, 0, 0};
}

Result<int> requireNode(const Clip& clip, const std::string& name, const std::string& what) {
    if (name.empty())
        return mappingError(what + ": no joint chosen");
    const int node = findNode(clip, name);
    if (node < 0)
        return mappingError(what + ": the clip has no joint '" + name + "'");
    return node;
}

Result<int> hipNode(const Clip& clip, const JointMapping& mapping, const std::string& name,
                    Side side) {
    const char* what = side == Side::Left ? "left hip (facing)" : "right hip (facing)";
    if (!name.empty())
        return requireNode(clip, name, what);
    auto thigh = mapping.columns.find({side, BodyPart::Thigh});
    if (thigh == mapping.columns.end())
        return mappingError(std::string(what) +
                            ": no joint chosen and no thigh mapped to take it from");
    return requireNode(clip, thigh->second.proximal, what);
}

} // namespace

std::string_view upAxisName(UpAxis up) {
    return up == UpAxis::Y ? "Y" : "Z";
}

int findNode(const Clip& clip, const std::string& name) {
    for (std::size_t i = 0; i < clip.nodes.size(); ++i)
        if (!clip.nodes[i].endSite && clip.nodes[i].name == name)
            return static_cast<int>(i);
    for (std::size_t i = 0; i < clip.nodes.size(); ++i)
        if (clip.nodes[i].endSite && clip.displayName(static_cast<int>(i)) == name)
            return static_cast<int>(i);
    return -1;
}

Result<ResolvedMapping> resolveMapping(const JointMapping& mapping, const Clip& clip) {
    ResolvedMapping out;
    out.up = mapping.up;
    for (const ColumnKey& key : allColumns()) {
        auto it = mapping.columns.find(key);
        if (it == mapping.columns.end())
            continue;
        const std::string column = columnKeyText(key);
        if (key.part == BodyPart::Support)
            return mappingError(column + ": support columns cannot be mapped to a segment");
        Result<int> proximal = requireNode(clip, it->second.proximal, column + " proximal");
        if (!proximal)
            return proximal.error();
        Result<int> distal = requireNode(clip, it->second.distal, column + " distal");
        if (!distal)
            return distal.error();
        if (!descends(clip, *distal, *proximal))
            return mappingError(column + ": '" + it->second.distal + "' does not descend from '" +
                                it->second.proximal + "'");
        out.segments.push_back({key, *proximal, *distal});
    }
    // Without thighs and without hips named there is no facing: the performer is taken to face
    // the room's front throughout (a partial skeleton such as a torso alone).
    const bool noHips = mapping.leftHip.empty() && mapping.rightHip.empty() &&
                        !mapping.columns.count({Side::Left, BodyPart::Thigh}) &&
                        !mapping.columns.count({Side::Right, BodyPart::Thigh});
    if (noHips)
        return out;
    Result<int> left = hipNode(clip, mapping, mapping.leftHip, Side::Left);
    if (!left)
        return left.error();
    Result<int> right = hipNode(clip, mapping, mapping.rightHip, Side::Right);
    if (!right)
        return right.error();
    if (*left == *right)
        return mappingError("the left and right hips are the same joint");
    out.leftHip = *left;
    out.rightHip = *right;
    return out;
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
