#include "mapping/mappingtopology.h"

#include "bvh/skeleton.h"
#include "kinematics/forwardkinematics.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <optional>

namespace kg::core {
namespace {

// A pair of branches of one joint that mirror each other: a limb on each side.
struct LimbPair {
    int branch = -1;      // the joint they leave
    int first[2]{-1, -1}; // the first joint of each branch
    double reach = 0;     // how far the branches reach from the joint, at rest
};

constexpr double kTolerance = 0.15; // of an offset's length, per axis (docs/notation.md)
// A body's joints branch a few ways (a hand into five fingers, MakeHuman's head into its face)
// and its limbs are a few dozen joints long: a hostile file's star of ten thousand children or
// chain of a million is not searched.
constexpr std::size_t kMaxBranches = 32;
constexpr std::size_t kMaxChain = 64;

class Shape {
public:
    explicit Shape(const Clip& clip) : m_clip(clip) {
        const std::size_t n = clip.nodes.size();
        m_children.resize(n);
        m_rest.assign(n, glm::dvec3(0.0));
        for (std::size_t i = 0; i < n; ++i)
            if (const int p = clip.nodes[i].parent; p >= 0) {
                m_children[static_cast<std::size_t>(p)].push_back(static_cast<int>(i));
                m_rest[i] = m_rest[static_cast<std::size_t>(p)] + clip.nodes[i].offset;
            }
        m_reach.assign(n, 0.0);
        for (std::size_t i = n; i-- > 0;) // children come after their parents
            for (int c : m_children[i])
                m_reach[i] = std::max(m_reach[i], m_reach[static_cast<std::size_t>(c)] +
                                                      glm::length(offset(c)));
        m_pose = m_rest;
        if (Result<Skeleton> skeleton = compileSkeleton(clip); skeleton && clip.frameCount > 0) {
            std::vector<glm::dmat3> rotations(skeleton->size());
            std::vector<glm::dvec3> positions(skeleton->size());
            if (ForwardKinematicsJob{
                    &*skeleton, {clip.frame(0), skeleton->channelCount}, positions, rotations}
                    .run())
                m_pose = positions;
        }
    }

    std::vector<ColumnKey> fill(JointMapping& mapping) {
        std::vector<LimbPair> pairs = limbPairs();
        if (pairs.size() < 2)
            return {};
        // The two pairs reaching furthest are the legs and the arms: the legs branch nearer the
        // root.
        std::sort(pairs.begin(), pairs.end(),
                  [](const LimbPair& a, const LimbPair& b) { return a.reach > b.reach; });
        LimbPair legs = pairs[0], arms = pairs[1];
        if (depth(arms.branch) < depth(legs.branch))
            std::swap(legs, arms);
        if (!descends(arms.branch, legs.branch) && arms.branch != legs.branch)
            return {};
        const int neck = spineAbove(arms);
        std::vector<ColumnKey> filled;
        const glm::dvec3 left = leftOf(legs, arms, neck);
        const bool legsSwap = firstIsRight(legs, left);
        // The arms' sides from the hips' (left hip minus right hip), not from the toes: a dancer's
        // feet turn out, the torso turns with the hips.
        const std::vector<int> leftLeg = chainFrom(legs.first[legsSwap ? 1 : 0], legs.branch),
                               rightLeg = chainFrom(legs.first[legsSwap ? 0 : 1], legs.branch);
        const glm::dvec3 hips = leftLeg.empty() || rightLeg.empty()
                                    ? left
                                    : (*m_sides)[static_cast<std::size_t>(leftLeg.front())] -
                                          (*m_sides)[static_cast<std::size_t>(rightLeg.front())];
        const bool armsSwap = firstIsRight(arms, glm::length(hips) > 0 ? hips : left);
        for (int k = 0; k < 2; ++k) {
            const Side side = (k == 0) != legsSwap ? Side::Left : Side::Right;
            leg(side, legs.first[k], legs.branch, mapping, filled);
        }
        for (int k = 0; k < 2; ++k) {
            const Side side = (k == 0) != armsSwap ? Side::Left : Side::Right;
            arm(side, arms.first[k], arms.branch, mapping, filled);
        }
        if (neck >= 0) {
            put(mapping, filled, {Side::Centre, BodyPart::Torso}, legs.branch, neck);
            put(mapping, filled, {Side::Centre, BodyPart::Head}, neck, headTop(neck));
        }
        return filled;
    }

private:
    glm::dvec3 offset(int n) const { return m_clip.nodes[static_cast<std::size_t>(n)].offset; }
    int parent(int n) const { return m_clip.nodes[static_cast<std::size_t>(n)].parent; }
    int depth(int n) const {
        int d = 0;
        for (int p = parent(n); p >= 0; p = parent(p))
            ++d;
        return d;
    }
    bool descends(int node, int ancestor) const {
        for (int p = parent(node); p >= 0; p = parent(p))
            if (p == ancestor)
                return true;
        return false;
    }

