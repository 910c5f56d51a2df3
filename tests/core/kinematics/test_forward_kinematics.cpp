// Forward kinematics against poses computed by hand (the rules of docs/rules.md section 1).

#include "testsupport.h"

#include "bvh/bvhreader.h"
#include "bvh/skeleton.h"
#include "kinematics/forwardkinematics.h"

using namespace kg::core;

namespace {

struct Pose {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dmat3> rotations;
};

Pose solve(const Clip& clip, std::size_t frame = 0) {
    Skeleton skeleton = compileSkeleton(clip).value();
    Pose pose{std::vector<glm::dvec3>(skeleton.size()), std::vector<glm::dmat3>(skeleton.size())};
    ForwardKinematicsJob job{
        &skeleton, {clip.frame(frame), clip.channelCount()}, pose.positions, pose.rotations};
    Status status = job.run();
    REQUIRE(status.ok());
    return pose;
}

void checkNear(const glm::dvec3& got, const glm::dvec3& want) {
    INFO("got (" << got.x << ", " << got.y << ", " << got.z << ") want (" << want.x << ", "
                 << want.y << ", " << want.z << ")");
    CHECK(std::abs(got.x - want.x) < 1e-12);
    CHECK(std::abs(got.y - want.y) < 1e-12);
    CHECK(std::abs(got.z - want.z) < 1e-12);
}

Clip rootAndChild(const std::string& order) {
    std::string rotations;
    for (char axis : order)
        rotations += std::string(" ") + axis + "rotation";
    std::string text =
        "HIERARCHY\nROOT r\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition" +
        rotations +
        "\n JOINT c\n {\n  OFFSET 1 2 3\n  CHANNELS 0\n  End Site\n  {\n   OFFSET 0 0 1\n  }\n "
        "}\n}\n"
        "MOTION\nFrames: 1\nFrame Time: 0.1\n10 20 30 90 90 90\n";
    return readBvhText(text, "order.bvh").value();
}

} // namespace

TEST_CASE("all six rotation orders compose in the file's order", "[kinematics]") {
    // By hand: Rx90 (x,y,z)->(x,-z,y), Ry90 ->(z,y,-x), Rz90 ->(-y,x,z); R = R1*R2*R3 applied
    // to the child's OFFSET (1,2,3), the last rotation first.
    struct Case {
        const char* order;
        glm::dvec3 rotatedOffset;
    };
    const Case cases[] = {{"XYZ", {3, -2, 1}}, {"XZY", {-2, 1, 3}}, {"YXZ", {1, -3, 2}},
                          {"YZX", {2, 1, -3}}, {"ZXY", {-1, 3, 2}}, {"ZYX", {3, 2, -1}}};
    for (const Case& c : cases) {
        INFO(c.order);
        Pose pose = solve(rootAndChild(c.order));
        checkNear(pose.positions[0], {10, 20, 30});
        checkNear(pose.positions[1], glm::dvec3(10, 20, 30) + c.rotatedOffset);
    }
    // The End Site of XYZ: R*(0,0,1) = Rx(Ry(Rz(0,0,1))) = Rx(1,0,0) = (1,0,0).
    Pose xyz = solve(rootAndChild("XYZ"));
    checkNear(xyz.positions[2],
              glm::dvec3(10, 20, 30) + glm::dvec3(3, -2, 1) + glm::dvec3(1, 0, 0));
}

TEST_CASE("a single rotation turns the child by the given degrees", "[kinematics]") {
    std::string text = "HIERARCHY\nROOT r\n{\n OFFSET 0 0 0\n CHANNELS 1 Zrotation\n End Site\n "
                       "{\n  OFFSET 2 0 0\n }\n}\n"
                       "MOTION\nFrames: 2\nFrame Time: 0.1\n30\n-120\n";
    Clip clip = readBvhText(text, "t").value();
    checkNear(solve(clip, 0).positions[1], {2 * std::cos(M_PI / 6), 2 * std::sin(M_PI / 6), 0});
    checkNear(solve(clip, 1).positions[1],
              {2 * std::cos(-2 * M_PI / 3), 2 * std::sin(-2 * M_PI / 3), 0});
}

TEST_CASE("position channels on a non-root joint, under both rules", "[kinematics]") {
    // Root turned 90 degrees about Y: Ry90 (x,y,z)->(z,y,-x). The joint's channels give (0.5,2,0)
    // and it turns 90 about Z; its End Site offset (0,1,0) becomes Ry90(Rz90(0,1,0)) = (0,0,1).
    std::string text =
        "HIERARCHY\nROOT r\n{\n OFFSET 0 0 0\n CHANNELS 1 Yrotation\n JOINT j\n {\n  OFFSET 1 0 0\n"
        "  CHANNELS 4 Xposition Yposition Zposition Zrotation\n  End Site\n  {\n   OFFSET 0 1 0\n  "
        "}\n"
        " }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n90 0.5 2 0 90\n";
    SECTION("replace: the channels are the translation") {
        Clip clip = readBvhText(text, "t", {PositionRule::Replace}).value();
        Pose pose = solve(clip);
        checkNear(pose.positions[1], {0, 2, -0.5});
        checkNear(pose.positions[2], {0, 2, 0.5});
    }
    SECTION("add: the channels are added to the OFFSET, (1.5,2,0)") {
        Clip clip = readBvhText(text, "t", {PositionRule::Add}).value();
        Pose pose = solve(clip);
        checkNear(pose.positions[1], {0, 2, -1.5});
        checkNear(pose.positions[2], {0, 2, -0.5});
    }
    SECTION("replace with one position channel keeps the other OFFSET components") {
        std::string partial =
            "HIERARCHY\nROOT r\n{\n OFFSET 0 0 0\n JOINT j\n {\n  OFFSET 1 5 7\n  CHANNELS 1 "
            "Yposition\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n2\n";
        Clip clip = readBvhText(partial, "t", {PositionRule::Replace}).value();
        checkNear(solve(clip).positions[1], {1, 2, 7});
        Clip added = readBvhText(partial, "t", {PositionRule::Add}).value();
        checkNear(solve(added).positions[1], {1, 7, 7});
    }
}

