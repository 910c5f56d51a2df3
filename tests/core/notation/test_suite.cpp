// The LabanotationSuite's JSON scores (read, write, into a score of the same capture) and the
// torso frame it measures directions in.

#include "testsupport.h"

#include "bvh/skeleton.h"
#include "capture/motionfile.h"
#include "mapping/mappingsuggest.h"
#include "notate/notator.h"
#include "notation/suitescore.h"
#include "synthesis/conversiontemplate.h"
#include "synthesis/synthesizer.h"

#include <sstream>

using namespace kg::core;

namespace {

const char* const kGestures[] = {"Ges01_wavehand", "Ges02_balancinghands", "Ges03_drawlines",
                                 "Ges04_comehere", "Ges05_demopoint",      "Ges06_chickenwing"};

struct Capture {
    Clip clip;
    Skeleton skeleton;
    JointMapping mapping;
    Score notate(DirectionFrame frame) const {
        NotationSettings settings = NotationSettings::defaultsFor(clip.frameTime);
        settings.directionFrame = frame;
        return NotatorJob{&clip, &skeleton, &mapping, settings, {}, {}}.run().value();
    }
};

Capture load(const std::string& path) {
    Capture c{readMotionFile(path).value(), {}, {}};
    c.skeleton = compileSkeleton(c.clip).value();
    c.mapping = suggestMapping(c.clip).mapping;
    return c;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

} // namespace

TEST_CASE("the suite's eighteen scores read, keyframes in file order", "[suite][shared]") {
    if (kg::test::sharedPath("labanotationsuite").empty())
        return;
    for (const char* gesture : kGestures)
        for (const char* kind : {"naive", "parallel", "total"}) {
            const std::string path = kg::test::sharedPath(std::string("labanotationsuite/scores/") +
                                                          gesture + "." + kind + ".json");
            INFO(path);
            Result<SuiteScore> suite = readSuiteScoreFile(path);
            REQUIRE(suite.ok());
            CHECK(suite->name == gesture);
            // Every keyframe of the text, the repeated "Position0" too.
            CHECK(suite->keyframes.size() == count(kg::test::slurp(path), "\"start time\""));
            for (const SuiteKeyframe& k : suite->keyframes)
                CHECK(k.values.size() == 5);
        }
}

TEST_CASE("a wrong suite score is refused with the place named", "[suite]") {
    const std::string good =
        R"({"G": {"Position0": {"start time": ["0"], "head": ["Forward", "Normal"]}}})";
    CHECK(readSuiteScoreText(good, "g.json").ok());
    Result<SuiteScore> bad = readSuiteScoreText(
        R"({"G": {"Position0": {"start time": ["0"], "head": ["Upward", "Normal"]}}})", "g.json");
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().format() ==
          "g.json: /G/Position0 (keyframe 0)/head: must be [direction, level], such as [\"Right "
          "Forward\", \"High\"]");
    bad = readSuiteScoreText(R"({"G": {"P": {"start time": ["x"]}}})", "g.json");
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().message.find("start time") != std::string::npos);
    bad = readSuiteScoreText(R"({"G": {"P": )", "g.json");
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().line == 1);
}

TEST_CASE("a score written for the suite reads back to the same five columns", "[suite][shared]") {
    std::string path = kg::test::sharedPath("labanotationsuite/kinect/Ges01_wavehand.csv");
    if (path.empty())
        return;
    const Capture capture = load(path);
    const Score score = capture.notate(DirectionFrame::Torso);
    const SuiteScore suite = readSuiteScoreText(suiteScoreText(score, "wave"), "wave.json").value();
    CHECK(suite.name == "wave");
    Score back = capture.notate(DirectionFrame::Torso);
    for (const auto& [name, key] : suiteColumnNames())
        for (Symbol& s : back.column(key)->symbols)
            s.value = {Direction::Backward, Level::High}; // so that nothing is right by chance
    CHECK(applySuiteScore(suite, back).empty());
    for (const auto& [name, key] : suiteColumnNames()) {
        INFO(columnKeyText(key));
        const auto& want = score.column(key)->symbols;
        const auto& got = back.column(key)->symbols;
        REQUIRE(want.size() == got.size());
        for (std::size_t i = 0; i < want.size(); ++i) {
            CHECK(want[i].start == got[i].start);
            CHECK(want[i].duration == got[i].duration);
            CHECK(want[i].value == got[i].value);
        }
    }
}

