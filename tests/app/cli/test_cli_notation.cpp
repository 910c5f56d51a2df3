// The command-line contract of mapping, notate, symbols and edit.

#include "testsupport.h"

#include "notation/lndfile.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

using kg::test::runCli;

using kg::test::kSample;
using kg::test::quote;

TEST_CASE("notation subcommands answer --help", "[cli]") {
    for (const char* command : {"mapping", "notate", "symbols", "edit"}) {
        INFO(command);
        kg::test::CliRun run = runCli(std::string(command) + " --help");
        CHECK(run.exitCode == 0);
        CHECK(run.out.find(std::string("usage: kinetograph-cli ") + command) == 0);
    }
}

TEST_CASE("mapping prints the suggestion and names what it could not map", "[cli][shared]") {
    kg::test::CliRun sample = runCli("mapping " + quote(kSample));
    REQUIRE(sample.exitCode == 0);
    nlohmann::json json = nlohmann::json::parse(sample.out);
    CHECK(json["columns"]["L.upper_arm"]["proximal"] == "LeftArm");
    CHECK(json["suggestion"]["sure"] == true);
    CHECK(sample.err.empty());
    std::string partial = kg::test::sharedPath("bvh/secondlife_stiffneck_partial.bvh");
    if (partial.empty())
        return;
    std::string out = kg::test::tempPath(".json");
    kg::test::CliRun run = runCli("mapping " + quote(partial) + " -o " + quote(out));
    CHECK(run.exitCode == 0);
    CHECK(run.err.rfind("kinetograph-cli: could not map: L.hand L.lower_arm", 0) == 0);
    CHECK(nlohmann::json::parse(kg::test::slurp(out))["columns"]["torso"]["proximal"] == "hip");
    std::filesystem::remove(out);
}

TEST_CASE("notate then symbols lists every symbol, sorted", "[cli]") {
    std::string score = kg::test::tempPath(".lnd");
    kg::test::CliRun run = runCli("notate " + quote(kSample) + " -o " + quote(score));
    REQUIRE(run.exitCode == 0);
    kg::test::CliRun symbols = runCli("symbols " + quote(score));
    REQUIRE(symbols.exitCode == 0);
    std::istringstream lines(symbols.out);
    std::string line;
    std::getline(lines, line);
    CHECK(line == "# column\tstart_tick\tduration_ticks\tvalue");
    std::vector<std::pair<std::string, long>> keys;
    std::size_t count = 0;
    while (std::getline(lines, line)) {
        std::istringstream fields(line);
        std::string column, start, duration, value;
        std::getline(fields, column, '\t');
        std::getline(fields, start, '\t');
        std::getline(fields, duration, '\t');
        std::getline(fields, value);
        keys.push_back({column, std::stol(start)});
        // Supports may be holds and turns; every other column has direction symbols.
        const std::optional<kg::core::SymbolValue> parsed = kg::core::parseValue(value);
        REQUIRE(parsed);
        CHECK((parsed->isDirection() || column.find("support") != std::string::npos));
        ++count;
    }
    CHECK(std::is_sorted(keys.begin(), keys.end()));
    CHECK(count == kg::core::loadScoreFile(score).value().symbolCount());
    CHECK(keys.front().first == "L.foot");
    CHECK(keys.back().first == "torso");
    // Settings reach the score.
    kg::test::CliRun slow =
        runCli("notate " + quote(kSample) +
               " --frames-per-beat 120 --beats-per-bar 3 --subdivision 2 -o " + quote(score));
    REQUIRE(slow.exitCode == 0);
    kg::core::Score s = kg::core::loadScoreFile(score).value();
    CHECK(s.settings.framesPerBeat == 120);
    CHECK(s.settings.beatsPerBar == 3);
    CHECK(s.settings.subdivision == 2);
    CHECK(runCli("notate " + quote(kSample) + " --subdivision 7 -o " + quote(score)).exitCode == 1);
    CHECK(runCli("notate " + quote(kSample) + " --mapping /nonexistent.json -o " + quote(score))
              .exitCode == 2);
    std::filesystem::remove(score);
}

