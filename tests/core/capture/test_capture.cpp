// Position captures: the Kinect v2 CSV of the LabanotationSuite, and the skeleton rebuilt from
// it, which must behave as an ordinary clip.

#include "testsupport.h"

#include <algorithm>

#include "bvh/bvhreader.h"
#include "bvh/bvhwriter.h"
#include "bvh/skeleton.h"
#include "capture/kinectcsv.h"
#include "capture/positionskeleton.h"
#include "kinematics/forwardkinematics.h"
#include "mapping/mappingsuggest.h"
#include "mapping/resolvedmapping.h"
#include "notate/notator.h"
#include "synthesis/conversiontemplate.h"
#include "synthesis/synthesizer.h"

#include <cstring>
#include <glm/geometric.hpp>

using namespace kg::core;

namespace {

const char* const kGestures[] = {"Ges01_wavehand", "Ges02_balancinghands", "Ges03_drawlines",
                                 "Ges04_comehere", "Ges05_demopoint",      "Ges06_chickenwing"};

// A line of the suite's format: the timestamp, then 25 joints at (x + joint, y, z), all tracked
// unless `state` says otherwise for joint 5.
std::string csvLine(std::int64_t time, double x, int state = 2) {
    std::string line = std::to_string(time);
    for (int j = 0; j < 25; ++j)
        line += "," + std::to_string(x + j) + ",1.5,2.5," + std::to_string(j == 5 ? state : 2);
    return line + ",\n";
}

} // namespace

TEST_CASE("the six Kinect gestures read with their gaps filled", "[capture][shared]") {
    if (kg::test::sharedPath("labanotationsuite").empty())
        return;
    std::size_t inferred = 0;
    for (const char* name : kGestures) {
        INFO(name);
        Result<PositionCapture> capture = readKinectCsvFile(
            kg::test::sharedPath(std::string("labanotationsuite/kinect/") + name + ".csv"));
        REQUIRE(capture.ok());
        CHECK(capture->frameTime == Approx(1.0 / 30).epsilon(0.02));
        // Every gesture has gaps above 40 ms in its timestamps: frames were filled.
        CHECK(capture->filledFrames >= 1);
        CHECK(capture->frameCount >= capture->capturedFrames);
        CHECK(capture->frameCount <= capture->capturedFrames + capture->filledFrames);
        CHECK_FALSE(capture->warnings.empty());
        inferred += capture->inferredSamples;
    }
    CHECK(inferred == 352); // the files' joints marked 1 (inferred), counted by awk
}

TEST_CASE("a Kinect CSV with a gap in time gets evenly spaced frames", "[capture]") {
    const std::string text =
        csvLine(0, 0.0) + csvLine(333333, 1.0) + csvLine(1000000, 3.0) + csvLine(1333333, 4.0);
    PositionCapture capture = readKinectCsvText(text, "gap.csv").value();
    REQUIRE(capture.frameCount == 5);
    CHECK(capture.filledFrames == 1);
    CHECK(capture.at(2, 0).x == Approx(2.0).margin(1e-5)); // half way between the two around it
    CHECK(capture.at(3, 0).x == 3.0);                      // captured frames are kept as they are
    REQUIRE(capture.warnings.size() == 1);
    CHECK(capture.warnings[0].message.find("1 frames filled in 1 gaps") == 0);
}

TEST_CASE("a joint that was not tracked is filled from its neighbours in time", "[capture]") {
    const std::string text = csvLine(0, 0.0) + csvLine(333333, 1.0, 0) + csvLine(666666, 2.0);
    PositionCapture capture = readKinectCsvText(text, "untracked.csv").value();
    CHECK(capture.untrackedSamples == 1);
    CHECK(capture.at(1, 5).x == Approx(5.0 + 1.0).margin(1e-5));
    CHECK(capture.at(1, 4).x == Approx(4.0 + 1.0)); // a tracked joint keeps its value
}

