// Crash-safe saving: a child process saves over and over and is killed (SIGKILL) at a random
// moment, 100 times for each kind of file; the file is always the old one intact or the new one
// whole, never a mix, never missing.

#include "testsupport.h"

#include "bvh/bvhreader.h"
#include "bvh/bvhwriter.h"
#include "mapping/mappingsuggest.h"
#include "notate/notator.h"
#include "notation/lndfile.h"
#include "util/atomicfile.h"

#include <csignal>
#include <filesystem>
#include <functional>
#include <random>
#include <sys/wait.h>
#include <unistd.h>

using namespace kg::core;

namespace {

// Kills a child that runs `save(i)` for i = 0, 1, 2, ... after a random delay, `rounds` times;
// `check` then looks at the file. Returns how many rounds killed the child mid-run.
int killWhileSaving(int rounds, const std::function<void(int)>& save,
                    const std::function<void()>& check) {
    std::mt19937 random(7);
    int killed = 0;
    for (int round = 0; round < rounds; ++round) {
        const pid_t child = fork();
        REQUIRE(child >= 0);
        if (child == 0) {
            for (int i = 0;; ++i)
                save(i);
        }
        usleep(std::uniform_int_distribution<useconds_t>(500, 15000)(random));
        killed += kill(child, SIGKILL) == 0;
        int status = 0;
        waitpid(child, &status, 0);
        check();
    }
    return killed;
}

Score sampleScore(const Clip& clip) {
    const Skeleton skeleton = compileSkeleton(clip).value();
    const JointMapping mapping = suggestMapping(clip).mapping;
    NotatorJob job{&clip, &skeleton, &mapping, NotationSettings::defaultsFor(clip.frameTime),
                   {},    {}};
    return job.run().value();
}

// The temporary files the killed saves left behind (beside `path`), removed.
int removeLeftovers(const std::string& path) {
    int removed = 0;
    const std::filesystem::path target(path);
    for (const auto& entry : std::filesystem::directory_iterator(target.parent_path()))
        if (entry.path().filename().string().rfind(target.filename().string() + ".kgtmp-", 0) == 0)
            removed += std::filesystem::remove(entry.path());
    return removed;
}

} // namespace

TEST_CASE("a save killed at any moment leaves the old file or the new one, whole", "[crashsafe]") {
    const std::string samplePath =
        std::string(KG_SOURCE_DIR) + "/resources/sample/kinetograph_sample.bvh";
    Clip clip = readBvhFile(samplePath).value();
    const Score score = sampleScore(clip);
    // Two versions of each file, so a torn write would show as neither.
    Score other = score;
    other.columns.front().symbols.front().value = {Direction::Backward, Level::High};
    Clip otherClip = clip;
    for (double& v : otherClip.frames)
        v += 1.0;
    const JointMapping mapping = suggestMapping(clip).mapping;
    JointMapping otherMapping = mapping;
    otherMapping.name = "another name";

    SECTION("score") {
        const std::string path = kg::test::tempPath("killed.lnd");
        REQUIRE(saveScoreFile(score, path));
        const int killed = killWhileSaving(
            100, [&](int i) { (void)saveScoreFile(i % 2 ? other : score, path); },
            [&] {
                Result<Score> loaded = loadScoreFile(path);
                REQUIRE(loaded);
                CHECK((*loaded == score || *loaded == other));
            });
        CHECK(killed == 100);
        removeLeftovers(path);
    }
    SECTION("BVH export") {
        const std::string path = kg::test::tempPath("killed.bvh");
        REQUIRE(writeBvhFile(clip, path));
        const std::string a = writeBvhText(clip), b = writeBvhText(otherClip);
        killWhileSaving(
            100, [&](int i) { (void)writeBvhFile(i % 2 ? otherClip : clip, path); },
            [&] {
                const std::string bytes = readWholeFile(path).value();
                CHECK((bytes == a || bytes == b));
            });
        removeLeftovers(path);
    }
    SECTION("mapping preset") {
        const std::string path = kg::test::tempPath("killed.json");
        REQUIRE(saveMappingFile(mapping, path));
        killWhileSaving(
            100, [&](int i) { (void)saveMappingFile(i % 2 ? otherMapping : mapping, path); },
            [&] {
                Result<JointMapping> loaded = loadMappingFile(path);
                REQUIRE(loaded);
                CHECK((*loaded == mapping || *loaded == otherMapping));
            });
        removeLeftovers(path);
    }
}