TEST_CASE("edit applies operations in order and writes nothing when one fails", "[cli]") {
    std::string score = kg::test::tempPath(".lnd");
    std::string out = kg::test::tempPath(".lnd");
    REQUIRE(runCli("notate " + quote(kSample) + " -o " + quote(score)).exitCode == 0);
    const kg::core::Score before = kg::core::loadScoreFile(score).value();
    // L.upper_arm: the first symbol is 0..840 (place/low), the second 840..1800.
    const auto& arm = before.column({kg::core::Side::Left, kg::core::BodyPart::UpperArm})->symbols;
    REQUIRE(arm[0].duration == 840);
    kg::test::CliRun run = runCli(
        "edit " + quote(score) + " -o " + quote(out) +
        " --set L.upper_arm@0.5=right/high --resize L.upper_arm@0=1.5 --move L.upper_arm@0=0.25"
        " --delete L.upper_arm@2 --insert L.upper_arm@2:0.5=forward/low");
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    kg::core::Score after = kg::core::loadScoreFile(out).value();
    const auto& edited =
        after.column({kg::core::Side::Left, kg::core::BodyPart::UpperArm})->symbols;
    CHECK(edited[0].start == 120);
    CHECK(edited[0].duration == 720);
    CHECK(kg::core::valueText(edited[0].value) == "right/high");
    CHECK(edited[1].start == 960);
    CHECK(edited[1].duration == 240);
    CHECK(kg::core::valueText(edited[1].value) == "forward/low");
    CHECK_FALSE(edited[1].source.has_value());
    std::filesystem::remove(out);
    kg::test::CliRun bad = runCli("edit " + quote(score) + " -o " + quote(out) +
                                  " --set L.upper_arm@0=left/low --move L.upper_arm@0=-1");
    CHECK(bad.exitCode == 2);
    CHECK(bad.err.find("lie outside the motion") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));
    CHECK(runCli("edit " + quote(score) + " -o " + quote(out) + " --set L.wing@0=left/low")
              .exitCode == 2);
    CHECK(runCli("edit " + quote(score) + " -o " + quote(out) + " --set L.upper_arm@0=up/high")
              .exitCode == 2);
    CHECK(runCli("edit " + quote(score) + " -o " + quote(out) + " --delete L.upper_arm").exitCode ==
          1);
    CHECK(runCli("edit " + quote(score) + " -o " + quote(out)).exitCode == 1);
    CHECK(runCli("symbols " + quote(kg::test::dataPath("bvh/bad/empty.bvh"))).exitCode == 2);
    // The printed title alone, or with the edits: the symbols stay as they were.
    REQUIRE(
        runCli("edit " + quote(score) + " -o " + quote(out) + " --title 'Étude à deux'").exitCode ==
        0);
    kg::core::Score titled = kg::core::loadScoreFile(out).value();
    CHECK(titled.title == "Étude à deux");
    titled.title.clear();
    CHECK(titled == before);
    std::filesystem::remove(out);
    std::filesystem::remove(score);
}

namespace {

// The PyMO walk notated by the CLI into a temporary score; empty without ../shared.
std::string notatedWalk() {
    const std::string walk = kg::test::sharedPath("bvh/pymo_av8walk_xyz_120fps.bvh");
    if (walk.empty())
        return {};
    const std::string score = kg::test::tempPath(".lnd");
    REQUIRE(runCli("notate " + quote(walk) + " -o " + quote(score)).exitCode == 0);
    return score;
}

} // namespace

