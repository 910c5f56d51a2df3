#include "bvh/clip.h"

#include <array>
#include <cstring>

namespace kg::core {
namespace {

constexpr std::array<std::string_view, 6> kChannelNames = {"Xposition", "Yposition", "Zposition",
                                                           "Xrotation", "Yrotation", "Zrotation"};

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size())
        return false;
    for (size_t i = 0; i < a.size(); ++i) {
        char x = a[i] >= 'A' && a[i] <= 'Z' ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
        char y = b[i] >= 'A' && b[i] <= 'Z' ? static_cast<char>(b[i] - 'A' + 'a') : b[i];
        if (x != y)
            return false;
    }
    return true;
}

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

bool sameNode(const ClipNode& a, const ClipNode& b) {
    return a.name == b.name && a.parent == b.parent && a.endSite == b.endSite &&
           a.channels == b.channels && sameBits(a.offset.x, b.offset.x) &&
           sameBits(a.offset.y, b.offset.y) && sameBits(a.offset.z, b.offset.z);
}

} // namespace

std::string_view channelName(Channel channel) {
    return kChannelNames[static_cast<size_t>(channel)];
}

std::optional<Channel> channelFromName(std::string_view name) {
    for (size_t i = 0; i < kChannelNames.size(); ++i)
        if (equalsIgnoringCase(name, kChannelNames[i]))
            return static_cast<Channel>(i);
    return std::nullopt;
}

std::string_view positionRuleName(PositionRule rule) {
    return rule == PositionRule::Replace ? "replace" : "add";
}

std::size_t Clip::channelCount() const {
    std::size_t count = 0;
    for (const ClipNode& node : nodes)
        count += node.channels.size();
    return count;
}

std::size_t Clip::jointCount() const {
    return nodes.size() - endSiteCount();
}

std::size_t Clip::endSiteCount() const {
    std::size_t count = 0;
    for (const ClipNode& node : nodes)
        count += node.endSite ? 1 : 0;
    return count;
}

std::string Clip::displayName(int node) const {
    const ClipNode& n = nodes[static_cast<size_t>(node)];
    if (!n.endSite)
        return n.name;
    return n.parent >= 0 ? displayName(n.parent) + "_End" : std::string("End");
}

bool sameContent(const Clip& a, const Clip& b) {
    if (a.nodes.size() != b.nodes.size() || a.frameTimeText != b.frameTimeText ||
        a.frameCount != b.frameCount || a.frames.size() != b.frames.size())
        return false;
    for (size_t i = 0; i < a.nodes.size(); ++i)
        if (!sameNode(a.nodes[i], b.nodes[i]))
            return false;
    return a.frames.empty() ||
           std::memcmp(a.frames.data(), b.frames.data(), a.frames.size() * sizeof(double)) == 0;
}

} // namespace kg::core