    // Whether the pair's first branch is the right one: the first of its joints that stands
    // apart from the other branch's (MakeHuman's two pelvis joints share one place) lies less
    // far toward `left`.
    bool firstIsRight(const LimbPair& pair, const glm::dvec3& left) const {
        const std::vector<int> a = chainFrom(pair.first[0], pair.branch),
                               b = chainFrom(pair.first[1], pair.branch);
        for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
            const double across = glm::dot((*m_sides)[static_cast<std::size_t>(a[k])] -
                                               (*m_sides)[static_cast<std::size_t>(b[k])],
                                           left);
            if (std::fabs(across) > 1e-9)
                return across < 0;
        }
        return false;
    }

    double mismatch(int a, int b) const {
        const glm::dvec3 x = offset(a), y = offset(b);
        const double length = std::max(glm::length(x), glm::length(y));
        if (length == 0.0)
            return 0.0;
        const glm::dvec3 d = glm::abs(glm::abs(x) - glm::abs(y));
        return std::max({d.x, d.y, d.z}) / length;
    }

    // How many joints of the two subtrees pair up as mirror images, each child with its closest
    // match; 0 when `a` and `b` themselves do not.
    int mirrored(int a, int b, int levels) const {
        if (mismatch(a, b) > kTolerance)
            return 0;
        int count = 1;
        if (levels == 0)
            return count;
        for (int ca : m_children[static_cast<std::size_t>(a)]) {
            std::pair<double, int> best{kTolerance, -1};
            for (int cb : m_children[static_cast<std::size_t>(b)])
                best = std::min(best, std::pair{mismatch(ca, cb), cb});
            if (best.second >= 0)
                count += mirrored(ca, best.second, levels - 1);
        }
        return count;
    }

    // Pairs of a joint's branches that mirror each other across it, three joints deep at least,
    // and are not inside another such pair (fingers inside arms, toes inside legs).
    std::vector<LimbPair> limbPairs() const {
        std::vector<LimbPair> out;
        std::vector<char> inside(m_clip.nodes.size(), 0);
        for (std::size_t j = 0; j < m_clip.nodes.size(); ++j) {
            if (j > 0 && inside[static_cast<std::size_t>(parent(static_cast<int>(j)))])
                inside[j] = 1;
            const std::vector<int>& kids = m_children[j];
            if (inside[j] || kids.size() > kMaxBranches)
                continue;
            for (std::size_t x = 0; x < kids.size(); ++x)
                for (std::size_t y = x + 1; y < kids.size(); ++y) {
                    const int a = kids[x], b = kids[y];
                    if (mirrored(a, b, 8) < 3 || !apart(a, b, static_cast<int>(j)))
                        continue;
                    const double reach =
                        std::min(m_reach[static_cast<std::size_t>(a)] + glm::length(offset(a)),
                                 m_reach[static_cast<std::size_t>(b)] + glm::length(offset(b)));
                    out.push_back({static_cast<int>(j), {a, b}, reach});
                }
            // Everything below a pair found here is inside it.
            for (const LimbPair& pair : out)
                if (pair.branch == static_cast<int>(j))
                    for (int f : pair.first)
                        markInside(f, inside);
        }
        return out;
    }

    void markInside(int node, std::vector<char>& inside) const {
        std::vector<int> stack{node};
        while (!stack.empty()) {
            const int n = stack.back();
            stack.pop_back();
            inside[static_cast<std::size_t>(n)] = 1;
            for (int c : m_children[static_cast<std::size_t>(n)])
                stack.push_back(c);
        }
    }

    // Whether two branches stand on opposite sides of their joint along some axis, at rest,
    // somewhere in their first three joints (CMU's hip joints sit on the root itself).
    bool apart(int a, int b, int branch) const {
        for (int level = 0; level < 3 && a >= 0 && b >= 0; ++level) {
            const glm::dvec3 x = m_rest[static_cast<std::size_t>(a)] -
                                 m_rest[static_cast<std::size_t>(branch)],
                             y = m_rest[static_cast<std::size_t>(b)] -
                                 m_rest[static_cast<std::size_t>(branch)];
            const double least = 0.2 * std::max(glm::length(x), glm::length(y));
            for (int axis = 0; axis < 3; ++axis)
                if (x[axis] * y[axis] < 0 && std::fabs(x[axis]) > least &&
                    std::fabs(y[axis]) > least)
                    return true;
            a = mainChild(a);
            b = mainChild(b);
        }
        return false;
    }