TEST_CASE("edit refuses to free a supporting leg while the other foot is in the air, exit 2",
          "[cli][supports]") {
    const std::string score = notatedWalk(), out = kg::test::tempPath(".lnd");
    if (score.empty())
        return;
    // Beat 2.5: the left foot carries the weight, the right one swings.
    kg::test::CliRun refused = runCli("edit " + quote(score) + " -o " + quote(out) +
                                      " --insert L.thigh@2.5:0.25=forward/middle");
    CHECK(refused.exitCode == 2);
    CHECK(refused.err.find("frees it, but the right foot is not on the floor") !=
          std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));
    // Support values go in and come out as the symbols listing spells them.
    kg::test::CliRun held = runCli("edit " + quote(score) + " -o " + quote(out) +
                                   " --insert support@0.25:0.25=turn/cw/2");
    REQUIRE(held.exitCode == 0);
    kg::test::CliRun listed = runCli("symbols " + quote(out));
    CHECK(listed.out.find("support\t120\t120\tturn/cw/2\n") != std::string::npos);
    kg::test::CliRun wrong =
        runCli("edit " + quote(score) + " -o " + quote(out) + " --insert L.upper_arm@0:0.25=hold");
    CHECK(wrong.exitCode == 2);
    CHECK(wrong.err.find("\"hold\" is a support sign") != std::string::npos);
    std::filesystem::remove(score);
    std::filesystem::remove(out);
}

TEST_CASE("edit --move of a walk's step moves its touch-down, and past the other foot's exits 2",
          "[cli][supports]") {
    const std::string score = notatedWalk(), out = kg::test::tempPath(".lnd");
    if (score.empty())
        return;
    // The left step at beat 6 (the right foot's step from beat 5 hands the weight over to it; the
    // right foot lands again at beat 7) a quarter beat later.
    const std::string before = runCli("symbols " + quote(score)).out;
    REQUIRE(before.find("R.support\t2400\t480\t") != std::string::npos);
    REQUIRE(before.find("L.support\t2880\t480\t") != std::string::npos);
    REQUIRE(runCli("edit " + quote(score) + " -o " + quote(out) + " --move L.support@6.5=0.25")
                .exitCode == 0);
    const std::string after = runCli("symbols " + quote(out)).out;
    CHECK(after.find("R.support\t2400\t600\t") != std::string::npos); // on until it lands
    CHECK(after.find("L.support\t3000\t360\t") != std::string::npos); // still ends at beat 7
    std::filesystem::remove(out);
    // A beat earlier it would land before the right foot's touch-down at beat 5: refused.
    kg::test::CliRun passed =
        runCli("edit " + quote(score) + " -o " + quote(out) + " --move L.support@6.5=-1");
    CHECK(passed.exitCode == 2);
    CHECK(passed.err.find("would pass the right foot's step at beat 5") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));
    std::filesystem::remove(score);
}

TEST_CASE("notate takes the support thresholds into the score, and --no-supports leaves them out",
          "[cli][supports]") {
    const std::string score = kg::test::tempPath(".lnd");
    REQUIRE(runCli("notate " + quote(kSample) +
                   " --contact-height 0.2 --bent-knee 40 --floor-height -6.5 -o " + quote(score))
                .exitCode == 0);
    kg::core::Score s = kg::core::loadScoreFile(score).value();
    CHECK(s.settings.supports.contactHeight == 0.2);
    CHECK(s.settings.supports.bentKnee == 40.0);
    CHECK(s.settings.supports.floorHeight == -6.5);
    CHECK(s.column({kg::core::Side::Left, kg::core::BodyPart::Support}));
    REQUIRE(runCli("notate " + quote(kSample) + " --no-supports -o " + quote(score)).exitCode == 0);
    s = kg::core::loadScoreFile(score).value();
    CHECK_FALSE(s.settings.supports.notate);
    CHECK_FALSE(s.column({kg::core::Side::Left, kg::core::BodyPart::Support}));
    kg::test::CliRun bad =
        runCli("notate " + quote(kSample) + " --contact-height -1 -o " + quote(score));
    CHECK(bad.exitCode == 1);
    CHECK(bad.err.find("the contact height") != std::string::npos);
    kg::test::CliRun word =
        runCli("notate " + quote(kSample) + " --bent-knee steep -o " + quote(score));
    CHECK(word.exitCode == 1);
    CHECK(word.err.find("--bent-knee expects a decimal number, not 'steep'") != std::string::npos);
    std::filesystem::remove(score);
}