TEST_CASE("the job names every kind of invalid input", "[kinematics]") {
    Clip clip = rootAndChild("ZYX");
    Skeleton skeleton = compileSkeleton(clip).value();
    std::vector<glm::dvec3> positions(skeleton.size());
    std::vector<glm::dmat3> rotations(skeleton.size());
    std::vector<double> row(clip.frames);

    ForwardKinematicsJob noSkeleton{nullptr, row, positions, rotations};
    CHECK(noSkeleton.run().error().message == "forward kinematics: no skeleton");

    ForwardKinematicsJob shortRow{&skeleton, {row.data(), 5}, positions, rotations};
    CHECK(shortRow.validate().error().message ==
          "forward kinematics: expected 6 channel values, got 5");

    std::vector<glm::dvec3> fewPositions(2);
    ForwardKinematicsJob smallOut{&skeleton, row, fewPositions, rotations};
    CHECK(smallOut.validate().error().message ==
          "forward kinematics: the positions output holds 2 entries, the skeleton has 3 nodes");

    ForwardKinematicsJob noRotations{&skeleton, row, positions, {}};
    CHECK(noRotations.validate().error().message ==
          "forward kinematics: the rotations output holds 0 entries, the skeleton has 3 nodes");

    ForwardKinematicsJob good{&skeleton, row, positions, rotations};
    CHECK(good.validate().ok());
}

TEST_CASE("compiling refuses impossible hierarchies", "[kinematics]") {
    Clip clip = rootAndChild("XYZ");
    clip.nodes[1].parent = 2; // a parent after its child
    Result<Skeleton> bad = compileSkeleton(clip);
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().message == "node 1 ('c'): its parent does not come before it");
    Clip endSite = rootAndChild("XYZ");
    endSite.nodes[2].channels.push_back(Channel::Xrotation);
    CHECK(compileSkeleton(endSite).error().message == "node 2 ('c_End'): an End Site has channels");
}

#include "kinematics/batchkinematics.h"

#include "util/atomicfile.h"

#include <filesystem>

TEST_CASE("four frames at once give the positions of the one-frame job", "[kinematics][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    for (const auto& entry : std::filesystem::directory_iterator(kg::test::sharedPath("bvh"))) {
        if (entry.path().extension() != ".bvh")
            continue;
        INFO(entry.path().filename().string());
        Clip clip = readBvhFile(entry.path().string()).value();
        if (clip.frameCount == 0)
            continue;
        Skeleton skeleton = compileSkeleton(clip).value();
        BatchForwardKinematics batch(skeleton);
        std::vector<glm::dvec3> positions(skeleton.size());
        std::vector<glm::dmat3> rotations(skeleton.size());
        double worst = 0, scale = 1e-9;
        for (std::size_t f = 0; f < clip.frameCount; f += 4 * 7) { // every seventh batch
            const double* rows[4];
            for (std::size_t lane = 0; lane < 4; ++lane)
                rows[lane] = clip.frame(std::min(f + lane, clip.frameCount - 1));
            batch.run(rows);
            for (std::size_t lane = 0; lane < 4; ++lane) {
                ForwardKinematicsJob one{
                    &skeleton, {rows[lane], clip.channelCount()}, positions, rotations};
                REQUIRE(one.run().ok());
                for (std::size_t n = 0; n < skeleton.size(); ++n) {
                    const glm::dvec3 d =
                        batch.position(static_cast<int>(n), static_cast<int>(lane)) - positions[n];
                    worst = std::max({worst, std::abs(d.x), std::abs(d.y), std::abs(d.z)});
                    scale = std::max({scale, std::abs(positions[n].x), std::abs(positions[n].y),
                                      std::abs(positions[n].z)});
                }
            }
        }
        CHECK(worst <= 1e-12 * scale);
    }
}

TEST_CASE("four-frame kinematics skips what is not wanted and solves what is", "[kinematics]") {
    Clip clip = rootAndChild("ZXY");
    Skeleton skeleton = compileSkeleton(clip).value();
    const int wanted[] = {1};
    BatchForwardKinematics batch(skeleton, wanted);
    const double* rows[] = {clip.frame(0)};
    batch.run(rows);
    checkNear(batch.position(1, 0), glm::dvec3(10, 20, 30) + glm::dvec3(-1, 3, 2));
    checkNear(batch.position(1, 3),
              glm::dvec3(10, 20, 30) + glm::dvec3(-1, 3, 2)); // lanes repeat the last row
}
