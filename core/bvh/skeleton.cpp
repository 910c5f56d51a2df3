#include "bvh/skeleton.h"

namespace kg::core {
namespace {

Error structureError(const Clip& clip, std::size_t node, const std::string& why) {
    return Error{ErrorCode::Structure,
                 "node " + std::to_string(node) + " ('" + clip.displayName(static_cast<int>(node)) +
                     "'): " + why,
                 {},
                 0,
                 0};
}

} // namespace

Result<Skeleton> compileSkeleton(const Clip& clip) {
    Skeleton skeleton;
    const std::size_t n = clip.nodes.size();
    skeleton.parents.reserve(n);
    skeleton.offsets.reserve(n);
    skeleton.positionChannel.assign(n, {-1, -1, -1});
    skeleton.hasPosition.assign(n, 0);
    skeleton.rotationCount.assign(n, 0);
    skeleton.rotationAxis.assign(n, {0, 0, 0});
    skeleton.rotationChannel.assign(n, {-1, -1, -1});
    skeleton.endSite.assign(n, false);
    skeleton.positionRule = clip.positionRule;
    int channel = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const ClipNode& node = clip.nodes[i];
        if (node.parent >= static_cast<int>(i) || node.parent < -1)
            return structureError(clip, i, "its parent does not come before it");
        if (node.endSite && !node.channels.empty())
            return structureError(clip, i, "an End Site has channels");
        skeleton.parents.push_back(node.parent);
        skeleton.offsets.push_back(node.offset);
        skeleton.endSite[i] = node.endSite;
        for (Channel c : node.channels) {
            int axis = channelAxis(c);
            if (isPosition(c)) {
                if (skeleton.positionChannel[i][static_cast<size_t>(axis)] >= 0)
                    return structureError(clip, i, "a position axis appears twice");
                skeleton.positionChannel[i][static_cast<size_t>(axis)] = channel;
                skeleton.hasPosition[i] = 1;
            } else {
                std::uint8_t& count = skeleton.rotationCount[i];
                for (std::uint8_t k = 0; k < count; ++k)
                    if (skeleton.rotationAxis[i][k] == axis)
                        return structureError(clip, i, "a rotation axis appears twice");
                skeleton.rotationAxis[i][count] = static_cast<std::uint8_t>(axis);
                skeleton.rotationChannel[i][count] = channel;
                ++count;
            }
            ++channel;
        }
    }
    skeleton.channelCount = static_cast<std::size_t>(channel);
    return skeleton;
}

} // namespace kg::core
