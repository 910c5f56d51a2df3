// Hostile and huge input (issue 6): a clear error or a correct result, quickly, never a crash.

#include "testsupport.h"

#include "bvh/bvhreader.h"
#include "bvh/skeleton.h"
#include "kinematics/forwardkinematics.h"
#include "mapping/mappingsuggest.h"
#include "notation/lndfile.h"

#include <chrono>
#include <filesystem>
#include <functional>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace kg::core;

namespace {

const std::string kHead =
    "HIERARCHY\nROOT r\n{\n OFFSET 0 0 0\n CHANNELS 3 Xrotation Yrotation Zrotation\n}\nMOTION\n";

double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

} // namespace

TEST_CASE("a frame count of 999999999999 over a few lines is refused without allocating it",
          "[hostile]") {
    const auto start = std::chrono::steady_clock::now();
    Result<Clip> clip =
        readBvhText(kHead + "Frames: 999999999999\nFrame Time: 0.1\n1 2 3\n4 5 6\n", "huge.bvh");
    REQUIRE_FALSE(clip.ok());
    CHECK(clip.error().message == "expected 999999999999 frames, found 2");
    CHECK(seconds(start) < 1.0);
}

TEST_CASE("a line of 100 MB is refused with its line", "[hostile]") {
    std::string line(100u << 20, '7');
    SECTION("in the hierarchy") {
        Result<Clip> clip = readBvhText("HIERARCHY\nROOT " + line + "\n", "long.bvh");
        REQUIRE_FALSE(clip.ok());
        CHECK(clip.error().format() ==
              "long.bvh:2:1: line 2 is longer than 1 MiB: not a BVH hierarchy line");
    }
    SECTION("as a frame") {
        for (std::size_t i = 1; i < line.size(); i += 2)
            line[i] = ' ';
        Result<Clip> clip =
            readBvhText(kHead + "Frames: 1\nFrame Time: 0.1\n" + line + "\n", "long.bvh");
        REQUIRE_FALSE(clip.ok());
        CHECK(clip.error().line == 10);
        CHECK(clip.error().message == "frame 0 has 52428800 values, expected 3");
    }
}

TEST_CASE("100,000 nested joints read, compile and solve", "[hostile]") {
    std::string text = "HIERARCHY\nROOT j\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n";
    const int depth = 100000;
    text.reserve(static_cast<std::size_t>(depth) * 48);
    for (int i = 1; i < depth; ++i)
        text += "JOINT j\n{\nOFFSET 0 1 0\nCHANNELS 1 Zrotation\n";
    text.append(static_cast<std::size_t>(depth), '}');
    text += "\nMOTION\nFrames: 1\nFrame Time: 0.1\n";
    for (int i = 0; i < depth; ++i)
        text += "0 ";
    text += "\n";
    const auto start = std::chrono::steady_clock::now();
    Result<Clip> clip = readBvhText(text, "deep.bvh");
    REQUIRE(clip.ok());
    CHECK(clip->jointCount() == static_cast<std::size_t>(depth));
    CHECK(clip->warnings.size() == 1); // the duplicate names, reported once per name
    Skeleton skeleton = compileSkeleton(*clip).value();
    std::vector<glm::dvec3> positions(skeleton.size());
    std::vector<glm::dmat3> rotations(skeleton.size());
    REQUIRE(ForwardKinematicsJob{
        &skeleton, {clip->frame(0), clip->channelCount()}, positions, rotations}
                .run()
                .ok());
    CHECK(positions.back().y == Approx(depth - 1));
    CHECK(seconds(start) < 10.0);
}

