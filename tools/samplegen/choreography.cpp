#include "choreography.h"

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace kg::samplegen {
namespace {

using core::Channel;

constexpr int kFps = 120;
constexpr int kFrames = 10 * kFps;
constexpr double kBeat = 0.5; // seconds: 120 beats per minute

struct JointSpec {
    const char* name;
    const char* parent; // nullptr for the root
    glm::dvec3 offset;  // centimetres; the performer faces +Z, left is +X
    glm::dvec3 endSite; // zero: no End Site
};

// Proportions of an adult about 170 cm tall, in a T-pose with the arms along +-X.
const std::vector<JointSpec>& joints() {
    static const std::vector<JointSpec> list = {
        {"Hips", nullptr, {0, 0, 0}, {}},
        {"LHipJoint", "Hips", {0, 0, 0}, {}},
        {"LeftUpLeg", "LHipJoint", {9, -6, 0}, {}},
        {"LeftLeg", "LeftUpLeg", {0, -42, 0}, {}},
        {"LeftFoot", "LeftLeg", {0, -41, 0}, {}},
        {"LeftToeBase", "LeftFoot", {0, -6, 13}, {0, 0, 6}},
        {"RHipJoint", "Hips", {0, 0, 0}, {}},
        {"RightUpLeg", "RHipJoint", {-9, -6, 0}, {}},
        {"RightLeg", "RightUpLeg", {0, -42, 0}, {}},
        {"RightFoot", "RightLeg", {0, -41, 0}, {}},
        {"RightToeBase", "RightFoot", {0, -6, 13}, {0, 0, 6}},
        {"LowerBack", "Hips", {0, 4, -1}, {}},
        {"Spine", "LowerBack", {0, 12, 0}, {}},
        {"Spine1", "Spine", {0, 13, 0}, {}},
        {"Neck", "Spine1", {0, 15, 0}, {}},
        {"Neck1", "Neck", {0, 5, 1}, {}},
        {"Head", "Neck1", {0, 6, 1}, {0, 18, 0}},
        {"LeftShoulder", "Spine1", {4, 12, 0}, {}},
        {"LeftArm", "LeftShoulder", {14, 0, 0}, {}},
        {"LeftForeArm", "LeftArm", {28, 0, 0}, {}},
        {"LeftHand", "LeftForeArm", {25, 0, 0}, {}},
        {"LeftFingerBase", "LeftHand", {8, 0, 0}, {}},
        {"LeftHandIndex1", "LeftFingerBase", {4, 0, 0}, {3, 0, 0}},
        {"LThumb", "LeftHand", {3, 0, 3}, {2, 0, 3}},
        {"RightShoulder", "Spine1", {-4, 12, 0}, {}},
        {"RightArm", "RightShoulder", {-14, 0, 0}, {}},
        {"RightForeArm", "RightArm", {-28, 0, 0}, {}},
        {"RightHand", "RightForeArm", {-25, 0, 0}, {}},
        {"RightFingerBase", "RightHand", {-8, 0, 0}, {}},
        {"RightHandIndex1", "RightFingerBase", {-4, 0, 0}, {-3, 0, 0}},
        {"RThumb", "RightHand", {-3, 0, 3}, {-2, 0, 3}},
    };
    return list;
}

// Euler angles in degrees, applied Z then Y then X (the file's channel order ZYX).
struct Angles {
    double z = 0, y = 0, x = 0;
};

// A pose held for a beat or two: the arm and leg angles that give clear Labanotation symbols.
struct KeyPose {
    double beat; // when the pose is reached
    Angles leftArm, rightArm, leftForeArm, rightForeArm, leftUpLeg, rightUpLeg, leftLeg, rightLeg;
    Angles spine, neck;
};

// Raising an arm: Z rotation lifts it in the side plane; Y rotation swings it forward or back.
// Left arm (rest +X): +Z lifts, -Y brings forward. Right arm (rest -X): -Z lifts, +Y brings
// forward.
const std::vector<KeyPose>& keyPoses() {
    static const std::vector<KeyPose> poses = {
        {0, {-80, 0, 0}, {80, 0, 0}, {}, {}, {}, {}, {}, {}, {}, {}},          // arms down
        {2, {0, 0, 0}, {0, 0, 0}, {}, {}, {}, {}, {}, {}, {}, {}},             // arms side
        {4, {45, 0, 0}, {-45, 0, 0}, {}, {}, {}, {}, {}, {}, {}, {0, 0, -10}}, // side high
        {6,
         {0, -90, 0},
         {0, 90, 0},
         {0, 0, 0},
         {},
         {0, 0, -30},
         {},
         {0, 0, 40},
         {},
         {},
         {}}, // forward
        {8, {40, -90, 0}, {-40, 90, 0}, {}, {}, {}, {0, 0, -30}, {}, {0, 0, 40}, {0, 0, 8}, {}},
        {10, {-45, -45, 0}, {0, 45, 0}, {0, -60, 0}, {0, 60, 0}, {}, {}, {}, {}, {0, 15, 0}, {}},
        {12,
         {80, 0, 0},
         {-80, 0, 0},
         {},
         {},
         {0, 0, 20},
         {0, 0, 20},
         {0, 0, -35},
         {0, 0, -35},
         {},
         {}},
        {14, {0, 45, 0}, {0, -45, 0}, {}, {}, {}, {}, {}, {}, {0, 0, 12}, {0, 0, 10}},  // back
        {16, {-45, 0, 0}, {45, 0, 0}, {}, {}, {0, 0, -45}, {}, {0, 0, 60}, {}, {}, {}}, // side low
        {18,
         {0, 0, 0},
         {-80, 0, 0},
         {0, -90, 0},
         {},
         {},
         {0, 0, -45},
         {},
         {0, 0, 60},
         {0, -20, 0},
         {}},
        {20, {-80, 0, 0}, {80, 0, 0}, {}, {}, {}, {}, {}, {}, {}, {}}, // arms down
    };
    return poses;
}

double smoothStep(double t) {
    return t <= 0 ? 0 : (t >= 1 ? 1 : t * t * (3 - 2 * t));
}

Angles blend(const Angles& a, const Angles& b, double t) {
    return {a.z + (b.z - a.z) * t, a.y + (b.y - a.y) * t, a.x + (b.x - a.x) * t};
}

// The key poses, each held, with a half-beat ease into the next.
KeyPose poseAt(double beat) {
    const std::vector<KeyPose>& poses = keyPoses();
    std::size_t k = 0;
    while (k + 1 < poses.size() && poses[k + 1].beat <= beat)
        ++k;
    if (k + 1 >= poses.size())
        return poses.back();
    const KeyPose& a = poses[k];
    const KeyPose& b = poses[k + 1];
    const double moveStart = b.beat - 0.5;
    const double t = smoothStep((beat - moveStart) / 0.5);
    KeyPose out = a;
    Angles KeyPose::*parts[] = {&KeyPose::leftArm,      &KeyPose::rightArm,  &KeyPose::leftForeArm,
                                &KeyPose::rightForeArm, &KeyPose::leftUpLeg, &KeyPose::rightUpLeg,
                                &KeyPose::leftLeg,      &KeyPose::rightLeg,  &KeyPose::spine,
                                &KeyPose::neck};
    for (auto part : parts)
        out.*part = blend(a.*part, b.*part, t);
    return out;
}

double rounded(double v) {
    return std::round(v * 1e4) / 1e4 + 0.0;
} // + 0.0 turns -0 into 0

core::Clip makeHierarchy() {
    core::Clip clip;
    std::map<std::string, int> index;
    for (const JointSpec& j : joints()) {
        core::ClipNode node;
        node.name = j.name;
        node.parent = j.parent ? index.at(j.parent) : -1;
        node.offset = j.offset;
        node.channels = {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
        if (!j.parent)
            node.channels.insert(node.channels.begin(),
                                 {Channel::Xposition, Channel::Yposition, Channel::Zposition});
        clip.nodes.push_back(node);
        index[j.name] = static_cast<int>(clip.nodes.size()) - 1;
        if (j.endSite != glm::dvec3(0.0)) {
            core::ClipNode end;
            end.parent = index[j.name];
            end.offset = j.endSite;
            end.endSite = true;
            clip.nodes.push_back(end);
        }
    }
    return clip;
}

} // namespace

core::Clip makeSampleClip() {
    core::Clip clip = makeHierarchy();
    clip.frameTimeText = "0.008333333333333333";
    clip.frameTime = 1.0 / kFps;
    clip.frameCount = kFrames;
    std::map<std::string, std::size_t> channelOf;
    std::size_t channel = 0;
    for (const core::ClipNode& node : clip.nodes) {
        if (!node.endSite)
            channelOf[node.name] = channel;
        channel += node.channels.size();
    }
    const std::size_t stride = clip.channelCount();
    clip.frames.assign(stride * kFrames, 0.0);
    for (int f = 0; f < kFrames; ++f) {
        const double seconds = f / static_cast<double>(kFps);
        const double beat = seconds / kBeat;
        const KeyPose pose = poseAt(beat);
        double* row = clip.frames.data() + static_cast<std::size_t>(f) * stride;
        auto set = [&](const char* joint, const Angles& a) {
            std::size_t c = channelOf.at(joint) + (std::string(joint) == "Hips" ? 3 : 0);
            row[c] = rounded(a.z);
            row[c + 1] = rounded(a.y);
            row[c + 2] = rounded(a.x);
        };
        // The root: a gentle bounce on every beat, a sway, and a quarter turn to the left in bar 4.
        const double bounce = -2.0 * (0.5 - 0.5 * std::cos(2 * M_PI * beat));
        const double knees = std::max(std::fabs(pose.leftLeg.x), std::fabs(pose.rightLeg.x));
        const double turn =
            90.0 * smoothStep((beat - 12.0) / 2.0) - 90.0 * smoothStep((beat - 17.0) / 2.0);
        row[0] = rounded(4.0 * std::sin(M_PI * beat / 2.0));
        row[1] = rounded(95.0 + bounce - 0.08 * knees);
        row[2] =
            rounded(10.0 * smoothStep((beat - 4.0) / 4.0) - 10.0 * smoothStep((beat - 14.0) / 4.0));
        set("Hips", {0, turn, 0});
        set("LeftArm", pose.leftArm);
        set("RightArm", pose.rightArm);
        set("LeftForeArm", pose.leftForeArm);
        set("RightForeArm", pose.rightForeArm);
        set("LeftUpLeg", pose.leftUpLeg);
        set("RightUpLeg", pose.rightUpLeg);
        set("LeftLeg", pose.leftLeg);
        set("RightLeg", pose.rightLeg);
        set("Spine", pose.spine);
        set("Neck", pose.neck);
        // A little life in the wrists and head between the key poses.
        set("LeftHand", {10 * std::sin(2 * M_PI * beat / 4), 0, 0});
        set("RightHand", {-10 * std::sin(2 * M_PI * beat / 4), 0, 0});
        set("Head", {0, 8 * std::sin(2 * M_PI * beat / 8), 0});
    }
    return clip;
}

} // namespace kg::samplegen