TEST_CASE("the torso frame tilts with the torso and is stored in the score", "[suite][shared]") {
    std::string path = kg::test::sharedPath("labanotationsuite/kinect/Ges03_drawlines.csv");
    if (path.empty())
        return;
    Capture capture = load(path);
    // Lean the whole body 40 degrees forward (the root's X rotation): in the room frame the
    // hanging arms point forward-low, in the torso frame they still hang at place/low.
    const Score before = capture.notate(DirectionFrame::Torso);
    const std::size_t stride = capture.clip.channelCount();
    for (std::size_t f = 0; f < capture.clip.frameCount; ++f)
        capture.clip.frames[f * stride + 4] += 40.0; // Xrotation of SpineBase (Z X Y order)
    const Score torso = capture.notate(DirectionFrame::Torso);
    const Score room = capture.notate(DirectionFrame::Room);
    const ColumnKey arm{Side::Left, BodyPart::UpperArm};
    CHECK(torso.column(arm)->symbols.front().value == before.column(arm)->symbols.front().value);
    CHECK_FALSE(room.column(arm)->symbols.front().value ==
                torso.column(arm)->symbols.front().value);
    CHECK(torso.settings.directionFrame == DirectionFrame::Torso);
}

TEST_CASE("a suite score drives synthesis in the torso frame and notates back", "[suite][shared]") {
    if (kg::test::sharedPath("labanotationsuite").empty())
        return;
    int exact = 0, columns = 0;
    for (const char* gesture : kGestures) {
        INFO(gesture);
        const Capture capture =
            load(kg::test::sharedPath(std::string("labanotationsuite/kinect/") + gesture + ".csv"));
        const Score source = capture.notate(DirectionFrame::Torso);
        Score edited = source;
        applySuiteScore(
            readSuiteScoreFile(kg::test::sharedPath(std::string("labanotationsuite/scores/") +
                                                    gesture + ".total.json"))
                .value(),
            edited);
        auto synthesizer = Synthesizer::create({&capture.clip, &capture.skeleton, &source,
                                                &ConversionTemplate::standard()})
                               .value();
        REQUIRE(synthesizer->synthesize(edited).ok());
        Capture result{synthesizer->clip(), capture.skeleton, capture.mapping};
        const Score back = result.notate(DirectionFrame::Torso);
        for (const auto& [name, key] : suiteColumnNames()) {
            if (key.part == BodyPart::Head)
                continue; // the suite's head is not a direction of the neck-to-head segment
            ++columns;
            // The suite's times are off our grid: the notation snaps each boundary to the
            // nearest grid point and drops what snaps to nothing (docs/rules.md section 5).
            std::vector<std::pair<std::int64_t, SymbolValue>> want, got;
            const std::int64_t grid = edited.settings.gridTicks();
            for (const Symbol& s : edited.column(key)->symbols) {
                const std::int64_t start = (s.start + grid / 2 - 1) / grid * grid;
                while (!want.empty() && want.back().first >= start)
                    want.pop_back();
                if (want.empty() || !(want.back().second == s.value))
                    want.push_back({start, s.value});
            }
            for (const Symbol& s : back.column(key)->symbols)
                got.push_back({s.start, s.value});
            if (want == got)
                ++exact;
            else {
                std::ostringstream text;
                for (auto& [t, v] : want)
                    text << t << " " << valueText(v) << ", ";
                text << " GOT ";
                for (auto& [t, v] : got)
                    text << t << " " << valueText(v) << ", ";
                WARN(gesture << " " << columnKeyText(key) << " differs: " << text.str());
            }
        }
    }
    WARN(exact << " of " << columns << " arm columns notate back as the suite's total scores");
    CHECK(exact == columns);
}

TEST_CASE("in the torso frame our labels agree with the suite's naive scores frame by frame",
          "[suite][shared]") {
    if (kg::test::sharedPath("labanotationsuite").empty())
        return;
    int frames = 0, same = 0;
    for (const char* gesture : kGestures) {
        Capture capture =
            load(kg::test::sharedPath(std::string("labanotationsuite/kinect/") + gesture + ".csv"));
        NotationSettings settings = NotationSettings::defaultsFor(capture.clip.frameTime);
        settings.directionFrame = DirectionFrame::Torso;
        settings.hysteresisDegrees = 0; // the suite has none
        const auto labels =
            NotatorJob{&capture.clip, &capture.skeleton, &capture.mapping, settings, {}, {}}
                .labels()
                .value();
        const SuiteScore naive =
            readSuiteScoreFile(kg::test::sharedPath(std::string("labanotationsuite/scores/") +
                                                    gesture + ".naive.json"))
                .value();
        for (const NotatorJob::ColumnLabels& column : labels) {
            if (column.column.part != BodyPart::UpperArm &&
                column.column.part != BodyPart::LowerArm)
                continue;
            for (std::size_t k = 0; k < naive.keyframes.size(); ++k) {
                // Its frame k is our frame k: it fills the same gaps, 33 ms apart.
                const auto frame = static_cast<std::int64_t>(k);
                if (frame >= static_cast<std::int64_t>(capture.clip.frameCount))
                    break;
                SymbolValue ours;
                for (const LabelChange& change : column.changes)
                    if (change.frame <= frame)
                        ours = change.value;
                for (const auto& [key, value] : naive.keyframes[k].values)
                    if (key == column.column) {
                        ++frames;
                        same += ours == value;
                    }
            }
        }
    }
    WARN(same << " of " << frames << " arm values agree with the naive scores");
    CHECK(frames > 4000);
    CHECK(same >= frames * 98 / 100);
}
