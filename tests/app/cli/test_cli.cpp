// The command-line contract: subcommands, output formats and exit codes (0, 1, 2).

#include "testsupport.h"

#include "bvh/bvhreader.h"

#include <nlohmann/json.hpp>

using kg::test::runCli;

namespace {
std::string shellQuoted(const std::string& path) {
    return "'" + path + "'";
}
} // namespace

TEST_CASE("every subcommand answers --help with exit 0", "[cli]") {
    for (const char* command : {"info", "positions", "convert"}) {
        INFO(command);
        kg::test::CliRun run = runCli(std::string(command) + " --help");
        CHECK(run.exitCode == 0);
        CHECK(run.out.find(std::string("usage: kinetograph-cli ") + command) == 0);
    }
    CHECK(runCli("--help").exitCode == 0);
}

TEST_CASE("wrong usage exits 1", "[cli]") {
    CHECK(runCli("").exitCode == 1);
    CHECK(runCli("dance").exitCode == 1);
    CHECK(runCli("info").exitCode == 1);
    CHECK(runCli("info a.bvh --bogus").exitCode == 1);
    CHECK(runCli("positions a.bvh --every 0").exitCode == 1);
    CHECK(runCli("positions a.bvh --every").exitCode == 1);
    CHECK(runCli("positions a.bvh --position-rule sometimes").exitCode == 1);
    CHECK(runCli("convert a.bvh").exitCode == 1);
}

TEST_CASE("bad input exits 2 with file:line:col: error:", "[cli]") {
    std::string path = kg::test::dataPath("bvh/bad/frame_glued_numbers.bvh");
    for (const std::string command : {"info ", "positions ", "convert -o /tmp/kg-never.bvh "}) {
        kg::test::CliRun run = runCli(command + shellQuoted(path));
        CHECK(run.exitCode == 2);
        CHECK(run.err == path + ":20:10: error: numbers run together in '3.0-7.5': a blank is "
                                "missing before column 10\n");
        CHECK(run.out.empty());
    }
    CHECK(runCli("info /nonexistent.bvh").exitCode == 2);
}

TEST_CASE("info prints counts as text and JSON", "[cli][shared]") {
    std::string path = kg::test::sharedPath("bvh/boxing_toes_frames_mismatch.bvh");
    if (path.empty())
        return;
    kg::test::CliRun text = runCli("info " + shellQuoted(path));
    CHECK(text.exitCode == 0);
    CHECK(text.out.find("joints: 21\nend sites: 5\nchannels: 66\nframes: 3069\nframe time: "
                        "0.010000 s (100 fps)\n") != std::string::npos);
    CHECK(text.out.find("warning: line 3199: 1 line after the 3069 declared frames ignored") !=
          std::string::npos);
    kg::test::CliRun json = runCli("info --json " + shellQuoted(path));
    REQUIRE(json.exitCode == 0);
    nlohmann::json info = nlohmann::json::parse(json.out);
    CHECK(info["joints"] == 21);
    CHECK(info["frames"] == 3069);
    CHECK(info["frame_time_text"] == "0.010000");
    CHECK(info["nodes"].size() == 26);
    CHECK(info["nodes"][25]["name"] == "RightToes_End");
    CHECK(info["warnings"][0]["line"] == 3199);
}

TEST_CASE("positions prints one row per node per printed frame", "[cli][shared]") {
    std::string path = kg::test::sharedPath("bvh/cmu31_xia_angry_13_120fps.bvh");
    if (path.empty())
        return;
    kg::test::CliRun run = runCli("positions " + shellQuoted(path) + " --every 50");
    REQUIRE(run.exitCode == 0);
    std::istringstream lines(run.out);
    std::string line;
    std::getline(lines, line);
    CHECK(line == "frame,index,x,y,z");
    std::vector<std::string> rows;
    while (std::getline(lines, line))
        rows.push_back(line);
    REQUIRE(rows.size() == 3 * 38); // frames 0, 50, 100; 31 joints + 7 End Sites
    CHECK(rows[0].rfind("0,0,", 0) == 0);
    CHECK(rows[38].rfind("50,0,", 0) == 0);
    CHECK(rows[113].rfind("100,37,", 0) == 0);
    // The root of frame 0 sits where its position channels put it (replace rule).
    kg::core::Clip clip = kg::core::readBvhFile(path).value();
    double x = std::stod(rows[0].substr(4, rows[0].find(',', 4) - 4));
    CHECK(x == clip.frame(0)[0]);
}

TEST_CASE("convert writes a file that reads back the same", "[cli][shared]") {
    std::string path =
        kg::test::sharedPath("bvh/secondlife_foot_bottom_mixed_orders_qavimator.bvh");
    if (path.empty())
        return;
    std::string out = kg::test::tempPath(".bvh");
    kg::test::CliRun run = runCli("convert " + shellQuoted(path) + " -o " + shellQuoted(out));
    REQUIRE(run.exitCode == 0);
    CHECK(kg::core::sameContent(kg::core::readBvhFile(path).value(),
                                kg::core::readBvhFile(out).value()));
    std::filesystem::remove(out);
}

TEST_CASE("a Kinect capture converts to BVH and notates from the command line", "[cli][capture]") {
    std::string path = kg::test::sharedPath("labanotationsuite/kinect/Ges01_wavehand.csv");
    if (path.empty())
        return;
    const std::string bvh = kg::test::tempPath(".bvh"), score = kg::test::tempPath(".lnd");
    REQUIRE(runCli("convert " + shellQuoted(path) + " -o " + shellQuoted(bvh)).exitCode == 0);
    const kg::core::Clip clip = kg::core::readBvhFile(bvh).value();
    CHECK(clip.nodes[0].name == "SpineBase");
    CHECK(clip.jointCount() == 29); // the 25 Kinect joints and 4 branch joints on the spine
    CHECK(clip.frameCount == 156);  // 154 lines and 2 frames filled in the gaps
    REQUIRE(runCli("notate " + shellQuoted(path) + " -o " + shellQuoted(score)).exitCode == 0);
    kg::test::CliRun symbols = runCli("symbols " + shellQuoted(score));
    CHECK(symbols.out.find("R.upper_arm") != std::string::npos);
    CHECK(runCli("roundtrip " + shellQuoted(path)).out == "0\n");
    // A broken capture: exit 2, with file, line and column.
    const std::string broken = kg::test::tempPath(".csv");
    { std::ofstream(broken) << "1,2,3\n"; }
    kg::test::CliRun bad = runCli("notate " + shellQuoted(broken) + " -o " + shellQuoted(score));
    CHECK(bad.exitCode == 2);
    CHECK(bad.err.find(broken + ":1:6: error: expected 101 values") != std::string::npos);
    for (const std::string& f : {bvh, score, broken})
        std::filesystem::remove(f);
}