TEST_CASE("a foot joint that jumps beside a still ankle is held, one that moves with it is not",
          "[capture]") {
    // Joints 18 and 19 are the right ankle and foot. The foot jumps 5 cm down and forward for
    // two frames while the ankle stays (the sensor's snapping); then ankle and foot move 30 cm
    // together (a step).
    auto line = [](std::int64_t time, double footY, double footZ, double ankleX) {
        std::string text = std::to_string(time);
        for (int j = 0; j < 25; ++j) {
            glm::dvec3 p(j * 0.1, 1.0, 2.5);
            if (j == 18)
                p = {ankleX, -1.0, 2.75};
            if (j == 19)
                p = {ankleX, footY, footZ};
            text += "," + std::to_string(p.x) + "," + std::to_string(p.y) + "," +
                    std::to_string(p.z) + ",2";
        }
        return text + ",\n";
    };
    std::string text;
    const double up = -1.02, down = -1.07, back = 2.65, front = 2.73;
    const double feet[][3] = {{up, back, 0}, {up, back, 0},   {down, front, 0}, {down, front, 0},
                              {up, back, 0}, {up, back, 0.3}, {up, back, 0.3}};
    for (std::size_t f = 0; f < std::size(feet); ++f)
        text += line(static_cast<std::int64_t>(f) * 333333, feet[f][0], feet[f][1], feet[f][2]);
    const PositionCapture capture = readKinectCsvText(text, "snap.csv").value();
    CHECK(capture.heldFootSamples == 2);
    for (std::size_t f : {2, 3}) { // held at the place it had beside the ankle
        CHECK(capture.at(f, 19).y == Approx(up).margin(1e-6));
        CHECK(capture.at(f, 19).z == Approx(back).margin(1e-6));
    }
    CHECK(capture.at(5, 19).x == Approx(0.3).margin(1e-6)); // moved with its ankle: kept
    CHECK(std::any_of(capture.warnings.begin(), capture.warnings.end(), [](const Warning& w) {
        return w.message.find("2 foot samples held beside a still ankle") == 0;
    }));
}

TEST_CASE("malformed Kinect CSV lines are refused with their line and column", "[capture]") {
    auto refusal = [](const std::string& text) {
        Result<PositionCapture> r = readKinectCsvText(text, "bad.csv");
        REQUIRE_FALSE(r.ok());
        return r.error();
    };
    const std::string good = csvLine(0, 0.0);
    Error e = refusal(good + "333333,1,2\n");
    CHECK(e.line == 2);
    CHECK(e.message.find("expected 101 values") == 0);
    std::string line = csvLine(333333, 0.0);
    line.replace(line.find("1.5"), 3, "1.x");
    e = refusal(good + line);
    CHECK(e.line == 2);
    CHECK(e.column == 17);
    CHECK(e.message == "the coordinate '1.x' of SpineBase is not a number");
    e = refusal(good + csvLine(333333, 0.0, 7));
    CHECK(e.message == "the tracking state of ElbowLeft must be 0, 1 or 2, not '7'");
    e = refusal(good + good);
    CHECK(e.message == "the timestamp 0 is not after the one before (0)");
    e = refusal(good);
    CHECK(e.message == "a capture needs at least two frames, this one has 1");
    e = refusal(csvLine(0, 0, 0) + csvLine(1, 0, 0));
    CHECK(e.message == "ElbowLeft is not tracked in any frame");
    e = refusal(good + csvLine(200000000, 0.0)); // 20 s later
    CHECK(e.message == "the timestamp jumps more than 10 s after the line before: a gap that "
                       "long is not filled");
    std::string far = csvLine(333333, 0.0);
    far.replace(far.find("1.5"), 3, "1e300");
    e = refusal(good + far);
    CHECK(e.message.find("is out of range") != std::string::npos);
    // One tick apart, then ten seconds: millions of frames for three lines.
    e = refusal(good + csvLine(1, 0.0) + csvLine(2, 0.0) + csvLine(99999999, 0.0));
    CHECK(e.message.find("too irregular for an even frame rate") != std::string::npos);
    e = refusal("12a," + good.substr(2));
    CHECK(e.message == "the timestamp '12a' is not a whole number");
    CHECK(e.column == 1);
}

