#include "mapping/resolvedmapping.h"

namespace kg::core {
namespace {

bool descends(const Clip& clip, int node, int ancestor) {
    for (int p = clip.nodes[static_cast<size_t>(node)].parent; p >= 0;
         p = clip.nodes[static_cast<size_t>(p)].parent)
        if (p == ancestor)
            return true;
    return false;
}

Error mappingError(const std::string& message) {
    return Error{.code = ErrorCode::Invalid, .message = message};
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

} // namespace kg::core
