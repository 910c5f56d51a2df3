// Every input the fuzzers ever made fail (tests/data/fuzz/, named after the reader) stays handled:
// a clear refusal or a correct result, never an exception or a crash.

#include "testsupport.h"

#include "bvh/bvhreader.h"
#include "bvh/bvhwriter.h"
#include "capture/kinectcsv.h"
#include "mapping/mappingsuggest.h"
#include "mapping/resolvedmapping.h"
#include "notate/notator.h"
#include "notation/lndfile.h"
#include "notation/suitescore.h"
#include "synthesis/conversiontemplate.h"
#include "util/atomicfile.h"

using namespace kg::core;

TEST_CASE("inputs that once failed a fuzzer are refused cleanly", "[fuzz]") {
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kg::test::dataPath("fuzz"))) {
        const std::string name = entry.path().filename().string();
        INFO(name);
        const std::string text = kg::test::slurp(entry.path().string());
        if (name.rfind("lnd-", 0) == 0) {
            Result<Score> score = loadScoreText(text, name);
            if (score)
                CHECK(loadScoreText(scoreText(*score), name).value() == *score);
            else
                CHECK_FALSE(score.error().message.empty());
        } else if (name.rfind("bvh-", 0) == 0) {
            Result<Clip> clip = readBvhText(text, name);
            if (clip) // what is accepted writes and reads back the same, as fuzz_bvh checks
                CHECK(sameContent(readBvhText(writeBvhText(*clip), name).value(), *clip));
            else
                CHECK_FALSE(clip.error().message.empty());
        } else if (name.rfind("template-", 0) == 0) {
            Result<ConversionTemplate> t = ConversionTemplate::parse(text, name);
            CHECK((t.ok() || !t.error().message.empty()));
        } else if (name.rfind("kinect-", 0) == 0) {
            Result<PositionCapture> capture = readKinectCsvText(text, name);
            CHECK((capture.ok() || !capture.error().message.empty()));
        } else if (name.rfind("suite-", 0) == 0) { // as fuzz_suite runs it
            Result<SuiteScore> suite = readSuiteScoreText(text, name);
            CHECK((suite.ok() || !suite.error().message.empty()));
            Score score;
            score.source.frames = 300;
            score.source.frameTime = 1.0 / 30;
            score.settings.framesPerBeat = 15;
            for (const auto& [column, key] : suiteColumnNames())
                for (const Symbol& s : suite ? suiteSymbols(*suite, key, score, score.endTick())
                                             : std::vector<Symbol>{}) {
                    CHECK(s.start >= 0);
                    CHECK(s.duration > 0);
                    CHECK(s.end() <= score.endTick());
                }
        } else if (name.rfind("mapping-", 0) == 0) {
            Result<JointMapping> mapping = loadMappingFile(entry.path().string());
            CHECK((mapping.ok() || !mapping.error().message.empty()));
        }
        ++files;
    }
    CHECK(files >= 1);
    // A brace in a joint name, which the writer could not give back (fuzz_bvh, 10M-run).
    CHECK(readBvhText(kg::test::slurp(kg::test::dataPath("fuzz/bvh-regression-brace-in-name.bvh")),
                      "x.bvh")
              .error()
              .message ==
          "the name of this JOINT holds a brace ('{' or '}'), which a BVH name cannot");
    // A skeleton without channels and a frame count of 8e18 (fuzz_bvh, 10M-run: writing it back
    // hung). Its frames are blank lines, counted like any others.
    Result<Clip> zero = readBvhText(kg::test::slurp(kg::test::dataPath(
                                        "fuzz/bvh-regression-zero-channels-huge-frame-count.bvh")),
                                    "x.bvh");
    REQUIRE_FALSE(zero.ok());
    CHECK(zero.error().line == 10);
    CHECK(zero.error().message == "frame 0 has 9 values, expected 0");
    // A number too large for a double in the JSON.
    CHECK(loadScoreFile(kg::test::dataPath("fuzz/lnd-regression-number-overflow.lnd"))
              .error()
              .message ==
          "JSON: [json.exception.out_of_range.406] number overflow parsing '8333e880'");
}

TEST_CASE("a skeleton without channels has one blank line per frame", "[fuzz][bvh]") {
    const std::string head =
        "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n"
        "MOTION\nFrames: 3\nFrame Time: 0.1\n";
    Clip clip = readBvhText(head + "\n\n\n", "zero.bvh").value();
    CHECK(clip.frameCount == 3);
    CHECK(sameContent(readBvhText(writeBvhText(clip), "zero.bvh").value(), clip));
    Result<Clip> short_ = readBvhText(head + "\n\n", "zero.bvh");
    REQUIRE_FALSE(short_.ok());
    CHECK(short_.error().message == "expected 3 frames, found 2");
    CHECK(short_.error().line == 15);
}

TEST_CASE("a score of joints named in Latin-1 saves and loads", "[fuzz][lnd]") {
    // "Hüfte" in Latin-1: not UTF-8. The score writes U+FFFD for the byte instead of failing.
    const std::string text =
        "HIERARCHY\nROOT H\xfc"
        "fte\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
        "End Site\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n0 0 0\n10 0 0\n";
    Clip clip = readBvhText(text, "latin1.bvh").value();
    Skeleton skeleton = compileSkeleton(clip).value();
    JointMapping mapping;
    mapping.columns[{Side::Centre, BodyPart::Torso}] = {clip.nodes[0].name, clip.displayName(1)};
    Score score = NotatorJob{&clip, &skeleton, &mapping, NotationSettings::defaultsFor(0.1), {}, {}}
                      .run()
                      .value();
    const std::string saved = scoreText(score);
    Result<Score> back = loadScoreText(saved, "latin1.lnd");
    REQUIRE(back.ok());
    CHECK(back->mapping.columns.at({Side::Centre, BodyPart::Torso}).proximal == "H\xef\xbf\xbd"
                                                                                "fte");
}
