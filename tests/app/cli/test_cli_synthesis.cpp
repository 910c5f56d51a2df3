// The command-line contract of synthesize and roundtrip.

#include "testsupport.h"

#include "bvh/bvhreader.h"

using kg::test::runCli;

using kg::test::kSample;
using kg::test::quote;

TEST_CASE("synthesize and roundtrip answer --help", "[cli]") {
    for (const char* command : {"synthesize", "roundtrip"}) {
        kg::test::CliRun run = runCli(std::string(command) + " --help");
        CHECK(run.exitCode == 0);
        CHECK(run.out.find(std::string("usage: kinetograph-cli ") + command) == 0);
    }
}

TEST_CASE("roundtrip of the sample prints 0", "[cli]") {
    kg::test::CliRun run = runCli("roundtrip " + quote(kSample));
    CHECK(run.exitCode == 0);
    CHECK(run.out == "0\n");
}

TEST_CASE("synthesize writes the edited motion and refuses another source", "[cli]") {
    const std::string score = kg::test::tempPath(".lnd"), edited = kg::test::tempPath(".lnd");
    const std::string out = kg::test::tempPath(".bvh");
    REQUIRE(runCli("notate " + quote(kSample) + " -o " + quote(score)).exitCode == 0);
    REQUIRE(runCli("edit " + quote(score) + " -o " + quote(edited) +
                   " --set L.upper_arm@3=forward/high")
                .exitCode == 0);
    kg::test::CliRun run = runCli("synthesize " + quote(edited) + " -o " + quote(out));
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    const kg::core::Clip source = kg::core::readBvhFile(kSample).value();
    const kg::core::Clip result = kg::core::readBvhFile(out).value();
    REQUIRE(result.nodes.size() == source.nodes.size());
    CHECK(result.frameTimeText == source.frameTimeText);
    CHECK(result.frameCount == source.frameCount);
    // Frame 0 (far from beat 3) is the source's; frames inside the edited symbol are not.
    const std::size_t stride = source.channelCount();
    CHECK(std::equal(result.frames.begin(), result.frames.begin() + static_cast<long>(stride),
                     source.frames.begin()));
    CHECK_FALSE(std::equal(result.frames.begin() + 190 * static_cast<long>(stride),
                           result.frames.begin() + 191 * static_cast<long>(stride),
                           source.frames.begin() + 190 * static_cast<long>(stride)));
    // The unedited score synthesizes to the source exactly.
    REQUIRE(runCli("synthesize " + quote(score) + " -o " + quote(out)).exitCode == 0);
    CHECK(kg::core::sameContent(kg::core::readBvhFile(out).value(), source));
    // Another source is refused unless forced.
    const std::string other = kg::test::tempPath(".bvh");
    REQUIRE(runCli("convert " +
                   quote(kg::test::dataPath("../../resources/sample/kinetograph_sample.bvh")) +
                   " -o " + quote(other))
                .exitCode == 0);
    kg::test::CliRun refused =
        runCli("synthesize " + quote(score) + " -o " + quote(out) + " --source " + quote(other));
    if (kg::test::slurp(other) != kg::test::slurp(kSample)) {
        CHECK(refused.exitCode == 2);
        CHECK(refused.err.find("is not the motion the score was made from") != std::string::npos);
        CHECK(runCli("synthesize " + quote(score) + " -o " + quote(out) + " --source " +
                     quote(other) + " --force")
                  .exitCode == 0);
    }
    CHECK(runCli("synthesize " + quote(score) + " -o " + quote(out) + " --source /nonexistent.bvh")
              .exitCode == 2);
    CHECK(runCli("synthesize " + quote(score) + " -o " + quote(out) + " --template " +
                 quote(kg::test::dataPath("bvh/bad/empty.bvh")))
              .exitCode == 2);
    CHECK(runCli("synthesize " + quote(score)).exitCode == 1);
    for (const std::string& f : {score, edited, out, other})
        std::filesystem::remove(f);
}

TEST_CASE("render lays the score out on pages as PDF, SVG or PNG (or says it is not built in)",
          "[cli]") {
    const std::string score = kg::test::dataPath("golden/kinetograph_sample.lnd");
#ifdef KG_CLI_HAS_RENDER
    // The sample at twice the scale: three pages. PDF in one file, SVG and PNG one per page.
    for (const char* extension : {".pdf", ".svg", ".png"}) {
        INFO(extension);
        const std::string base = kg::test::tempPath("");
        const std::string out = base + extension;
        kg::test::CliRun run = runCli("render " + quote(score) + " -o " + quote(out) +
                                      " --scale 2 --title 'A title' --dpi 40 --staves-per-page 1");
        CHECK(run.exitCode == 0);
        std::vector<std::string> files;
        if (std::string(extension) == ".pdf")
            files = {out};
        else
            for (int page = 1; page <= 3; ++page)
                files.push_back(base + "-" + std::to_string(page) + extension);
        std::string listed;
        for (const std::string& file : files)
            listed += file + "\n";
        CHECK(run.out == listed);
        for (const std::string& file : files) {
            const std::string bytes = kg::test::slurp(file);
            if (std::string(extension) == ".png")
                CHECK(bytes.rfind("\x89PNG", 0) == 0);
            else if (std::string(extension) == ".svg")
                CHECK(bytes.find("<svg") != std::string::npos);
            else
                CHECK(bytes.rfind("%PDF", 0) == 0);
            CHECK(bytes.size() > 5000);
            std::filesystem::remove(file);
        }
    }
    // The whole staff as one picture, as before pages.
    const std::string staff = kg::test::tempPath(".png");
    CHECK(runCli("render " + quote(score) + " -o " + quote(staff) + " --staff").exitCode == 0);
    CHECK(kg::test::slurp(staff).rfind("\x89PNG", 0) == 0);
    std::filesystem::remove(staff);
    kg::test::CliRun unknown =
        runCli("render " + quote(score) + " -o " + quote(kg::test::tempPath(".txt")));
    CHECK(unknown.exitCode == 2);
    CHECK(unknown.err.find("unknown format: use .pdf, .svg or .png") != std::string::npos);
    // Wrong options are usage errors (1) before anything is drawn; a broken score is bad input.
    for (const char* wrong :
         {"--paper B7", "--scale 0", "--scale x", "--bars-per-staff 0", "--bars-per-staff 65",
          "--staves-per-page 17", "--dpi 5", "--title"}) {
        INFO(wrong);
        kg::test::CliRun refused = runCli("render " + quote(score) + " -o " +
                                          quote(kg::test::tempPath(".pdf")) + " " + wrong);
        CHECK(refused.exitCode == 1);
        CHECK_FALSE(refused.err.empty());
    }
    kg::test::CliRun broken = runCli("render " + quote(kg::test::dataPath("bvh/bad/empty.bvh")) +
                                     " -o " + quote(kg::test::tempPath(".pdf")));
    CHECK(broken.exitCode == 2);
    CHECK(broken.err.find("empty.bvh") != std::string::npos);
#else
    kg::test::CliRun run = runCli("render " + quote(score) + " -o out.png");
    CHECK(run.exitCode == 1);
    CHECK(run.err == "kinetograph-cli: render is not built in (no kinetograph-render beside this "
                     "kinetograph-cli: it was built without Qt)\n");
#endif
}
