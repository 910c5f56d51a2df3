#include "mapping/mappingtopology.h"

#include "bvh/skeleton.h"
#include "kinematics/forwardkinematics.h"

#include <algorithm>
#include <glm/geometric.hpp>

namespace kg::core {
namespace {

class Topology {
public:
    Topology(const Clip& clip, UpAxis up) : m_clip(clip), m_upIndex(up == UpAxis::Y ? 1 : 2) {
        Result<Skeleton> skeleton = compileSkeleton(clip);
        if (!skeleton || clip.frameCount == 0)
            return;
        m_positions.resize(skeleton->size());
        std::vector<glm::dmat3> rotations(skeleton->size());
        if (!ForwardKinematicsJob{
                &*skeleton, {clip.frame(0), skeleton->channelCount}, m_positions, rotations}
                 .run())
            m_positions.clear();
    }

    std::vector<ColumnKey> fill(JointMapping& mapping) {
        std::vector<ColumnKey> filled;
        if (m_positions.empty())
            return filled;
        double low = up(0), high = up(0);
        for (std::size_t i = 0; i < m_positions.size(); ++i) {
            low = std::min(low, up(static_cast<int>(i)));
            high = std::max(high, up(static_cast<int>(i)));
        }
        const double height = std::max(high - low, 1e-9);
        std::vector<int> leaves = leafNodes();
        // Legs end in the lowest leaf on each side well below the root; arms in the leaf farthest
        // out on each side above it. Sides are first taken from X, then from the direction the
        // toes point (forward), which tells left from right whatever way the performer faces.
        int feet[2] = {-1, -1};
        int hands[2] = {-1, -1};
        for (int pass = 0; pass < 2; ++pass) {
            feet[0] = feet[1] = hands[0] = hands[1] = -1;
            for (int leaf : leaves) {
                const int side = lateralSigned(leaf) > 0 ? 0 : 1;
                if (up(0) - up(leaf) > 0.3 * height) {
                    if (feet[side] < 0 || up(leaf) < up(feet[side]))
                        feet[side] = leaf;
                } else if (up(leaf) > up(0) &&
                           (hands[side] < 0 || lateral(leaf) > lateral(hands[side]))) {
                    hands[side] = leaf;
                }
            }
            if (pass == 0)
                m_left = leftFromToes(feet);
        }
        limb(feet, {BodyPart::Thigh, BodyPart::LowerLeg, BodyPart::Foot}, mapping, filled);
        limb(hands, {BodyPart::UpperArm, BodyPart::LowerArm, BodyPart::Hand}, mapping, filled);
        torsoAndHead(leaves, mapping, filled);
        return filled;
    }

private:
    double up(int node) const { return m_positions[static_cast<size_t>(node)][m_upIndex]; }
    double lateralSigned(int node) const {
        return glm::dot(m_positions[static_cast<size_t>(node)] - m_positions[0], m_left);
    }
    double lateral(int node) const { return std::abs(lateralSigned(node)); }

    // Left = up x forward, forward being where the feet's last segments point (horizontally).
    glm::dvec3 leftFromToes(const int (&feet)[2]) const {
        glm::dvec3 upAxis(0.0);
        upAxis[m_upIndex] = 1.0;
        glm::dvec3 forward(0.0);
        for (int foot : feet) {
            if (foot < 0)
                continue;
            const std::vector<int> chain = chainTo(foot); // zero-length End Sites left out
            if (chain.size() < 2)
                continue;
            const glm::dvec3 toe = m_positions[static_cast<size_t>(chain.back())] -
                                   m_positions[static_cast<size_t>(chain[chain.size() - 2])];
            forward += toe - upAxis * glm::dot(toe, upAxis);
        }
        if (glm::length(forward) < 1e-9)
            return m_left;
        return glm::normalize(glm::cross(upAxis, glm::normalize(forward)));
    }

    std::vector<int> leafNodes() const {
        std::vector<bool> hasChild(m_clip.nodes.size(), false);
        for (const ClipNode& node : m_clip.nodes)
            if (node.parent >= 0)
                hasChild[static_cast<size_t>(node.parent)] = true;
        std::vector<int> out;
        for (std::size_t i = 0; i < hasChild.size(); ++i)
            if (!hasChild[i])
                out.push_back(static_cast<int>(i));
        return out;
    }

    // The nodes from the root down to `leaf`, leaving out those at the same place as their parent.
    std::vector<int> chainTo(int leaf) const {
        std::vector<int> chain;
        for (int n = leaf; n >= 0; n = m_clip.nodes[static_cast<size_t>(n)].parent)
            chain.push_back(n);
        std::reverse(chain.begin(), chain.end());
        std::vector<int> out;
        for (int n : chain)
            if (out.empty() || glm::distance(m_positions[static_cast<size_t>(n)],
                                             m_positions[static_cast<size_t>(out.back())]) > 1e-9)
                out.push_back(n);
        return out;
    }

    void put(JointMapping& mapping, std::vector<ColumnKey>& filled, ColumnKey key, int proximal,
             int distal) const {
        if (mapping.columns.count(key) || proximal < 0 || distal < 0)
            return;
        mapping.columns[key] = {m_clip.displayName(proximal), m_clip.displayName(distal)};
        filled.push_back(key);
    }

    // The last four joints of the chain to each end (left, right): proximal joint, middle, end,
    // tip.
    void limb(const int (&ends)[2], std::array<BodyPart, 3> parts, JointMapping& mapping,
              std::vector<ColumnKey>& filled) const {
        for (int i = 0; i < 2; ++i) {
            if (ends[i] < 0)
                continue;
            std::vector<int> chain = chainTo(ends[i]);
            if (chain.size() < 5)
                continue;
            const std::size_t n = chain.size();
            const Side side = i == 0 ? Side::Left : Side::Right;
            for (std::size_t k = 0; k < 3; ++k)
                put(mapping, filled, {side, parts[k]}, chain[n - 4 + k], chain[n - 3 + k]);
        }
    }

    void torsoAndHead(const std::vector<int>& leaves, JointMapping& mapping,
                      std::vector<ColumnKey>& filled) const {
        int top = -1;
        for (int leaf : leaves)
            if (top < 0 || up(leaf) > up(top))
                top = leaf;
        if (top < 0)
            return;
        std::vector<int> chain = chainTo(top);
        if (chain.size() < 3)
            return;
        const int neck = chain[chain.size() - 2];
        put(mapping, filled, {Side::Centre, BodyPart::Torso}, chain.front(), neck);
        put(mapping, filled, {Side::Centre, BodyPart::Head}, neck, top);
    }

    const Clip& m_clip;
    int m_upIndex;
    std::vector<glm::dvec3> m_positions;
    glm::dvec3 m_left{1.0, 0.0, 0.0};
};

} // namespace

std::vector<ColumnKey> mapByTopology(const Clip& clip, UpAxis up, JointMapping& mapping) {
    return Topology(clip, up).fill(mapping);
}

} // namespace kg::core
