#include "bvh/bvhwriter.h"

#include "util/atomicfile.h"

#include <charconv>

namespace kg::core {

void appendShortest(std::string& out, double value) {
    char buffer[32];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, ec == std::errc() ? end : buffer);
}

namespace {

void appendIndent(std::string& out, std::size_t depth) {
    out.append(depth, '\t');
}

void appendVector(std::string& out, const glm::dvec3& v) {
    for (int i = 0; i < 3; ++i) {
        out += ' ';
        appendShortest(out, v[i]);
    }
}

// Depth of every node (its number of ancestors), from the parent indices.
std::vector<std::size_t> depths(const Clip& clip) {
    std::vector<std::size_t> depth(clip.nodes.size(), 0);
    for (std::size_t i = 0; i < clip.nodes.size(); ++i)
        if (clip.nodes[i].parent >= 0)
            depth[i] = depth[static_cast<std::size_t>(clip.nodes[i].parent)] + 1;
    return depth;
}

void closeBlocks(std::string& out, std::size_t& openDepth, std::size_t targetDepth) {
    while (openDepth > targetDepth) {
        --openDepth;
        appendIndent(out, openDepth);
        out += "}\n";
    }
}

void appendHierarchy(std::string& out, const Clip& clip) {
    out += "HIERARCHY\n";
    std::vector<std::size_t> depth = depths(clip);
    std::size_t open = 0; // blocks currently open
    for (std::size_t i = 0; i < clip.nodes.size(); ++i) {
        const ClipNode& node = clip.nodes[i];
        closeBlocks(out, open, depth[i]);
        appendIndent(out, depth[i]);
        if (node.endSite)
            out += "End Site";
        else
            out += (node.parent < 0 ? "ROOT " : "JOINT ") + node.name;
        out += '\n';
        appendIndent(out, depth[i]);
        out += "{\n";
        appendIndent(out, depth[i] + 1);
        out += "OFFSET";
        appendVector(out, node.offset);
        out += '\n';
        if (!node.endSite) {
            appendIndent(out, depth[i] + 1);
            out += "CHANNELS " + std::to_string(node.channels.size());
            for (Channel c : node.channels) {
                out += ' ';
                out += channelName(c);
            }
            out += '\n';
        }
        open = depth[i] + 1;
    }
    closeBlocks(out, open, 0);
}

} // namespace

std::string writeBvhText(const Clip& clip) {
    std::string out;
    out.reserve(clip.frames.size() * 12 + clip.nodes.size() * 80 + 64);
    appendHierarchy(out, clip);
    out += "MOTION\nFrames: " + std::to_string(clip.frameCount) +
           "\nFrame Time: " + clip.frameTimeText + "\n";
    const std::size_t channels = clip.channelCount();
    for (std::size_t f = 0; f < clip.frameCount; ++f) {
        const double* row = clip.frames.data() + f * channels;
        for (std::size_t c = 0; c < channels; ++c) {
            if (c > 0)
                out += ' ';
            appendShortest(out, row[c]);
        }
        out += '\n';
    }
    return out;
}

Status writeBvhFile(const Clip& clip, const std::string& path) {
    return writeFileAtomically(path, writeBvhText(clip));
}

} // namespace kg::core