    // The child reaching furthest: the way a limb goes on (not a thumb, not an eye).
    int mainChild(int node) const {
        int best = -1;
        double reach = -1;
        for (int c : m_children[static_cast<std::size_t>(node)]) {
            const double r = m_reach[static_cast<std::size_t>(c)] + glm::length(offset(c));
            if (r > reach) {
                reach = r;
                best = c;
            }
        }
        return best;
    }

    // The chain from `first` along the main children, joints at the same place as the one
    // before them (or as `from`) left out.
    std::vector<int> chainFrom(int first, int from) const {
        std::vector<int> chain;
        glm::dvec3 last = m_rest[static_cast<std::size_t>(from)];
        for (int n = first; n >= 0 && chain.size() < kMaxChain; n = mainChild(n)) {
            if (glm::distance(m_rest[static_cast<std::size_t>(n)], last) > 1e-9)
                chain.push_back(n);
            last = m_rest[static_cast<std::size_t>(n)];
        }
        return chain;
    }

    double along(const std::vector<int>& chain, std::size_t from, std::size_t to) const {
        double sum = 0;
        for (std::size_t k = from + 1; k <= to; ++k)
            sum += glm::distance(m_rest[static_cast<std::size_t>(chain[k])],
                                 m_rest[static_cast<std::size_t>(chain[k - 1])]);
        return sum;
    }

    // The proximal (shoulder or hip) and middle (elbow or knee) joints before `end` (wrist or
    // ankle) on the chain: upper and lower limb are nearly equal in length, and together they
    // are most of the way (a collar bone or a pelvis bone before them makes the upper one too
    // long; the two halves of a forearm split by a twist joint are equal, but short).
    std::optional<std::pair<std::size_t, std::size_t>> upperAndMiddle(const std::vector<int>& chain,
                                                                      std::size_t end) const {
        std::optional<std::pair<std::size_t, std::size_t>> best;
        const double whole = along(chain, 0, end);
        double bestScore = 1e300;
        for (std::size_t s = 0; s + 1 < end; ++s)
            for (std::size_t m = s + 1; m < end; ++m) {
                const double upper = along(chain, s, m), lower = along(chain, m, end);
                if (upper <= 0 || lower <= 0)
                    continue;
                const double score =
                    std::fabs(std::log(upper / lower)) + (1.0 - (upper + lower) / whole);
                if (score < bestScore) {
                    bestScore = score;
                    best = std::pair{s, m};
                }
            }
        return best;
    }

    double turnAt(const std::vector<int>& chain, std::size_t k) const {
        const glm::dvec3 in = m_rest[static_cast<std::size_t>(chain[k])] -
                              m_rest[static_cast<std::size_t>(chain[k - 1])],
                         out = m_rest[static_cast<std::size_t>(chain[k + 1])] -
                               m_rest[static_cast<std::size_t>(chain[k])];
        return std::acos(std::clamp(glm::dot(glm::normalize(in), glm::normalize(out)), -1.0, 1.0));
    }

    // The ankle on a leg's chain: where it turns most toward the toes, by more than `least`
    // radians, in its lower half (a pelvis bone turns into the thigh at the top; toes bend a
    // little below); where it never does, the joint before the toe.
    std::size_t ankleOf(const std::vector<int>& chain, double least) const {
        std::size_t ankle = chain.size() - 2;
        const double whole = along(chain, 0, chain.size() - 1);
        for (std::size_t k = 1; k + 1 < chain.size(); ++k)
            if (along(chain, 0, k) >= 0.5 * whole && turnAt(chain, k) > least) {
                least = turnAt(chain, k);
                ankle = k;
            }
        return ankle;
    }

    void leg(Side side, int first, int branch, JointMapping& mapping,
             std::vector<ColumnKey>& filled) const {
        const std::vector<int> chain = chainFrom(first, branch);
        if (chain.size() < 4)
            return;
        const std::size_t ankle = ankleOf(chain, 35.0 * 3.14159265358979 / 180.0);
        const auto upper = upperAndMiddle(chain, ankle);
        if (!upper || ankle + 1 >= chain.size())
            return;
        put(mapping, filled, {side, BodyPart::Thigh}, chain[upper->first], chain[upper->second]);
        put(mapping, filled, {side, BodyPart::LowerLeg}, chain[upper->second], chain[ankle]);
        put(mapping, filled, {side, BodyPart::Foot}, chain[ankle], chain[ankle + 1]);
    }

