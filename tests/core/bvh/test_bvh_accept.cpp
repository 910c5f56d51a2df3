// What bvh.md lists under "Accept", on small texts written here.

#include "testsupport.h"

#include "bvh/bvhreader.h"
#include "bvh/bvhwriter.h"

#include <algorithm>
#include <cstdio>

using namespace kg::core;

namespace {

Clip mustRead(const std::string& text) {
    Result<Clip> clip = readBvhText(text, "test.bvh");
    if (!clip.ok())
        FAIL(clip.error().format());
    return std::move(clip).value();
}

const std::string kTwoJoints =
    "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition "
    "Zrotation Xrotation Yrotation\n JOINT Chest\n {\n  OFFSET 0 5 0\n  CHANNELS 3 "
    "Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 3 0\n  }\n }\n}\nMOTION\n"
    "Frames: 2\nFrame Time: 0.033333\n0 1 2 3 4 5 6 7 8\n9 10 11 12 13 14 15 16 17\n";

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

} // namespace

TEST_CASE("line endings, a byte order mark and no final newline read the same", "[bvh][accept]") {
    Clip reference = mustRead(kTwoJoints);
    CHECK(reference.frameCount == 2);
    CHECK(reference.frames[17] == 17.0);
    CHECK(sameContent(reference, mustRead(replaceAll(kTwoJoints, "\n", "\r\n"))));
    CHECK(sameContent(reference, mustRead(replaceAll(kTwoJoints, "\n", "\r"))));
    CHECK(sameContent(reference, mustRead("\xEF\xBB\xBF" + kTwoJoints)));
    CHECK(sameContent(reference, mustRead(kTwoJoints.substr(0, kTwoJoints.size() - 1))));
    std::string mixed = replaceAll(kTwoJoints, "{\n", "{\r\n");
    CHECK(sameContent(reference, mustRead(mixed)));
}

TEST_CASE("whitespace, braces and keywords in any layout and case", "[bvh][accept]") {
    Clip reference = mustRead(kTwoJoints);
    std::string loose = replaceAll(kTwoJoints, " ", " \t  ");
    loose = replaceAll(loose, "Frames: \t  2", "Frames:2");
    CHECK(sameContent(reference, mustRead(loose)));
    std::string sameLineBraces =
        replaceAll(replaceAll(kTwoJoints, "Hips\n{", "Hips {"), "Chest\n {", "Chest{");
    sameLineBraces = replaceAll(sameLineBraces, "End Site\n  {", "End Site {");
    CHECK(sameContent(reference, mustRead(sameLineBraces)));
    std::string lower =
        replaceAll(replaceAll(replaceAll(kTwoJoints, "HIERARCHY", "hierarchy"), "OFFSET", "offset"),
                   "MOTION", "Motion");
    lower = replaceAll(replaceAll(lower, "Frame Time", "FRAME TIME"), "End Site", "end site");
    CHECK(sameContent(reference, mustRead(lower)));
    CHECK(
        sameContent(reference, mustRead(replaceAll(kTwoJoints, "End Site", "End Site ChestTip"))));
    CHECK(sameContent(reference, mustRead(replaceAll(kTwoJoints, "Frames: 2", "Frames:\t2"))));
}

TEST_CASE("names with colons, dots, dashes and spaces", "[bvh][accept]") {
    Clip clip = mustRead(replaceAll(replaceAll(kTwoJoints, "ROOT Hips", "ROOT mixamorig:Hips"),
                                    "JOINT Chest", "JOINT  upper chest.L-2  "));
    CHECK(clip.nodes[0].name == "mixamorig:Hips");
    CHECK(clip.nodes[1].name == "upper chest.L-2");
    CHECK(clip.displayName(2) == "upper chest.L-2_End");
}

TEST_CASE("duplicate names are kept and reported", "[bvh][accept]") {
    Clip clip = mustRead(replaceAll(kTwoJoints, "JOINT Chest", "JOINT Hips"));
    CHECK(clip.nodes[1].name == "Hips");
    REQUIRE(clip.warnings.size() == 1);
    CHECK(clip.warnings[0].message == "duplicate joint name 'Hips' (first on line 2)");
    CHECK(clip.warnings[0].line == 6);
}

TEST_CASE("channel layouts: any count and order, several roots, no End Site", "[bvh][accept]") {
    std::string text = "HIERARCHY\nROOT a\n{\n OFFSET 1 2 3\n CHANNELS 2 Yrotation Xposition\n "
                       "JOINT b\n {\n  OFFSET 0 1 0\n"
                       "  CHANNELS 0\n }\n}\nROOT c\n{\n OFFSET 0 0 0\n}\nMOTION\nFrames: 1\nFrame "
                       "Time: .5\n7 8\n";
    Clip clip = mustRead(text);
    REQUIRE(clip.nodes.size() == 3);
    CHECK(clip.nodes[2].parent == -1);
    CHECK(clip.nodes[0].channels == std::vector<Channel>{Channel::Yrotation, Channel::Xposition});
    CHECK(clip.nodes[1].channels.empty());
    CHECK(clip.endSiteCount() == 0);
    CHECK(clip.frameTime == 0.5);
    CHECK(sameContent(clip, mustRead(writeBvhText(clip))));
}