namespace {

// The file at `path` with every joint renamed "J<n>" (names that say nothing), written to a
// fresh temporary file whose path is returned.
std::string withAnonymousJoints(const std::string& path) {
    std::istringstream in(kg::test::slurp(path));
    std::string text, line;
    int n = 0;
    while (std::getline(in, line)) {
        const auto word = line.find_first_not_of(" \t");
        for (const std::string keyword : {"ROOT ", "JOINT "})
            if (word != std::string::npos && line.compare(word, keyword.size(), keyword) == 0) {
                const bool cr = !line.empty() && line.back() == '\r';
                line =
                    line.substr(0, word) + keyword + "J" + std::to_string(n++) + (cr ? "\r" : "");
            }
        text += line + "\n";
    }
    const std::string out = kg::test::tempPath(".bvh");
    std::ofstream(out, std::ios::binary) << text;
    return out;
}

} // namespace

TEST_CASE("cli: an unsure mapping suggestion is refused with the columns in doubt, exit 2",
          "[cli][mapping][shared]") {
    const std::string source = kg::test::sharedPath("bvh/mocapbank_19j_zxy_crlf.bvh");
    if (source.empty())
        return;
    const std::string anonymous = withAnonymousJoints(source);
    const std::string score = kg::test::tempPath(".lnd");
    const auto refused = runCli("notate " + quote(anonymous) + " -o " + quote(score));
    CHECK(refused.exitCode == 2);
    CHECK(refused.err.find(anonymous + ": error: the suggested joint mapping is not sure") !=
          std::string::npos);
    CHECK(refused.err.find("  L.thigh: ") != std::string::npos);
    CHECK(refused.err.find("from the hierarchy's shape alone") != std::string::npos);
    CHECK(refused.err.find("--mapping MAP.json") != std::string::npos);
    CHECK(refused.err.find("--accept-suggestion") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(score)); // nothing written on a guess
    CHECK(runCli("roundtrip " + quote(anonymous)).exitCode == 2);

    // Told to go ahead, or given a mapping, it does.
    CHECK(
        runCli("notate " + quote(anonymous) + " --accept-suggestion -o " + quote(score)).exitCode ==
        0);
    CHECK(std::filesystem::exists(score));
    CHECK(runCli("roundtrip " + quote(anonymous) + " --accept-suggestion").exitCode == 0);
    const std::string mapping = kg::test::tempPath(".json");
    REQUIRE(runCli("mapping " + quote(anonymous) + " -o " + quote(mapping)).exitCode == 0);
    const std::string fromFile = kg::test::tempPath(".lnd");
    CHECK(runCli("notate " + quote(anonymous) + " --mapping " + quote(mapping) + " -o " +
                 quote(fromFile))
              .exitCode == 0);
    // A mapping of another skeleton: refused, naming the file, the joint, and what to do.
    const std::string other = kg::test::tempPath(".json");
    REQUIRE(runCli("mapping " + quote(kg::test::kSample) + " -o " + quote(other)).exitCode == 0);
    const auto misfit =
        runCli("notate " + quote(source) + " --mapping " + quote(other) + " -o " + quote(score));
    CHECK(misfit.exitCode == 2);
    CHECK(misfit.err.find(source + ": error: notation: ") != std::string::npos);
    CHECK(misfit.err.find("The mapping " + other + " does not fit this skeleton") !=
          std::string::npos);
    std::filesystem::remove(other);
    // A sure suggestion needs neither.
    CHECK(runCli("notate " + quote(source) + " -o " + quote(fromFile)).exitCode == 0);
    for (const std::string& p : {anonymous, score, mapping, fromFile})
        std::filesystem::remove(p);
}
