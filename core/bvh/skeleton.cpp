#include "bvh/skeleton.h"

namespace kg::core {
namespace {

Error structureError(const Clip& clip, std::size_t node, const std::string& why) {
    return Error{.code = ErrorCode::Structure,
                 .message = "node " + std::to_string(node) + " ('" +
                            clip.displayName(static_cast<int>(node)) + "'): " + why};
}

} // namespace

Result<Skeleton> compileSkeleton(const Clip& clip) {
    Skeleton skeleton;
    const std::size_t n = clip.nodes.size();
    skeleton.nodes.resize(n);
    skeleton.parents.reserve(n);
    skeleton.positionRule = clip.positionRule;
    int channel = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const ClipNode& node = clip.nodes[i];
        SkeletonNode& out = skeleton.nodes[i];
        if (node.parent >= static_cast<int>(i) || node.parent < -1)
            return structureError(clip, i, "its parent does not come before it");
        if (node.endSite && !node.channels.empty())
            return structureError(clip, i, "an End Site has channels");
        out.parent = node.parent;
        out.offset = node.offset;
        out.endSite = node.endSite;
        skeleton.parents.push_back(node.parent);
        for (Channel c : node.channels) {
            const auto axis = static_cast<std::size_t>(channelAxis(c));
            if (isPosition(c)) {
                if (out.positionChannel[axis] >= 0)
                    return structureError(clip, i, "a position axis appears twice");
                out.positionChannel[axis] = channel;
                out.hasPosition = true;
            } else {
                for (std::uint8_t k = 0; k < out.rotationCount; ++k)
                    if (out.rotationAxis[k] == axis)
                        return structureError(clip, i, "a rotation axis appears twice");
                out.rotationAxis[out.rotationCount] = static_cast<std::uint8_t>(axis);
                out.rotationChannel[out.rotationCount] = channel;
                ++out.rotationCount;
            }
            ++channel;
        }
    }
    skeleton.channelCount = static_cast<std::size_t>(channel);
    return skeleton;
}

} // namespace kg::core
