#pragma once
// The editable form of a BVH file: hierarchy, names, offsets, each joint's channel layout,
// the frame time as written and the frames as doubles. Compile it into a Skeleton to animate.

#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kg::core {

enum class Channel : std::uint8_t {
    Xposition,
    Yposition,
    Zposition,
    Xrotation,
    Yrotation,
    Zrotation
};

// The spelling used in BVH files ("Xrotation").
std::string_view channelName(Channel channel);
// Case-insensitive lookup of a BVH channel name; nullopt when unknown.
std::optional<Channel> channelFromName(std::string_view name);
inline bool isPosition(Channel c) {
    return c <= Channel::Zposition;
}
// 0 for X, 1 for Y, 2 for Z.
inline int channelAxis(Channel c) {
    return static_cast<int>(c) % 3;
}

// How position channels combine with the OFFSET (docs/rules.md section 1).
enum class PositionRule : std::uint8_t { Replace, Add };
std::string_view positionRuleName(PositionRule rule);

// One ROOT, JOINT or End Site, in declaration order (depth first, as written).
struct ClipNode {
    std::string name;              // empty for End Sites (shown as "<parent>_End")
    int parent = -1;               // index of the parent node; -1 for a ROOT
    glm::dvec3 offset{0.0};        // in the file's length unit
    std::vector<Channel> channels; // in the file's order; empty for End Sites
    bool endSite = false;
};

struct Warning {
    std::string message;
    int line = 0; // 1-based; 0 when the warning is about the whole file
};

struct Clip {
    std::vector<ClipNode> nodes;
    std::string frameTimeText; // exactly as written, e.g. ".0083333"
    double frameTime = 0.0;    // seconds per frame
    std::size_t frameCount = 0;
    std::vector<double> frames; // frameCount rows of channelCount() values, channel order of nodes
    PositionRule positionRule = PositionRule::Replace;
    std::vector<Warning> warnings; // not part of equality

    std::size_t channelCount() const;
    std::size_t jointCount() const; // ROOT and JOINT nodes
    std::size_t endSiteCount() const;
    // The name shown for a node: its own, or "<parent>_End" for an End Site.
    std::string displayName(int node) const;
    // Counts the channels each call: loops over frames keep the stride (channelCount()) instead.
    const double* frame(std::size_t index) const { return frames.data() + index * channelCount(); }
};

// Same hierarchy, names, offsets, channels, frame time text, frame count and frames, every
// double compared bit for bit. Warnings and the position rule are not compared.
bool sameContent(const Clip& a, const Clip& b);

} // namespace kg::core
