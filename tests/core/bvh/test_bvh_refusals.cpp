// The malformed files of tests/data/bvh/bad: each refused with the exact message, line and
// column listed in EXPECTED.tsv (reviewed by hand), one or more per refusal of bvh.md.

#include "testsupport.h"

#include "bvh/bvhreader.h"
#include "util/atomicfile.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace kg::core;

namespace {

struct Expected {
    std::string file;
    int line = 0;
    int column = 0;
    std::string message;
};

std::vector<Expected> expectations() {
    std::ifstream in(kg::test::dataPath("bvh/bad/EXPECTED.tsv"));
    std::vector<Expected> out;
    std::string row;
    while (std::getline(in, row)) {
        if (row.empty() || row[0] == '#')
            continue;
        std::istringstream fields(row);
        Expected e;
        std::string line, column;
        std::getline(fields, e.file, '\t');
        std::getline(fields, line, '\t');
        std::getline(fields, column, '\t');
        std::getline(fields, e.message);
        e.line = std::stoi(line);
        e.column = std::stoi(column);
        out.push_back(e);
    }
    return out;
}

} // namespace

TEST_CASE("every malformed file is refused with its exact message, line and column",
          "[bvh][refuse]") {
    std::vector<Expected> all = expectations();
    REQUIRE(all.size() >= 30);
    for (const Expected& e : all) {
        INFO(e.file);
        std::string path = kg::test::dataPath("bvh/bad/" + e.file);
        Result<Clip> clip = readBvhFile(path);
        REQUIRE_FALSE(clip.ok());
        CHECK(clip.error().message == e.message);
        CHECK(clip.error().line == e.line);
        CHECK(clip.error().column == e.column);
        CHECK(clip.error().file == path);
        CHECK(clip.error().format() == path + ":" + std::to_string(e.line) + ":" +
                                           std::to_string(e.column) + ": " + e.message);
        // The in-memory reader refuses the same way.
        Result<Clip> again = readBvhText(readWholeFile(path).value(), e.file);
        REQUIRE_FALSE(again.ok());
        CHECK(again.error().message == e.message);
        CHECK(again.error().line == e.line);
    }
}

TEST_CASE("every file in the bad folder has an expectation", "[bvh][refuse]") {
    std::set<std::string> listed;
    for (const Expected& e : expectations())
        listed.insert(e.file);
    for (const auto& entry : std::filesystem::directory_iterator(kg::test::dataPath("bvh/bad")))
        if (entry.path().extension() == ".bvh")
            CHECK(listed.count(entry.path().filename().string()) == 1);
}

TEST_CASE("a file that cannot be opened is an I/O error naming it", "[bvh][refuse]") {
    Result<Clip> clip = readBvhFile("/nonexistent/dir/file.bvh");
    REQUIRE_FALSE(clip.ok());
    CHECK(clip.error().code == ErrorCode::Io);
    CHECK(clip.error().format().rfind("/nonexistent/dir/file.bvh: cannot open", 0) == 0);
}
