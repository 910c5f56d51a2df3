#include "mapping/mappingsuggest.h"

#include "bvh/skeleton.h"
#include "kinematics/forwardkinematics.h"
#include "mapping/jointnames.h"
#include "mapping/mappingtopology.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>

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
            {"leg", "lowerleg", "loleg", "shin", "knee", "calf"},
            {"ankle", "foot"},
            {"toebase", "toe", "toes", "ball", "footend", "toeend", "toe1", "foot"},
            {"arm", "upperarm", "uparm", "shldr", "shoulder"},
            {"forearm", "lowerarm", "loarm", "elbow"},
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
        m_rest.reserve(clip.nodes.size());
        for (std::size_t i = 0; i < clip.nodes.size(); ++i) {
            m_names.push_back(clip.nodes[i].endSite ? JointName{}
                                                    : parseJointName(clip.nodes[i].name));
            m_rest.push_back(glm::dvec3(0.0)); // parents come first in a clip
            m_children.emplace_back();
            if (clip.nodes[i].parent >= 0) {
                m_depth[i] = m_depth[static_cast<size_t>(clip.nodes[i].parent)] + 1;
                m_rest[i] =
                    m_rest[static_cast<size_t>(clip.nodes[i].parent)] + clip.nodes[i].offset;
                m_children[static_cast<size_t>(clip.nodes[i].parent)].push_back(
                    static_cast<int>(i));
            }
        }
        orderTree();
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
        mirrorMissingSides(out.mapping);
        out.mapping.name = "suggested (" + out.family + ")";
        out.mapping.up = upAxis(out.mapping);
        applyShape(out);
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
    // The skeleton's shape alone (docs/notation.md "Shape"): where names mostly failed it places
    // every column they left; elsewhere it checks them (a named column whose proximal joint the
    // shape puts elsewhere is in doubt: names shuffled, or a word read the wrong way) and
    // proposes what names and mirrors left out (in doubt, for the user to check).
    void applyShape(MappingSuggestion& out) {
        JointMapping shape;
        mapByTopology(m_clip, out.mapping.up, shape);
        const bool namesFailed = out.mapping.columns.size() < mappableColumns().size() / 2;
        if (!namesFailed)
            findConflicts(out.mapping, shape);
        for (const auto& [key, joints] : shape.columns)
            if (!out.mapping.columns.count(key) && !m_notInRig.count(key)) {
                out.mapping.columns[key] = joints;
                out.byTopology.push_back(key);
            }
    }

    // By the order of a walk through the tree (a subtree's nodes come between its root's entry
    // and exit): a hostile file's chain of 50,000 joints all named alike is not walked up once
    // per candidate.
    bool descends(int node, int ancestor) const {
        if (node < 0 || ancestor < 0 || node == ancestor)
            return false;
        const auto n = static_cast<std::size_t>(node), a = static_cast<std::size_t>(ancestor);
        return m_enter[a] < m_enter[n] && m_exit[n] <= m_exit[a];
    }

    void orderTree() {
        const std::size_t count = m_clip.nodes.size();
        m_enter.assign(count, 0);
        m_exit.assign(count, 0);
        std::size_t clock = 0;
        std::vector<std::pair<int, std::size_t>> stack; // node, next child to visit
        for (std::size_t root = 0; root < count; ++root) {
            if (m_clip.nodes[root].parent >= 0)
                continue;
            stack.push_back({static_cast<int>(root), 0});
            m_enter[root] = clock++;
            while (!stack.empty()) {
                auto& [node, next] = stack.back();
                const std::vector<int>& kids = m_children[static_cast<std::size_t>(node)];
                if (next < kids.size()) {
                    const int child = kids[next++];
                    m_enter[static_cast<std::size_t>(child)] = clock++;
                    stack.push_back({child, 0});
                } else {
                    m_exit[static_cast<std::size_t>(node)] = clock++;
                    stack.pop_back();
                }
            }
        }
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

    const std::vector<int>& children(int node) const {
        return m_children[static_cast<std::size_t>(node)];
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
    void put(JointMapping& mapping, ColumnKey key, int proximal, int distal) {
        if (proximal < 0 || distal < 0 || !descends(distal, proximal))
            return;
        glm::dvec3 rest(0.0);
        for (int n = distal; n != proximal; n = m_clip.nodes[static_cast<size_t>(n)].parent)
            rest += m_clip.nodes[static_cast<size_t>(n)].offset;
        if (glm::length(rest) > 0.0)
            mapping.columns[key] = {nameOf(proximal), nameOf(distal)};
        else
            m_notInRig[key] = {proximal, distal,
                               nameOf(proximal) + " and " + nameOf(distal) +
                                   " sit on one point at rest: the segment has no direction"};
    }

    // The node that mirrors `node` across the body: below the nearest ancestor with a second
    // branch whose offsets match those on the way down to `node` in size (a rig's left and
    // right are built alike; a capture's own rig only nearly so: CMU's differ by 4 %), on the
    // other side of that ancestor. Of several such branches the closest; -1 when none.
    int mirrorOf(int node) const {
        if (node < 0)
            return -1;
        std::vector<int> path; // from just below an ancestor down to `node`
        for (int n = node; n >= 0 && path.size() < kMirrorDepth;
             n = m_clip.nodes[static_cast<size_t>(n)].parent) {
            path.insert(path.begin(), n);
            const int ancestor = m_clip.nodes[static_cast<size_t>(n)].parent;
            if (ancestor < 0)
                return -1;
            std::pair<double, int> best{1e300, -1};
            for (int start : children(ancestor)) {
                const double first = mirrorMismatch(start, path.front());
                if (start == path.front() || first > kMirrorTolerance)
                    continue;
                const auto found = mirrorPath(start, path, 1);
                if (found.second >= 0 && acrossTheBody(path, found.second, ancestor))
                    best = std::min(best, std::pair{first + found.first, found.second});
            }
            if (best.second >= 0)
                return best.second;
        }
        return -1;
    }

    static constexpr double kMirrorTolerance = 0.15; // of an offset's length, per axis
    // The longest way searched from a branch to a mirrored joint: a body's longest, pelvis to
    // fingertip, is under 20 joints; a hostile file's million nested joints are not searched.
    static constexpr std::size_t kMirrorDepth = 32;

    // Whether the joints of `path` and those above `end` to the same depth stand on opposite
    // sides of their branching joint at rest, one pair at least, along some axis, each by a fifth
    // of its distance from it (an identical copy of a branch does not; a leg's hips do, where
    // its ankles are too near the middle to say).
    bool acrossTheBody(const std::vector<int>& path, int end, int branch) const {
        for (auto k = path.size(); k-- > 0; end = m_clip.nodes[static_cast<size_t>(end)].parent) {
            const glm::dvec3 x = m_rest[static_cast<size_t>(path[k])] -
                                 m_rest[static_cast<size_t>(branch)],
                             y = m_rest[static_cast<size_t>(end)] -
                                 m_rest[static_cast<size_t>(branch)];
            const double least = 0.2 * std::max(glm::length(x), glm::length(y));
            for (int axis = 0; axis < 3; ++axis)
                if (x[axis] * y[axis] < 0 && std::fabs(x[axis]) > least &&
                    std::fabs(y[axis]) > least)
                    return true;
        }
        return false;
    }

    // How far two offsets are from mirror images: the largest difference of an axis's size, as
    // a share of the longer offset.
    double mirrorMismatch(int a, int b) const {
        const glm::dvec3 x = m_clip.nodes[static_cast<size_t>(a)].offset,
                         y = m_clip.nodes[static_cast<size_t>(b)].offset;
        const double length = std::max(glm::length(x), glm::length(y));
        if (length == 0.0)
            return 0.0;
        const glm::dvec3 d = glm::abs(glm::abs(x) - glm::abs(y));
        return std::max({d.x, d.y, d.z}) / length;
    }

    // The closest mirror image of path[i..] below `at`: (its total mismatch, its last joint), or
    // (infinity, -1) where some step has no child within the tolerance. Every child within it is
    // tried (MakeHuman's hands have metacarpals with equal offsets and different fingers).
    std::pair<double, int> mirrorPath(int at, const std::vector<int>& path, std::size_t i) const {
        if (i == path.size())
            return {0.0, at};
        std::pair<double, int> best{1e300, -1};
        for (int child : children(at))
            if (const double mismatch = mirrorMismatch(child, path[i]);
                mismatch <= kMirrorTolerance)
                if (auto below = mirrorPath(child, path, i + 1); below.second >= 0)
                    best = std::min(best, std::pair{mismatch + below.first, below.second});
        return best;
    }

    // The mirror of a segment (proximal -> distal) whose proximal joint mirrors to `start`: down
    // from there along the mirror image of the way from `proximal` to `distal`.
    int mirrorBelow(int start, int proximal, int distal) const {
        if (start < 0 || distal < 0)
            return -1;
        std::vector<int> path;
        for (int n = distal; n != proximal && n >= 0;
             n = m_clip.nodes[static_cast<size_t>(n)].parent) {
            path.insert(path.begin(), n);
            if (path.size() > kMirrorDepth)
                return -1;
        }
        return mirrorPath(start, path, 0).second;
    }

    void findConflicts(const JointMapping& named, const JointMapping& shape) {
        for (const auto& [key, joints] : named.columns) {
            auto other = shape.columns.find(key);
            if (other != shape.columns.end() && other->second.proximal != joints.proximal)
                m_conflicts[key] = joints.proximal + " -> " + joints.distal +
                                   " by name, but the skeleton's shape puts it at " +
                                   other->second.proximal + " -> " + other->second.distal;
        }
    }

    // A side's column that names left unmapped, as the mirror of the other side's.
    void mirrorMissingSides(JointMapping& mapping) {
        for (const ColumnKey& key : mappableColumns()) {
            if (key.side == Side::Centre || mapping.columns.count(key) || m_notInRig.count(key))
                continue;
            const ColumnKey other{key.side == Side::Left ? Side::Right : Side::Left, key.part};
            if (auto none = m_notInRig.find(other); none != m_notInRig.end()) {
                // Nor on this side, where the mirror image has no length either.
                const int proximal = mirrorOf(none->second.proximal);
                put(mapping, key, proximal,
                    mirrorBelow(proximal, none->second.proximal, none->second.distal));
                continue;
            }
            auto named = mapping.columns.find(other);
            if (named == mapping.columns.end() || m_mirrored.count(other))
                continue;
            const int from = findNode(m_clip, named->second.proximal);
            const int proximal = mirrorOf(from);
            put(mapping, key, proximal,
                mirrorBelow(proximal, from, findNode(m_clip, named->second.distal)));
            if (mapping.columns.count(key))
                m_mirrored[key] = columnKeyText(other) + " (" + named->second.proximal + " -> " +
                                  named->second.distal + ")";
        }
    }

    void legs(Side side, JointMapping& mapping) {
        const int hip = find(Role::Hip, side, -1);
        const int knee = find(Role::Knee, side, hip);
        const int ankle = find(Role::Ankle, side, knee);
        put(mapping, {side, BodyPart::Thigh}, hip, knee);
        put(mapping, {side, BodyPart::LowerLeg}, knee, ankle);
        put(mapping, {side, BodyPart::Foot}, ankle, awayFrom(endBelow(ankle, Role::Toe)));
    }

    void arms(Side side, JointMapping& mapping) {
        const int shoulder = find(Role::Shoulder, side, -1);
        const int elbow = find(Role::Elbow, side, shoulder);
        const int wrist = find(Role::Wrist, side, elbow);
        put(mapping, {side, BodyPart::UpperArm}, shoulder, elbow);
        put(mapping, {side, BodyPart::LowerArm}, elbow, wrist);
        put(mapping, {side, BodyPart::Hand}, wrist, awayFrom(endBelow(wrist, Role::HandEnd)));
    }

    void spineAndHead(int pelvis, JointMapping& mapping) {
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
        for (const ColumnKey& key : mappableColumns()) {
            out.evidence.push_back(evidenceFor(out, key));
            if (!out.mapping.columns.count(key))
                out.unmapped.push_back(key);
        }
        const double total = static_cast<double>(mappableColumns().size());
        const double mapped = static_cast<double>(out.mapping.columns.size()) -
                              0.5 * static_cast<double>(out.byTopology.size());
        out.confidence = mapped / total;
        if (Result<ResolvedMapping> resolved = resolveMapping(out.mapping, m_clip); !resolved)
            out.unresolved = resolved.error().message;
        out.sure = out.doubts().empty() && out.unresolved.empty();
    }

    ColumnEvidence evidenceFor(const MappingSuggestion& out, const ColumnKey& key) const {
        auto mapped = out.mapping.columns.find(key);
        if (mapped == out.mapping.columns.end()) {
            if (auto none = m_notInRig.find(key); none != m_notInRig.end())
                return {key, MappingEvidence::NotInRig, none->second.why};
            return {key, MappingEvidence::Missing,
                    "no joint is named for it, and no other side or shape places it"};
        }
        const std::string joints = mapped->second.proximal + " -> " + mapped->second.distal;
        if (auto conflict = m_conflicts.find(key); conflict != m_conflicts.end())
            return {key, MappingEvidence::Conflict, conflict->second};
        if (std::find(out.byTopology.begin(), out.byTopology.end(), key) != out.byTopology.end())
            return {key, MappingEvidence::Shape,
                    joints + " from the hierarchy's shape alone (names say nothing)"};
        if (auto mirror = m_mirrored.find(key); mirror != m_mirrored.end())
            return {key, MappingEvidence::Mirror, joints + ", mirroring " + mirror->second};
        return {key, MappingEvidence::Name, joints + " by name"};
    }

    const Clip& m_clip;
    std::vector<JointName> m_names;
    std::vector<int> m_depth;
    std::vector<glm::dvec3> m_rest; // rest positions, the root at the origin
    std::vector<std::vector<int>> m_children;
    std::vector<std::size_t> m_enter, m_exit; // a walk's clock on entering and leaving a node
    struct NoSegment {
        int proximal, distal;
        std::string why;
    };
    std::map<ColumnKey, NoSegment> m_notInRig;    // the rig has no such segment
    std::map<ColumnKey, std::string> m_mirrored;  // the column each mirrors
    std::map<ColumnKey, std::string> m_conflicts; // where names and shape disagree
};

} // namespace

MappingSuggestion suggestMapping(const Clip& clip) {
    return Suggester(clip).run();
}

std::vector<ColumnEvidence> MappingSuggestion::doubts() const {
    std::vector<ColumnEvidence> out;
    for (const ColumnEvidence& e : evidence)
        if (e.how == MappingEvidence::Shape || e.how == MappingEvidence::Missing ||
            e.how == MappingEvidence::Conflict)
            out.push_back(e);
    return out;
}

std::string_view evidenceName(MappingEvidence how) {
    switch (how) {
    case MappingEvidence::Name:
        return "name";
    case MappingEvidence::Mirror:
        return "mirror";
    case MappingEvidence::Shape:
        return "shape";
    case MappingEvidence::NotInRig:
        return "not in the rig";
    case MappingEvidence::Conflict:
        return "names against shape";
    case MappingEvidence::Missing:
        break;
    }
    return "missing";
}

} // namespace kg::core
