#include "mapping/mappingsuggest.h"

#include "bvh/skeleton.h"
#include "kinematics/forwardkinematics.h"
#include "mapping/jointnames.h"
#include "mapping/mappingtopology.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>

namespace kg::core {
namespace {

// The joints a mapping is built from.
enum class Role {
    Hip,
    Knee,
    Ankle,
    Toe,
    Shoulder,
    Elbow,
    Wrist,
    HandEnd,
    Pelvis,
    Neck,
    Head,
    HeadTop,
    Count
};

// Words for each role, best first. "shoulder" is the upper arm's start only where no "arm" word
// exists (in CMU and Mixamo files LeftShoulder is the collar bone).
const std::array<std::vector<std::string_view>, static_cast<std::size_t>(Role::Count)>&
roleWords() {
    static const std::array<std::vector<std::string_view>, static_cast<std::size_t>(Role::Count)>
        words = {{
            {"upleg", "upperleg", "thigh", "hip", "leg_upper"},
            {"leg", "lowerleg", "shin", "knee", "calf"},
            {"ankle", "foot"},
            {"toebase", "toe", "toes", "ball", "footend", "toeend", "toe1", "foot"},
            {"arm", "upperarm", "shldr", "shoulder"},
            {"forearm", "lowerarm", "elbow"},
            {"wrist", "hand"}, // a wrist joint before a hand one (Kinect has both)
            {"handmiddle", "middle", "fingerbase", "finger3", "handtip", "handend"},
            {"hips", "hip", "pelvis", "spinebase", "root"},
            {"neck"},
            {"head"},
            {"headtop", "headend", "headtopend"},
        }};
    return words;
}

struct Candidate {
    int node = -1;
    int rank = 1 << 20; // position of the word in the role's list
    int depth = 0;
};

class Suggester {
public:
    explicit Suggester(const Clip& clip) : m_clip(clip) {
        m_names.reserve(clip.nodes.size());
        m_depth.assign(clip.nodes.size(), 0);
        for (std::size_t i = 0; i < clip.nodes.size(); ++i) {
            m_names.push_back(clip.nodes[i].endSite ? JointName{}
                                                    : parseJointName(clip.nodes[i].name));
            if (clip.nodes[i].parent >= 0)
                m_depth[i] = m_depth[static_cast<size_t>(clip.nodes[i].parent)] + 1;
        }
    }

    MappingSuggestion run() {
        MappingSuggestion out;
        out.family = family();
        const int pelvis = find(Role::Pelvis, Side::Centre, -1);
        for (Side side : {Side::Left, Side::Right}) {
            legs(side, out.mapping);
            arms(side, out.mapping);
        }
        spineAndHead(pelvis, out.mapping);
        out.mapping.name = "suggested (" + out.family + ")";
        out.mapping.up = upAxis(out.mapping);
        // The shape of the hierarchy fills in only where names mostly failed: next to limbs found
        // by name it would take their joints for the missing ones (a lower arm for a hand).
        if (out.mapping.columns.size() < mappableColumns().size() / 2)
            out.byTopology = mapByTopology(m_clip, out.mapping.up, out.mapping);
        for (auto [side, hip] : {std::pair{Side::Left, &out.mapping.leftHip},
                                 std::pair{Side::Right, &out.mapping.rightHip}})
            if (auto thigh = out.mapping.columns.find({side, BodyPart::Thigh});
                thigh != out.mapping.columns.end())
                *hip = thigh->second.proximal;
        out.mapping.positionRule = m_clip.positionRule;
        finish(out);
        return out;
    }

private:
    bool descends(int node, int ancestor) const {
        if (node < 0 || ancestor < 0)
            return false;
        for (int p = m_clip.nodes[static_cast<size_t>(node)].parent; p >= 0;
             p = m_clip.nodes[static_cast<size_t>(p)].parent)
            if (p == ancestor)
                return true;
        return false;
    }

    // The best node of `role` on `side`, below `under` when given (>= 0).
    int find(Role role, Side side, int under) const {
        const auto& words = roleWords()[static_cast<std::size_t>(role)];
        Candidate best;
        for (std::size_t i = 0; i < m_clip.nodes.size(); ++i) {
            const JointName& name = m_names[i];
            if (m_clip.nodes[i].endSite || name.side != side ||
                (under >= 0 && !descends(static_cast<int>(i), under)))
                continue;
            for (std::size_t w = 0; w < words.size(); ++w) {
                if (name.word != words[w])
                    continue;
                const int rank = static_cast<int>(w);
                if (rank < best.rank || (rank == best.rank && m_depth[i] < best.depth))
                    best = {static_cast<int>(i), rank, m_depth[i]};
            }
        }
        return best.node;
    }

    std::string nameOf(int node) const { return m_clip.displayName(node); }

    std::vector<int> children(int node) const {
        std::vector<int> out;
        for (std::size_t i = 0; i < m_clip.nodes.size(); ++i)
            if (m_clip.nodes[i].parent == node)
                out.push_back(static_cast<int>(i));
        return out;
    }

