// info, positions and convert: the BVH subcommands.

#include "args.h"
#include "commands.h"
#include "loading.h"

#include "bvh/bvhwriter.h"
#include "kinematics/forwardkinematics.h"
#include "util/json.h"

#include <iostream>
#include <nlohmann/json.hpp>

namespace kg::cli {
namespace {

constexpr const char* kInfoHelp =
    R"(usage: kinetograph-cli info FILE.bvh [--json] [--position-rule replace|add]

Prints the joints, End Sites, channels, frames, frame time, the position-channel rule and the
reader's warnings. --json prints one JSON object with the node list as well.
)";

constexpr const char* kPositionsHelp =
    R"(usage: kinetograph-cli positions FILE.bvh [--every N] [--position-rule replace|add]

Prints world positions as CSV with the header frame,index,x,y,z: one row per node (declaration
order, End Sites included) for frames 0, N, 2N, ... (N = 1 by default). Numbers are written in
their shortest exact form (17 significant digits at most).
)";

constexpr const char* kConvertHelp = R"(usage: kinetograph-cli convert IN.bvh|IN.csv -o OUT.bvh

Reads IN.bvh and writes it again (LF, tabs, shortest exact numbers). A Kinect v2 capture
(IN.csv) is written as the skeleton rebuilt from its joint positions. OUT is replaced atomically.
)";

nlohmann::json nodesJson(const core::Clip& clip) {
    nlohmann::json nodes = nlohmann::json::array();
    for (std::size_t i = 0; i < clip.nodes.size(); ++i) {
        const core::ClipNode& node = clip.nodes[i];
        nlohmann::json channels = nlohmann::json::array();
        for (core::Channel c : node.channels)
            channels.push_back(std::string(core::channelName(c)));
        nodes.push_back({{"index", i},
                         {"name", clip.displayName(static_cast<int>(i))},
                         {"parent", node.parent},
                         {"end_site", node.endSite},
                         {"offset", {node.offset.x, node.offset.y, node.offset.z}},
                         {"channels", channels}});
    }
    return nodes;
}

void printInfoJson(const std::string& path, const core::Clip& clip) {
    nlohmann::json warnings = nlohmann::json::array();
    for (const core::Warning& w : clip.warnings)
        warnings.push_back({{"line", w.line}, {"message", w.message}});
    nlohmann::json out = {{"file", path},
                          {"joints", clip.jointCount()},
                          {"end_sites", clip.endSiteCount()},
                          {"channels", clip.channelCount()},
                          {"frames", clip.frameCount},
                          {"frame_time", clip.frameTime},
                          {"frame_time_text", clip.frameTimeText},
                          {"fps", 1.0 / clip.frameTime},
                          {"position_rule", std::string(core::positionRuleName(clip.positionRule))},
                          {"warnings", warnings},
                          {"nodes", nodesJson(clip)}};
    std::cout << core::dumpJson(out, 2) << "\n";
}

void printInfoText(const std::string& path, const core::Clip& clip) {
    std::cout << "file: " << path << "\n"
              << "joints: " << clip.jointCount() << "\n"
              << "end sites: " << clip.endSiteCount() << "\n"
              << "channels: " << clip.channelCount() << "\n"
              << "frames: " << clip.frameCount << "\n"
              << "frame time: " << clip.frameTimeText << " s (" << 1.0 / clip.frameTime << " fps)\n"
              << "position rule: " << core::positionRuleName(clip.positionRule) << "\n";
    for (const core::Warning& w : clip.warnings)
        std::cout << "warning: " << (w.line > 0 ? "line " + std::to_string(w.line) + ": " : "")
                  << w.message << "\n";
}

} // namespace

int runInfo(const Arguments& argv) {
    ClipStart start = startWithClip(argv, {{"--position-rule"}, {"--json"}}, "info", kInfoHelp);
    if (!start.clip)
        return start.exitCode;
    const Args* args = &*start.args;
    std::optional<core::Clip>& clip = start.clip;
    if (args->has("--json"))
        printInfoJson(args->positionals[0], *clip);
    else
        printInfoText(args->positionals[0], *clip);
    return kDone;
}

int runPositions(const Arguments& argv) {
    Start start =
        startCommand(argv, {{"--every", "--position-rule"}, {}}, "positions", kPositionsHelp, 1);
    if (!start.args)
        return start.exitCode;
    const Args* args = &*start.args;
    long long every = 1;
    if (auto text = args->value("--every")) {
        std::optional<long long> n = parseCount(*text, "--every", 1);
        if (!n)
            return kUsage;
        every = *n;
    }
    int exitCode = kDone;
    std::optional<core::Clip> clip = clipFromArgs(*args, exitCode);
    if (!clip)
        return exitCode;
    core::Result<core::Skeleton> skeleton = core::compileSkeleton(*clip);
    if (failed(skeleton))
        return kBadInput;
    std::vector<glm::dvec3> positions(skeleton->size());
    std::vector<glm::dmat3> rotations(skeleton->size());
    std::string out = "frame,index,x,y,z\n";
    const std::size_t stride = clip->channelCount();
    for (std::size_t f = 0; f < clip->frameCount; f += static_cast<std::size_t>(every)) {
        core::ForwardKinematicsJob job{
            &*skeleton, {clip->frames.data() + f * stride, stride}, positions, rotations};
        if (core::Status s = job.run(); failed(s))
            return kBadInput;
        for (std::size_t i = 0; i < positions.size(); ++i) {
            out += std::to_string(f) + ',' + std::to_string(i);
            for (int axis = 0; axis < 3; ++axis) {
                out += ',';
                core::appendShortest(out, positions[i][axis]);
            }
            out += '\n';
        }
        if (out.size() > (1 << 20)) {
            std::cout << out;
            out.clear();
        }
    }
    std::cout << out << std::flush;
    return std::cout ? kDone : kBadInput;
}

int runConvert(const Arguments& argv) {
    Start start =
        startCommand(argv, {{"-o", "--position-rule"}, {}}, "convert", kConvertHelp, 1, true);
    if (!start.args)
        return start.exitCode;
    const Args* args = &*start.args;
    const std::optional<std::string> output = args->value("-o");
    int exitCode = kDone;
    std::optional<core::Clip> clip = clipFromArgs(*args, exitCode);
    if (!clip)
        return exitCode;
    if (core::Status s = core::writeBvhFile(*clip, *output); failed(s))
        return kBadInput;
    return kDone;
}

} // namespace kg::cli