    void arm(Side side, int first, int branch, JointMapping& mapping,
             std::vector<ColumnKey>& filled) const {
        const std::vector<int> chain = chainFrom(first, branch);
        if (chain.size() < 3)
            return;
        // The wrist: the first joint past the elbow where fingers branch (two children or more:
        // a thumb and the others) or where the chain goes on at under half the length of the
        // step before it (a hand with one finger chain), else the chain's last joint (not an End
        // Site).
        std::size_t wrist = chain.size() - 1;
        if (m_clip.nodes[static_cast<std::size_t>(chain[wrist])].endSite)
            --wrist;
        for (std::size_t k = 2; k + 1 < chain.size(); ++k)
            if (m_children[static_cast<std::size_t>(chain[k])].size() >= 2 ||
                along(chain, k, k + 1) < 0.5 * along(chain, k - 1, k)) {
                wrist = k;
                break;
            }
        const auto upper = upperAndMiddle(chain, wrist);
        if (!upper)
            return;
        put(mapping, filled, {side, BodyPart::UpperArm}, chain[upper->first], chain[upper->second]);
        put(mapping, filled, {side, BodyPart::LowerArm}, chain[upper->second], chain[wrist]);
        const glm::dvec3 forearm = m_rest[static_cast<std::size_t>(chain[wrist])] -
                                   m_rest[static_cast<std::size_t>(chain[upper->second])];
        put(mapping, filled, {side, BodyPart::Hand}, chain[wrist], handEnd(chain[wrist], forearm));
    }

    // The hand's end: of the wrist's branches the one going on most along the forearm (the
    // middle finger, not the thumb), at its first joint away from the wrist's place.
    int handEnd(int wrist, const glm::dvec3& forearm) const {
        int best = -1;
        double straightest = -2;
        for (int c : m_children[static_cast<std::size_t>(wrist)]) {
            int away = c;
            while (away >= 0 && glm::distance(m_rest[static_cast<std::size_t>(away)],
                                              m_rest[static_cast<std::size_t>(wrist)]) == 0.0)
                away = mainChild(away);
            if (away < 0)
                continue;
            const glm::dvec3 d =
                m_rest[static_cast<std::size_t>(away)] - m_rest[static_cast<std::size_t>(wrist)];
            const double cosine = glm::dot(d, forearm) / (glm::length(d) * glm::length(forearm));
            if (cosine > straightest) {
                straightest = cosine;
                best = away;
            }
        }
        return best;
    }

    // The first joint of the spine above the arms' branch: its branch reaching furthest but the
    // arms (the neck; the head where there is no neck).
    int spineAbove(const LimbPair& arms) const {
        int best = -1;
        double reach = -1;
        for (int c : m_children[static_cast<std::size_t>(arms.branch)])
            if (c != arms.first[0] && c != arms.first[1] &&
                m_reach[static_cast<std::size_t>(c)] + glm::length(offset(c)) > reach) {
                reach = m_reach[static_cast<std::size_t>(c)] + glm::length(offset(c));
                best = c;
            }
        return best;
    }

    // From the neck up the chain to the head's top. Where it branches (eyes, jaw) it goes on
    // only into a branch that keeps the chain's way and reaches further than the others (a
    // head-top joint beside the eyes), else the joint there is the top; an End Site under a quarter
    // of the step before it is no further top (Mixamo's HeadTop_End joint ends in one a centimetre
    // long).
    int headTop(int neck) const {
        int at = neck;
        for (std::size_t guard = 0; guard < kMaxChain; ++guard) {
            const int next = upwardBranch(at);
            if (next < 0 || glm::length(offset(next)) == 0.0)
                break;
            if (m_clip.nodes[static_cast<std::size_t>(next)].endSite && at != neck &&
                glm::length(offset(next)) < 0.25 * glm::length(offset(at)))
                break;
            at = next;
        }
        return at == neck ? -1 : at;
    }