    // The end of a limb below `joint`: a descendant of `role` by name, else its End Site, else
    // (when `farthestChild`) the child farthest from it that is not a thumb.
    int endBelow(int joint, Role role, bool farthestChild = true) const {
        if (joint < 0)
            return -1;
        if (int named = find(role, m_names[static_cast<size_t>(joint)].side, joint); named >= 0)
            return named;
        int farthest = -1;
        double length = -1.0;
        for (int child : children(joint)) {
            const ClipNode& node = m_clip.nodes[static_cast<size_t>(child)];
            if (node.endSite && glm::length(node.offset) > 0.0)
                return child;
            const std::string& word = m_names[static_cast<size_t>(child)].word;
            if (word.find("thumb") != std::string::npos || word == "finger1") // MakeHuman's thumb
                continue;
            if (glm::length(node.offset) > length) {
                length = glm::length(node.offset);
                farthest = child;
            }
        }
        return farthestChild ? farthest : -1;
    }

    // Past joints at the very place of the one before `end` (CMU's LeftFingerBase sits on
    // LeftHand): the first joint from `end` down that is away from it, following the farthest
    // child each time.
    int awayFrom(int end) const {
        while (end >= 0 && glm::length(m_clip.nodes[static_cast<size_t>(end)].offset) == 0.0) {
            int next = -1;
            double length = -1.0;
            for (int child : children(end)) {
                const double l = glm::length(m_clip.nodes[static_cast<size_t>(child)].offset);
                if (m_names[static_cast<size_t>(child)].word.find("thumb") == std::string::npos &&
                    l > length) {
                    length = l;
                    next = child;
                }
            }
            if (next < 0)
                break;
            end = next;
        }
        return end;
    }

    // The last joint of the chain of neck joints from `neck` ("Neck", "Neck1"...).
    int lastNeckJoint(int neck) const {
        int last = neck;
        for (bool moved = true; moved;) {
            moved = false;
            for (int child : children(last))
                if (!m_clip.nodes[static_cast<size_t>(child)].endSite &&
                    m_names[static_cast<size_t>(child)].word == "neck") {
                    last = child;
                    moved = true;
                    break;
                }
        }
        return last;
    }

    // Maps a column unless its segment has no length at rest (Bandai Namco's hands end in an End
    // Site at offset 0: such a segment has no direction to notate).
    void put(JointMapping& mapping, ColumnKey key, int proximal, int distal) const {
        if (proximal < 0 || distal < 0 || !descends(distal, proximal))
            return;
        glm::dvec3 rest(0.0);
        for (int n = distal; n != proximal; n = m_clip.nodes[static_cast<size_t>(n)].parent)
            rest += m_clip.nodes[static_cast<size_t>(n)].offset;
        if (glm::length(rest) > 0.0)
            mapping.columns[key] = {nameOf(proximal), nameOf(distal)};
    }

    void legs(Side side, JointMapping& mapping) const {
        const int hip = find(Role::Hip, side, -1);
        const int knee = find(Role::Knee, side, hip);
        const int ankle = find(Role::Ankle, side, knee);
        put(mapping, {side, BodyPart::Thigh}, hip, knee);
        put(mapping, {side, BodyPart::LowerLeg}, knee, ankle);
        put(mapping, {side, BodyPart::Foot}, ankle, awayFrom(endBelow(ankle, Role::Toe)));
    }

    void arms(Side side, JointMapping& mapping) const {
        const int shoulder = find(Role::Shoulder, side, -1);
        const int elbow = find(Role::Elbow, side, shoulder);
        const int wrist = find(Role::Wrist, side, elbow);
        put(mapping, {side, BodyPart::UpperArm}, shoulder, elbow);
        put(mapping, {side, BodyPart::LowerArm}, elbow, wrist);
        put(mapping, {side, BodyPart::Hand}, wrist, awayFrom(endBelow(wrist, Role::HandEnd)));
    }

    void spineAndHead(int pelvis, JointMapping& mapping) const {
        if (pelvis < 0)
            pelvis = m_clip.nodes.empty() ? -1 : 0;
        const int neck = find(Role::Neck, Side::Centre, pelvis);
        const int head = find(Role::Head, Side::Centre, neck >= 0 ? neck : pelvis);
        put(mapping, {Side::Centre, BodyPart::Torso}, pelvis, neck >= 0 ? neck : head);
        if (head >= 0) {
            // Neck (or the head itself) to the head's top; the head joint where no top is given.
            const int top = endBelow(head, Role::HeadTop, false);
            if (neck >= 0)
                put(mapping, {Side::Centre, BodyPart::Head}, neck, top >= 0 ? top : head);
            else
                put(mapping, {Side::Centre, BodyPart::Head}, head, top);
        } else if (neck >= 0 && lastNeckJoint(neck) != neck) {
            // "Neck, Neck1, End Site" and no head joint: the last neck joint carries the head.
            put(mapping, {Side::Centre, BodyPart::Head}, neck,
                endBelow(lastNeckJoint(neck), Role::HeadTop, false));
        }
    }