TEST_CASE("100,000 nested joints all named like a knee get a mapping suggestion, unsure",
          "[hostile]") {
    // Every joint a candidate for the same role, each below all the others: a search that walks
    // up from each candidate takes minutes here.
    std::string text =
        "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    const int depth = 100000;
    for (int i = 1; i < depth; ++i)
        text += i % 2
                    ? "JOINT LeftLeg\n{\nOFFSET 1 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
                    : "JOINT LeftLeg\n{\nOFFSET -1 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    text.append(static_cast<std::size_t>(depth), '}');
    text += "\nMOTION\nFrames: 1\nFrame Time: 0.1\n";
    for (int i = 0; i < 3 * depth; ++i)
        text += "0 ";
    text += "\n";
    Result<Clip> clip = readBvhText(text, "knees.bvh");
    REQUIRE(clip.ok());
    const auto start = std::chrono::steady_clock::now();
    const MappingSuggestion suggestion = suggestMapping(*clip);
    CHECK_FALSE(suggestion.sure);
    CHECK_FALSE(suggestion.doubts().empty());
    CHECK(seconds(start) < 10.0);
}

TEST_CASE("10,000 channels on one joint are refused at the first axis given twice", "[hostile]") {
    std::string channels = "CHANNELS 10000";
    for (int i = 0; i < 10000; ++i)
        channels += i % 2 ? " Yrotation" : " Xrotation";
    Result<Clip> clip = readBvhText("HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\n" + channels +
                                        "\n}\nMOTION\nFrames: 0\nFrame Time: 1\n",
                                    "c.bvh");
    REQUIRE_FALSE(clip.ok());
    CHECK(clip.error().format() == "c.bvh:5:36: the channel Xrotation appears twice in joint 'r'");
}

namespace {

// Under AddressSanitizer memory holds shadow and quarantine: the memory bound is checked only
// in the builds without it (gcc and the no-Qt build in CI); correctness is checked in all.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// Runs `work` in a child process; returns its exit code and its own peak resident memory (bytes).
std::pair<int, double> inChild(const std::function<int()>& work) {
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0)
        _exit(work());
    int status = 0;
    rusage usage{};
    wait4(child, &status, 0, &usage);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1,
            static_cast<double>(usage.ru_maxrss) * 1024.0};
}

} // namespace

TEST_CASE("a score of a million symbols loads correctly within twice its own size", "[hostile]") {
    // One column of a million symbols of 120 ticks over 15 million frames (60 frames a beat).
    const std::size_t count = 1000000;
    const auto frames = static_cast<std::int64_t>(count) * 120 / 8 + 1;
    const std::string path = kg::test::tempPath("million.lnd");
    const auto [written, writePeak] = inChild([&] {
        Score score = loadScoreFile(kg::test::dataPath("golden/kinetograph_sample.lnd")).value();
        score.source.frames = frames;
        score.facing.assign(static_cast<std::size_t>(frames), 0);
        ScoreColumn column{score.columns.front().key, {}};
        column.symbols.reserve(count);
        for (std::size_t i = 0; i < count; ++i)
            column.symbols.push_back({i + 1,
                                      static_cast<std::int64_t>(i) * 120,
                                      120,
                                      {Direction::Forward, Level::High},
                                      std::nullopt});
        score.columns.clear();
        score.columns.push_back(std::move(column));
        score.nextId = count + 1;
        return saveScoreFile(score, path) ? 0 : 1;
    });
    REQUIRE(written == 0);
    // What the loaded Score itself takes: its symbols and its facing per frame.
    const double content =
        static_cast<double>(count * sizeof(Symbol)) + static_cast<double>(frames);
    const auto [loaded, loadPeak] = inChild([&] {
        Result<Score> score = loadScoreFile(path);
        const bool right = score && score->symbolCount() == count &&
                           score->columns.front().symbols.back().start ==
                               static_cast<std::int64_t>(count - 1) * 120;
        return right ? 0 : 1;
    });
    const auto fileBytes = static_cast<double>(std::filesystem::file_size(path));
    std::filesystem::remove(path);
    INFO("file " << fileBytes / 1e6 << " MB, the Score " << content / 1e6 << " MB, peak loading "
                 << loadPeak / 1e6 << " MB, peak writing " << writePeak / 1e6 << " MB");
    CHECK(loaded == 0);
    if (!kSanitized) {
        CHECK(loadPeak < 2.0 * content);
        CHECK(writePeak < 2.0 * content + fileBytes); // the text is made before it is written
    }
}