TEST_CASE("zero frames, a single frame and numbers in every spelling", "[bvh][accept]") {
    Clip none = mustRead(
        replaceAll(kTwoJoints.substr(0, kTwoJoints.find("0 1 2")), "Frames: 2", "Frames: 0"));
    CHECK(none.frameCount == 0);
    CHECK(none.frames.empty());
    std::string numbers = replaceAll(kTwoJoints, "0 1 2 3 4 5 6 7 8",
                                     "-0.000000 1e-06 9.27E-16 .5 -.25 +3 "
                                     "0.12345678901234567 1E+2 7");
    Clip clip = mustRead(numbers);
    CHECK(std::signbit(clip.frames[0]));
    CHECK(clip.frames[1] == 1e-06);
    CHECK(clip.frames[2] == 9.27e-16);
    CHECK(clip.frames[3] == 0.5);
    CHECK(clip.frames[4] == -0.25);
    CHECK(clip.frames[5] == 3.0);
    CHECK(clip.frames[6] == 0.12345678901234567);
    CHECK(clip.frames[7] == 100.0);
    CHECK(sameContent(clip, mustRead(writeBvhText(clip))));
}

TEST_CASE("extra lines after the declared frames are ignored with a warning", "[bvh][accept]") {
    Clip clip = mustRead(kTwoJoints + "1 2 3\n8 29 59\n\n");
    CHECK(clip.frameCount == 2);
    REQUIRE(clip.warnings.size() == 1);
    CHECK(clip.warnings[0].message == "2 lines after the 2 declared frames ignored");
    CHECK(clip.warnings[0].line == 21);
}

TEST_CASE("streaming across chunk boundaries, CRLF split included", "[bvh][accept]") {
    std::string crlf = replaceAll(kTwoJoints, "\n", "\r\n");
    Clip reference = mustRead(kTwoJoints);
    std::string path = kg::test::tempPath(".bvh");
    for (const std::string* text : std::vector<const std::string*>{&kTwoJoints, &crlf}) {
        std::FILE* f = std::fopen(path.c_str(), "wb");
        std::fwrite(text->data(), 1, text->size(), f);
        std::fclose(f);
        Clip streamed = readBvhFile(path).value();
        CHECK(sameContent(reference, streamed));
    }
    std::remove(path.c_str());
}

TEST_CASE("the position rule can be set by the caller", "[bvh][accept]") {
    std::string text =
        "HIERARCHY\nROOT r\n{\n OFFSET 0 0 0\n JOINT j\n {\n  OFFSET 0 10 0\n  CHANNELS 3 "
        "Xposition "
        "Yposition Zposition\n }\n}\nMOTION\nFrames: 1\nFrame Time: 1\n0 0.000001 0\n";
    Clip detected = mustRead(text);
    CHECK(detected.positionRule == PositionRule::Add);
    REQUIRE(detected.warnings.size() == 1);
    Clip forced = readBvhText(text, "t", {PositionRule::Replace}).value();
    CHECK(forced.positionRule == PositionRule::Replace);
    CHECK(forced.warnings[0].message == "position channels on 1 non-root joint read as replacing "
                                        "the OFFSET (replace rule, chosen by the user)");
    Clip equal = mustRead(replaceAll(text, "0 0.000001 0", "0 10 0"));
    CHECK(equal.positionRule == PositionRule::Replace);
}

TEST_CASE("reading reports how far it is, and stops when told to", "[bvh][accept]") {
    // The sample: 600 frames, so a report at frame 0, 4096, ... sees at least the start.
    const std::string path =
        std::string(KG_SOURCE_DIR) + "/resources/sample/kinetograph_sample.bvh";
    std::vector<double> shares;
    Result<Clip> read = readBvhFile(path, {.progress = [&](double share) {
                                        shares.push_back(share);
                                        return true;
                                    }});
    REQUIRE(read.ok());
    REQUIRE_FALSE(shares.empty());
    CHECK(shares.front() == 0.0);
    CHECK(std::is_sorted(shares.begin(), shares.end()));
    CHECK(shares.back() < 1.0);
    // Told to stop: a refusal that says so, naming the file and the line it stopped at.
    Result<Clip> stopped = readBvhFile(path, {.progress = [](double) { return false; }});
    REQUIRE_FALSE(stopped.ok());
    CHECK(stopped.error().message == "cancelled");
    CHECK(isCancelled(stopped.error()));
    CHECK(stopped.error().file == path);
    CHECK(stopped.error().line > 0);
}