    // The child that goes on the way the chain came (within 25 degrees) and reaches a third
    // further than any other; -1 where there is none.
    int upwardBranch(int at) const {
        const std::vector<int>& kids = m_children[static_cast<std::size_t>(at)];
        if (kids.empty())
            return -1;
        if (kids.size() == 1)
            return kids.front();
        const glm::dvec3 way = offset(at);
        if (glm::length(way) == 0.0)
            return -1;
        auto reachOf = [&](int c) {
            return m_reach[static_cast<std::size_t>(c)] + glm::length(offset(c));
        };
        auto cosine = [&](int c) {
            const double l = glm::length(offset(c));
            return l > 0 ? glm::dot(way, offset(c)) / (glm::length(way) * l) : -1.0;
        };
        int best = -1;
        for (int c : kids)
            if (best < 0 || cosine(c) > cosine(best))
                best = c;
        if (cosine(best) < 0.9)
            return -1;
        for (int c : kids)
            if (c != best && 1.3 * reachOf(c) > reachOf(best))
                return -1;
        return best;
    }

    // Left = up x forward: up from the pelvis to the neck, forward where the toes point. In the
    // rest pose where the feet point mostly across the body's length there (a rest pose may lie
    // down or spread the legs, as Bandai Namco's does), else in the first frame; the pose it is
    // read in is kept for telling the sides apart.
    glm::dvec3 leftOf(const LimbPair& legs, const LimbPair& arms, int neck) {
        for (const std::vector<glm::dvec3>* pose : {&m_rest, &m_pose})
            if (auto left = leftIn(*pose, legs, neck);
                left && across(*pose, legs, *left) && across(*pose, arms, *left)) {
                m_sides = pose;
                return *left;
            }
        m_sides = &m_pose;
        return {1, 0, 0};
    }

    // Whether the pair's branches stand apart along `left` in `pose` (Bandai Namco's rest pose
    // parts the hips along one axis and the shoulders along another: no sides to read there).
    bool across(const std::vector<glm::dvec3>& pose, const LimbPair& pair,
                const glm::dvec3& left) const {
        const std::vector<int> a = chainFrom(pair.first[0], pair.branch),
                               b = chainFrom(pair.first[1], pair.branch);
        for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
            const glm::dvec3 d =
                pose[static_cast<std::size_t>(a[k])] - pose[static_cast<std::size_t>(b[k])];
            if (glm::length(d) > 1e-9)
                return std::fabs(glm::dot(glm::normalize(d), left)) > 0.7;
        }
        return false;
    }

    std::optional<glm::dvec3> leftIn(const std::vector<glm::dvec3>& pose, const LimbPair& legs,
                                     int neck) const {
        const glm::dvec3 pelvis = pose[static_cast<std::size_t>(legs.branch)];
        if (neck < 0 || glm::length(pose[static_cast<std::size_t>(neck)] - pelvis) == 0.0)
            return std::nullopt;
        const glm::dvec3 up = glm::normalize(pose[static_cast<std::size_t>(neck)] - pelvis);
        glm::dvec3 forward(0.0);
        for (int first : legs.first) {
            const std::vector<int> chain = chainFrom(first, legs.branch);
            if (chain.size() < 3)
                return std::nullopt;
            const std::size_t ankle = ankleOf(chain, -1.0); // from the ankle to the chain's end
            const glm::dvec3 toe = pose[static_cast<std::size_t>(chain.back())] -
                                   pose[static_cast<std::size_t>(chain[ankle])];
            const glm::dvec3 across = toe - up * glm::dot(toe, up);
            if (glm::length(across) < 0.5 * glm::length(toe))
                return std::nullopt; // the foot points along the body: no front to read
            forward += across;
        }
        if (glm::length(forward) < 1e-9)
            return std::nullopt;
        return glm::normalize(glm::cross(up, glm::normalize(forward)));
    }

    void put(JointMapping& mapping, std::vector<ColumnKey>& filled, ColumnKey key, int proximal,
             int distal) const {
        if (mapping.columns.count(key) || proximal < 0 || distal < 0 || proximal == distal)
            return;
        mapping.columns[key] = {m_clip.displayName(proximal), m_clip.displayName(distal)};
        filled.push_back(key);
    }

    const Clip& m_clip;
    std::vector<std::vector<int>> m_children;
    std::vector<glm::dvec3> m_rest, m_pose; // at rest (the root at the origin), in frame 0
    const std::vector<glm::dvec3>* m_sides = &m_rest; // the one left and right are read in
    std::vector<double> m_reach; // the furthest path length from a joint down to a descendant
};

} // namespace

std::vector<ColumnKey> mapByTopology(const Clip& clip, UpAxis, JointMapping& mapping) {
    return Shape(clip).fill(mapping);
}

} // namespace kg::core
