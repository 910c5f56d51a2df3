#include "capture/positionskeleton.h"

#include "kinematics/eulerangles.h"
#include "kinematics/posesolve.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <optional>

namespace kg::core {
namespace {

// One joint of the rebuilt skeleton, in BVH order (depth first).
struct BoneSpec {
    std::string_view name;             // the Kinect SDK's, or a branch joint's own
    int kinect;                        // the capture's joint it stands at
    int parent;                        // index in this table, -1 for the root
    std::optional<glm::dvec3> restDir; // its direction from the parent at rest; none: the
                                       // median offset the capture shows (the thumbs), or, for
                                       // a branch joint, none at all (it sits on its parent)
    bool branch = false;
};

const glm::dvec3 kUp{0, 1, 0}, kDown{0, -1, 0}, kLeft{1, 0, 0}, kRight{-1, 0, 0}, kForward{0, 0, 1};

// Kinect v2's bones (its BodyBasics sample), the spine base as the root. Where the spine
// branches (to the shoulders, to the hips) a branch joint sits on the spine with no length of
// its own: its rotation points the collar bone (or the pelvis side) at the captured shoulder
// (hip), so the shoulders and hips stand where the capture has them and not at an average
// offset (the torso frame is measured between the shoulders).
const std::vector<BoneSpec>& bones() {
    static const std::vector<BoneSpec> table = {
        {"SpineBase", 0, -1, std::nullopt},
        {"SpineMid", 1, 0, kUp},
        {"SpineShoulder", 20, 1, kUp},
        {"Neck", 2, 2, kUp},
        {"Head", 3, 3, kUp},
        {"CollarLeft", 20, 2, std::nullopt, true},
        {"ShoulderLeft", 4, 5, kLeft},
        {"ElbowLeft", 5, 6, kLeft},
        {"WristLeft", 6, 7, kLeft},
        {"HandLeft", 7, 8, kLeft},
        {"HandTipLeft", 21, 9, kLeft},
        {"ThumbLeft", 22, 8, std::nullopt},
        {"CollarRight", 20, 2, std::nullopt, true},
        {"ShoulderRight", 8, 12, kRight},
        {"ElbowRight", 9, 13, kRight},
        {"WristRight", 10, 14, kRight},
        {"HandRight", 11, 15, kRight},
        {"HandTipRight", 23, 16, kRight},
        {"ThumbRight", 24, 15, std::nullopt},
        {"PelvisLeft", 0, 0, std::nullopt, true},
        {"HipLeft", 12, 19, kLeft},
        {"KneeLeft", 13, 20, kDown},
        {"AnkleLeft", 14, 21, kDown},
        {"FootLeft", 15, 22, kForward},
        {"PelvisRight", 0, 0, std::nullopt, true},
        {"HipRight", 16, 24, kRight},
        {"KneeRight", 17, 25, kDown},
        {"AnkleRight", 18, 26, kDown},
        {"FootRight", 19, 27, kForward},
    };
    return table;
}

// Joints whose orientation is fitted to two directions, as their children branch: the spine
// base (up the spine, across the hips) and the spine shoulder (up the neck, across the
// shoulders). The rest frame of both is the identity: the main child up, the pair along +X.
struct FrameFit {
    int bone, up, acrossFrom, acrossTo; // bone in the table; the rest in the capture
};
constexpr FrameFit kFits[] = {{0, 1, 16, 12}, {2, 2, 8, 4}};

// Camera space (metres, performer facing -z) to the clip's (centimetres, facing +z).
glm::dvec3 toClip(const glm::dvec3& p) {
    return 100.0 * glm::dvec3(-p.x, p.y, -p.z);
}

glm::dmat3 fitFrame(const glm::dvec3& up, const glm::dvec3& across, const glm::dmat3& fallback) {
    if (glm::length(up) < 1e-9)
        return fallback;
    const glm::dvec3 y = glm::normalize(up);
    glm::dvec3 x = across - glm::dot(across, y) * y;
    if (glm::length(x) < 1e-9)
        return fallback;
    x = glm::normalize(x);
    return glm::dmat3(x, y, glm::cross(x, y));
}

double median(std::vector<double> values) {
    auto middle = values.begin() + static_cast<long>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

// The main child of each bone: the one with a rest direction (none for a leaf).
std::vector<int> mainChildren() {
    const auto& table = bones();
    std::vector<int> child(table.size(), -1);
    for (std::size_t i = 1; i < table.size(); ++i)
        if (table[i].restDir)
            child[static_cast<size_t>(table[i].parent)] = static_cast<int>(i);
    return child;
}

// World orientation of every bone in every frame (frame-major).
std::vector<glm::dmat3> orientations(const PositionCapture& capture) {
    const auto& table = bones();
    const std::vector<int> child = mainChildren();
    std::vector<glm::dmat3> world(capture.frameCount * table.size(), glm::dmat3(1.0));
    for (std::size_t f = 0; f < capture.frameCount; ++f) {
        auto at = [&](int kinect) { return toClip(capture.at(f, static_cast<size_t>(kinect))); };
        glm::dmat3* w = world.data() + f * table.size();
        for (std::size_t i = 0; i < table.size(); ++i) {
            const glm::dmat3 parent =
                table[i].parent < 0 ? glm::dmat3(1.0) : w[static_cast<size_t>(table[i].parent)];
            w[i] = parent;
            const FrameFit* fit = nullptr;
            for (const FrameFit& candidate : kFits)
                if (candidate.bone == static_cast<int>(i))
                    fit = &candidate;
            if (fit) {
                w[i] = fitFrame(at(fit->up) - at(table[i].kinect),
                                at(fit->acrossTo) - at(fit->acrossFrom), parent);
            } else if (child[i] >= 0) {
                const BoneSpec& c = table[static_cast<size_t>(child[i])];
                const glm::dvec3 d = at(c.kinect) - at(table[i].kinect);
                if (glm::length(d) > 1e-9)
                    w[i] = rotationBetween(parent * *c.restDir, d) * parent;
            }
        }
    }
    return world;
}

// Rest offsets: a main child at its rest direction and median length, a side branch at the
// median of where the capture has it in its parent's frame.
std::vector<glm::dvec3> restOffsets(const PositionCapture& capture,
                                    const std::vector<glm::dmat3>& world) {
    const auto& table = bones();
    std::vector<glm::dvec3> offsets(table.size(), glm::dvec3(0.0));
    for (std::size_t i = 1; i < table.size(); ++i) {
        const auto parent = static_cast<size_t>(table[i].parent);
        if (table[i].branch)
            continue; // on its parent
        std::vector<double> length, x, y, z;
        for (std::size_t f = 0; f < capture.frameCount; ++f) {
            const glm::dvec3 d = toClip(capture.at(f, static_cast<size_t>(table[i].kinect))) -
                                 toClip(capture.at(f, static_cast<size_t>(table[parent].kinect)));
            length.push_back(glm::length(d));
            const glm::dvec3 local = glm::transpose(world[f * table.size() + parent]) * d;
            x.push_back(local.x);
            y.push_back(local.y);
            z.push_back(local.z);
        }
        offsets[i] = table[i].restDir ? *table[i].restDir * median(length)
                                      : glm::dvec3(median(x), median(y), median(z));
    }
    return offsets;
}

} // namespace

Clip clipFromPositions(const PositionCapture& capture) {
    const auto& table = bones();
    const std::vector<glm::dmat3> world = orientations(capture);
    const std::vector<glm::dvec3> offsets = restOffsets(capture, world);
    Clip clip;
    std::vector<int> nodeOf(table.size());
    const std::vector<Channel> rotations{Channel::Zrotation, Channel::Xrotation,
                                         Channel::Yrotation};
    for (std::size_t i = 0; i < table.size(); ++i) {
        ClipNode node;
        node.name = std::string(table[i].name);
        node.parent = table[i].parent < 0 ? -1 : nodeOf[static_cast<size_t>(table[i].parent)];
        node.offset = offsets[i];
        node.channels = rotations;
        if (i == 0)
            node.channels.insert(node.channels.begin(),
                                 {Channel::Xposition, Channel::Yposition, Channel::Zposition});
        nodeOf[i] = static_cast<int>(clip.nodes.size());
        clip.nodes.push_back(std::move(node));
        bool leaf = std::none_of(table.begin(), table.end(), [&](const BoneSpec& b) {
            return b.parent == static_cast<int>(i);
        });
        if (leaf) // an End Site a quarter of the leaf's length on, so the leaf has a direction
            clip.nodes.push_back({"", nodeOf[i], offsets[i] * 0.25, {}, true});
    }
    clip.frameCount = capture.frameCount;
    clip.frameTime = capture.frameTime;
    char text[32];
    std::snprintf(text, sizeof text, "%.7f", capture.frameTime);
    clip.frameTimeText = text;
    clip.frames.reserve(capture.frameCount * clip.channelCount());
    std::vector<Angles> previous(table.size(), Angles{0, 0, 0});
    const Axes order{2, 0, 1};
    for (std::size_t f = 0; f < capture.frameCount; ++f) {
        const glm::dmat3* w = world.data() + f * table.size();
        const glm::dvec3 root = toClip(capture.at(f, 0));
        clip.frames.insert(clip.frames.end(), {root.x, root.y, root.z});
        for (std::size_t i = 0; i < table.size(); ++i) {
            const glm::dmat3 parent =
                table[i].parent < 0 ? glm::dmat3(1.0) : w[static_cast<size_t>(table[i].parent)];
            previous[i] = eulerFromMatrix(glm::transpose(parent) * w[i], order, previous[i]);
            clip.frames.insert(clip.frames.end(), previous[i].begin(), previous[i].end());
        }
    }
    clip.warnings = capture.warnings;
    return clip;
}

} // namespace kg::core