    std::string family() const {
        auto has = [&](std::string_view text) {
            for (const ClipNode& node : m_clip.nodes)
                if (node.name.find(text) != std::string::npos)
                    return true;
            return false;
        };
        if (has("mixamorig"))
            return "Mixamo";
        if (has("LHipJoint") || has("LeftHipJoint"))
            return "CMU / cgspeed";
        if (has("UpperLeg_L") || has("joint_Root"))
            return "Bandai Namco";
        if (has("upperleg01") || has("clavicle.L"))
            return "MakeHuman";
        if (has("mSpine") || has("mHip"))
            return "Second Life Bento";
        if (has("lThigh") || has("lShldr"))
            return "Second Life classic";
        if (has("ShoulderLeft") || has("SpineBase"))
            return "Kinect";
        if (has("LeftUpLeg") && has("LeftForeArm"))
            return "MotionBuilder / HumanIK";
        return "generic";
    }

    // Y or Z: the axis the torso stands along in the rest pose (the OFFSETs), where that is
    // clear; else on average over the motion (up to 100 frames sampled); else the axis along
    // which the figure extends most. (A lying pose in the frames cannot fool the rest pose, and a
    // rest pose along X, as Bandai Namco's, leaves it to the frames.)
    UpAxis upAxis(const JointMapping& mapping) const {
        if (auto torso = mapping.columns.find({Side::Centre, BodyPart::Torso});
            torso != mapping.columns.end()) {
            const int pelvis = findNode(m_clip, torso->second.proximal);
            glm::dvec3 rest(0.0);
            for (int n = findNode(m_clip, torso->second.distal); n != pelvis && n >= 0;
                 n = m_clip.nodes[static_cast<size_t>(n)].parent)
                rest += m_clip.nodes[static_cast<size_t>(n)].offset;
            const glm::dvec3 a = glm::abs(rest);
            if (a.y > 2.0 * std::max(a.x, a.z))
                return UpAxis::Y;
            if (a.z > 2.0 * std::max(a.x, a.y))
                return UpAxis::Z;
        }
        Result<Skeleton> skeleton = compileSkeleton(m_clip);
        if (!skeleton || skeleton->size() == 0)
            return UpAxis::Y;
        std::vector<glm::dvec3> positions(skeleton->size());
        std::vector<glm::dmat3> rotations(skeleton->size());
        std::vector<double> zeros(skeleton->channelCount, 0.0);
        auto torso = mapping.columns.find({Side::Centre, BodyPart::Torso});
        const int pelvis =
            torso == mapping.columns.end() ? -1 : findNode(m_clip, torso->second.proximal);
        const int neck =
            torso == mapping.columns.end() ? -1 : findNode(m_clip, torso->second.distal);
        glm::dvec3 along(0.0), minimum(0.0), maximum(0.0);
        const std::size_t frames = std::max<std::size_t>(m_clip.frameCount, 1);
        const std::size_t step = std::max<std::size_t>(frames / 100, 1);
        for (std::size_t f = 0; f < frames; f += step) {
            std::span<const double> row =
                m_clip.frameCount > 0
                    ? std::span<const double>(m_clip.frame(f), skeleton->channelCount)
                    : std::span<const double>(zeros);
            if (!ForwardKinematicsJob{&*skeleton, row, positions, rotations}.run())
                return UpAxis::Y;
            if (pelvis >= 0 && neck >= 0)
                along += glm::abs(positions[static_cast<size_t>(neck)] -
                                  positions[static_cast<size_t>(pelvis)]);
            for (const glm::dvec3& p : positions) {
                minimum = f == 0 ? p : glm::min(minimum, p);
                maximum = f == 0 ? p : glm::max(maximum, p);
            }
        }
        if (pelvis >= 0 && neck >= 0)
            return along.z > along.y ? UpAxis::Z : UpAxis::Y;
        const glm::dvec3 extent = maximum - minimum;
        return extent.z > extent.y * 1.2 ? UpAxis::Z : UpAxis::Y;
    }

    void finish(MappingSuggestion& out) const {
        for (const ColumnKey& key : mappableColumns())
            if (!out.mapping.columns.count(key))
                out.unmapped.push_back(key);
        const double total = static_cast<double>(mappableColumns().size());
        const double mapped = static_cast<double>(out.mapping.columns.size()) -
                              0.5 * static_cast<double>(out.byTopology.size());
        out.confidence = mapped / total;
        out.sure = out.unmapped.empty() && out.byTopology.empty() &&
                   resolveMapping(out.mapping, m_clip).ok();
    }

    const Clip& m_clip;
    std::vector<JointName> m_names;
    std::vector<int> m_depth;
};

} // namespace

MappingSuggestion suggestMapping(const Clip& clip) {
    return Suggester(clip).run();
}

} // namespace kg::core
