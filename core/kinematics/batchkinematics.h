#pragma once
// Forward kinematics of four frames at once, one frame per SIMD lane (the notator's and the
// synthesizer's inner loop). Same conventions and results as ForwardKinematicsJob (to rounding);
// the workspace is allocated once, at construction, and reused for every batch.

#include "bvh/skeleton.h"

#include <array>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace kg::core {

class BatchForwardKinematics {
public:
    static constexpr int kLanes = 4;

    // `skeleton` must outlive this object. `wanted`: the nodes whose positions are read (their
    // ancestors are computed too; others are skipped). Empty: every node.
    explicit BatchForwardKinematics(const Skeleton& skeleton, std::span<const int> wanted = {});

    // Solves the frames whose channel rows are given (each skeleton.channelCount values; up to
    // kLanes rows, the unused lanes repeat the last row).
    void run(std::span<const double* const> rows);
    // The world position of `node` in lane `lane` after run().
    glm::dvec3 position(int node, int lane) const {
        const double* p = m_positions.data() + static_cast<std::size_t>(node) * 3 * kLanes;
        return {p[lane], p[kLanes + lane], p[2 * kLanes + lane]};
    }

private:
    const Skeleton& m_skeleton;
    std::vector<int> m_order;         // nodes to solve, parents first
    std::vector<bool> m_rotationUsed; // whether a node's world rotation is needed by a child
    std::vector<double> m_positions;  // node * 3 * kLanes
    std::vector<double> m_rotations;  // node * 9 * kLanes
};

} // namespace kg::core