TEST_CASE("the skeleton rebuilt from a Kinect capture points every segment as captured",
          "[capture][shared]") {
    if (kg::test::sharedPath("labanotationsuite").empty())
        return;
    for (const char* name : kGestures) {
        INFO(name);
        const PositionCapture capture =
            readKinectCsvFile(
                kg::test::sharedPath(std::string("labanotationsuite/kinect/") + name + ".csv"))
                .value();
        const Clip clip = clipFromPositions(capture);
        const Skeleton skeleton = compileSkeleton(clip).value();
        REQUIRE(clip.frameCount == capture.frameCount);
        // The segments of the staff's columns (one child each): direction as captured.
        const std::pair<std::string, std::string> segments[] = {
            {"ShoulderLeft", "ElbowLeft"},
            {"ElbowLeft", "WristLeft"},
            {"ShoulderRight", "ElbowRight"},
            {"ElbowRight", "WristRight"},
            {"HipLeft", "KneeLeft"},
            {"KneeRight", "AnkleRight"},
            {"Neck", "Head"},
            {"SpineMid", "SpineShoulder"},
            // The shoulders and hips hang on branch joints: they stand where captured.
            {"SpineShoulder", "ShoulderLeft"},
            {"SpineShoulder", "ShoulderRight"},
            {"SpineBase", "HipLeft"},
            {"SpineBase", "HipRight"}};
        auto nodeOf = [&](const std::string& n) {
            for (std::size_t i = 0; i < clip.nodes.size(); ++i)
                if (clip.nodes[i].name == n)
                    return static_cast<int>(i);
            FAIL("no joint " << n);
            return -1;
        };
        auto kinectOf = [&](const std::string& n) {
            for (std::size_t j = 0; j < kKinectJoints; ++j)
                if (kinectJointNames()[j] == n)
                    return j;
            return std::size_t{0};
        };
        std::vector<glm::dvec3> positions(skeleton.size());
        std::vector<glm::dmat3> rotations(skeleton.size());
        double worstAngle = 0, worstShoulder = 0;
        for (std::size_t f = 0; f < clip.frameCount; ++f) {
            REQUIRE(ForwardKinematicsJob{
                &skeleton, {clip.frame(f), clip.channelCount()}, positions, rotations}
                        .run()
                        .ok());
            for (const auto& [a, b] : segments) {
                const glm::dvec3 built = positions[static_cast<size_t>(nodeOf(b))] -
                                         positions[static_cast<size_t>(nodeOf(a))];
                glm::dvec3 captured = capture.at(f, kinectOf(b)) - capture.at(f, kinectOf(a));
                captured = glm::dvec3(-captured.x, captured.y, -captured.z); // facing +z
                const glm::dvec3 u = glm::normalize(built), v = glm::normalize(captured);
                worstAngle =
                    std::max(worstAngle, std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v)));
            }
            // The root is where the capture has the spine base, in centimetres.
            CHECK(positions[0].y == Approx(100 * capture.at(f, 0).y));
            // The shoulders stand where captured, up to the bones' length variation.
            for (const char* joint : {"ShoulderLeft", "ShoulderRight"}) {
                glm::dvec3 captured = 100.0 * capture.at(f, kinectOf(joint));
                captured = glm::dvec3(-captured.x, captured.y, -captured.z);
                worstShoulder = std::max(
                    worstShoulder,
                    glm::distance(positions[static_cast<size_t>(nodeOf(joint))], captured));
            }
        }
        CHECK(worstAngle < 1e-9);
        WARN(name << ": shoulders at most " << worstShoulder << " cm from the captured ones");
        CHECK(worstShoulder < 10.0); // measured 0.8 to 6.1 cm (the Kinect's bones stretch)
        // An ordinary clip: it writes and reads back, the Kinect preset maps it, it notates and
        // an unedited score synthesizes back to the same channels.
        const Clip back = readBvhText(writeBvhText(clip), "kinect.bvh").value();
        CHECK(back.frameCount == clip.frameCount);
        const MappingSuggestion suggestion = suggestMapping(clip);
        CHECK(suggestion.sure);
        CHECK(suggestion.family == "Kinect");
        // The built-in Kinect preset resolves on it as it is.
        const JointMapping preset =
            loadMappingFile(std::string(KG_SOURCE_DIR) + "/templates/mappings/kinect.json").value();
        CHECK(resolveMapping(preset, clip).ok());
        const Score score = NotatorJob{&clip,
                                       &skeleton,
                                       &suggestion.mapping,
                                       NotationSettings::defaultsFor(clip.frameTime),
                                       {},
                                       {}}
                                .run()
                                .value();
        CHECK(score.column({Side::Right, BodyPart::UpperArm}) != nullptr);
        auto synthesizer =
            Synthesizer::create({&clip, &skeleton, &score, &ConversionTemplate::standard()})
                .value();
        REQUIRE(synthesizer->synthesize(score).ok());
        CHECK(std::memcmp(synthesizer->frames().data(), clip.frames.data(),
                          clip.frames.size() * sizeof(double)) == 0);
    }
}
