// Joint mapping: name reading, suggestions against reviewed expectations for every human
// skeleton of ../shared/bvh, the topology fallback, resolving, and preset files.

#include "motiongenerator.h"
#include "testsupport.h"

#include "bvh/bvhreader.h"
#include "mapping/jointnames.h"
#include "mapping/mappingsuggest.h"
#include "util/atomicfile.h"
#include "util/json.h"

#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

using namespace kg::core;

namespace {

Clip chainClip(const std::vector<std::pair<std::string, int>>& joints) {
    // joints: (name, parent index), each one unit above its parent (only the names matter here).
    std::string text = "HIERARCHY\n";
    std::vector<std::vector<int>> children(joints.size());
    for (std::size_t i = 1; i < joints.size(); ++i)
        children[static_cast<size_t>(joints[i].second)].push_back(static_cast<int>(i));
    std::function<void(int)> emit = [&](int i) {
        text += i == 0 ? "ROOT " : "JOINT ";
        text += joints[static_cast<size_t>(i)].first;
        text += "\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
        if (children[static_cast<size_t>(i)].empty())
            text += "End Site\n{\nOFFSET 0 1 0\n}\n";
        for (int c : children[static_cast<size_t>(i)])
            emit(c);
        text += "}\n";
    };
    emit(0);
    text += "MOTION\nFrames: 0\nFrame Time: 0.1\n";
    return readBvhText(text, "names.bvh").value();
}

// "j<index>": the anonymous names of the topology test.
std::string anonymousName(int index) {
    std::string name = "j";
    name += std::to_string(index);
    return name;
}

} // namespace

TEST_CASE("joint names are read as side and body word", "[mapping]") {
    struct Case {
        const char* name;
        Side side;
        const char* word;
        int index;
    };
    const Case cases[] = {
        {"mixamorig:LeftForeArm", Side::Left, "forearm", -1},
        {"UpperArm_L", Side::Left, "upperarm", -1},
        {"lShldr", Side::Left, "shldr", -1},
        {"ShoulderLeft", Side::Left, "shoulder", -1},
        {"upperleg01.L", Side::Left, "upperleg", 1},
        {"RHipJoint", Side::Right, "hipjoint", -1},
        {"LowerBack", Side::Centre, "lowerback", -1},
        {"Spine1", Side::Centre, "spine", 1},
        {"r_elbow", Side::Right, "elbow", -1},
        {"Hand.R", Side::Right, "hand", -1},
        {"toe1-1.L", Side::Left, "toe1", 1},
        {"RightHand_End", Side::Right, "handend", -1},
        {"Character1:RightUpLeg", Side::Right, "upleg", -1},
        {"Bip01 L Thigh", Side::Left, "thigh", -1},
    };
    for (const Case& c : cases) {
        INFO(c.name);
        JointName name = parseJointName(c.name);
        CHECK(name.side == c.side);
        CHECK(name.word == c.word);
        CHECK(name.index == c.index);
    }
}

TEST_CASE("the suggestion for every human skeleton equals its reviewed mapping",
          "[mapping][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    int checked = 0;
    for (const auto& entry :
         std::filesystem::directory_iterator(kg::test::dataPath("mappings/expected"))) {
        const std::string stem = entry.path().stem().string();
        INFO(stem);
        nlohmann::json expected = nlohmann::json::parse(kg::test::slurp(entry.path().string()));
        JointMapping want = mappingFromJson(expected, entry.path().string()).value();
        Clip clip = readBvhFile(kg::test::sharedPath("bvh/" + stem + ".bvh")).value();
        MappingSuggestion got = suggestMapping(clip);
        CHECK(got.mapping == want);
        CHECK(got.family == expected["suggestion"]["family"]);
        std::vector<std::string> unmapped;
        for (const ColumnKey& key : got.unmapped)
            unmapped.push_back(columnKeyText(key));
        CHECK(unmapped == expected["suggestion"]["unmapped"].get<std::vector<std::string>>());
        CHECK(got.sure == expected["suggestion"]["sure"].get<bool>());
        if (got.sure)
            CHECK(resolveMapping(got.mapping, clip).ok());
        ++checked;
    }
    CHECK(checked == 18);
}

TEST_CASE("the suggestion reads Kinect and HumanIK names", "[mapping]") {
    Clip kinect = chainClip({{"SpineBase", -1},    {"SpineMid", 0},    {"SpineShoulder", 1},
                             {"Neck", 2},          {"Head", 3},        {"ShoulderLeft", 2},
                             {"ElbowLeft", 5},     {"WristLeft", 6},   {"HandLeft", 7},
                             {"ShoulderRight", 2}, {"ElbowRight", 9},  {"WristRight", 10},
                             {"HandRight", 11},    {"HipLeft", 0},     {"KneeLeft", 13},
                             {"AnkleLeft", 14},    {"FootLeft", 15},   {"HipRight", 0},
                             {"KneeRight", 17},    {"AnkleRight", 18}, {"FootRight", 19}});
    MappingSuggestion k = suggestMapping(kinect);
    CHECK(k.family == "Kinect");
    CHECK(k.unmapped.empty());
    CHECK(k.mapping.columns.at({Side::Left, BodyPart::UpperArm}) ==
          SegmentJoints{"ShoulderLeft", "ElbowLeft"});
    CHECK(k.mapping.columns.at({Side::Right, BodyPart::Foot}) ==
          SegmentJoints{"AnkleRight", "FootRight"});
    CHECK(k.mapping.columns.at({Side::Centre, BodyPart::Head}) ==
          SegmentJoints{"Neck", "Head_End"});
    CHECK(k.mapping.leftHip == "HipLeft");
    JointMapping preset =
        loadMappingFile(std::string(KG_SOURCE_DIR) + "/templates/mappings/kinect.json").value();
    CHECK(resolveMapping(preset, kinect).ok());
}

TEST_CASE("where names say nothing, the hierarchy's shape maps the limbs", "[mapping][shared]") {
    std::string path = kg::test::sharedPath("bvh/cmu31_xia_angry_13_120fps.bvh");
    if (path.empty())
        return;
    Clip named = readBvhFile(path).value();
    Clip anonymous = named;
    for (std::size_t i = 0; i < anonymous.nodes.size(); ++i)
        if (!anonymous.nodes[i].endSite)
            anonymous.nodes[i].name = anonymousName(static_cast<int>(i));
    MappingSuggestion got = suggestMapping(anonymous);
    CHECK_FALSE(got.sure);
    CHECK(got.byTopology.size() == 14);
    CHECK(got.confidence == Approx(0.5));
    // The legs and the left arm land on the joints the names would have given, sides included.
    auto joint = [&](const std::string& name) { return anonymousName(findNode(named, name)); };
    CHECK(got.mapping.columns.at({Side::Left, BodyPart::Thigh}) ==
          SegmentJoints{joint("LeftUpLeg"), joint("LeftLeg")});
    CHECK(got.mapping.columns.at({Side::Right, BodyPart::LowerLeg}) ==
          SegmentJoints{joint("RightLeg"), joint("RightFoot")});
    CHECK(got.mapping.columns.at({Side::Left, BodyPart::UpperArm}) ==
          SegmentJoints{joint("LeftArm"), joint("LeftForeArm")});
    CHECK(resolveMapping(got.mapping, anonymous).ok());
}

TEST_CASE("resolving names what is wrong", "[mapping]") {
    Clip clip = chainClip(
        {{"Hips", -1}, {"LeftUpLeg", 0}, {"LeftLeg", 1}, {"RightUpLeg", 0}, {"RightLeg", 3}});
    JointMapping mapping;
    mapping.columns[{Side::Left, BodyPart::Thigh}] = {"LeftUpLeg", "LeftLeg"};
    mapping.columns[{Side::Right, BodyPart::Thigh}] = {"RightUpLeg", "RightLeg"};
    Result<ResolvedMapping> ok = resolveMapping(mapping, clip);
    REQUIRE(ok.ok());
    CHECK(ok->leftHip == findNode(clip, "LeftUpLeg"));
    CHECK(ok->rightHip == findNode(clip, "RightUpLeg"));
    CHECK(ok->segments.size() == 2);

    JointMapping crossed = mapping;
    crossed.columns[{Side::Left, BodyPart::Thigh}] = {"LeftUpLeg", "RightLeg"};
    CHECK(resolveMapping(crossed, clip).error().message ==
          "L.thigh: 'RightLeg' does not descend from 'LeftUpLeg'");
    JointMapping missing = mapping;
    missing.columns[{Side::Right, BodyPart::Thigh}] = {"RightUpLeg", "RightKnee"};
    CHECK(resolveMapping(missing, clip).error().message ==
          "R.thigh distal: the clip has no joint 'RightKnee'");
    JointMapping sameHips = mapping;
    sameHips.leftHip = sameHips.rightHip = "Hips";
    CHECK(resolveMapping(sameHips, clip).error().message ==
          "the left and right hips are the same joint");
    JointMapping endSite = mapping;
    endSite.columns[{Side::Left, BodyPart::LowerLeg}] = {"LeftLeg", "LeftLeg_End"};
    CHECK(resolveMapping(endSite, clip).ok());
}

TEST_CASE("every preset in templates/mappings loads, and saving reads back the same", "[mapping]") {
    int presets = 0;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(KG_SOURCE_DIR) + "/templates/mappings")) {
        INFO(entry.path().string());
        Result<JointMapping> preset = loadMappingFile(entry.path().string());
        REQUIRE(preset.ok());
        CHECK(preset->columns.size() >= 12); // Bandai Namco's hands have no length to map
        CHECK_FALSE(preset->name.empty());
        const std::string copy = kg::test::tempPath(".json");
        REQUIRE(saveMappingFile(*preset, copy).ok());
        CHECK(loadMappingFile(copy).value() == *preset);
        std::filesystem::remove(copy);
        ++presets;
    }
    CHECK(presets == 8);
}

TEST_CASE("a wrong preset is refused with a message naming the place", "[mapping]") {
    auto refuse = [](const std::string& text) {
        Result<nlohmann::json> json = parseJson(text, "preset.json");
        if (!json)
            return json.error().format();
        Result<JointMapping> mapping = mappingFromJson(*json, "preset.json");
        REQUIRE_FALSE(mapping.ok());
        return mapping.error().format();
    };
    const std::string head = R"({"format": "kinetograph-mapping", "version": 1, "up_axis": "Y", )";
    CHECK(refuse("{\n  \"format\": \"kinetograph-mapping\",\n  \"version\": 1,,\n}") ==
          "preset.json:3:16: JSON: syntax error while parsing object key - unexpected ','; "
          "expected string literal");
    CHECK(refuse(R"({"format": "something-else", "version": 1})") ==
          "preset.json: /format: is \"something-else\", expected \"kinetograph-mapping\"");
    CHECK(refuse(R"({"format": "kinetograph-mapping", "version": 7})") ==
          "preset.json: /version: version 7 is not supported (this program reads 1 to 1; a newer "
          "Kinetograph wrote it?)");
    CHECK(refuse(head + R"("columns": {"L.wing": {"proximal": "a", "distal": "b"}}})") ==
          "preset.json: /columns/L.wing: unknown column \"L.wing\"");
    CHECK(refuse(head + R"("columns": {"torso": {"proximal": "Hips"}}})") ==
          "preset.json: /columns/torso: missing \"distal\"");
    CHECK(
        refuse(
            R"({"format": "kinetograph-mapping", "version": 1, "up_axis": "X", "columns": {}})") ==
        "preset.json: /up_axis: must be \"Y\" or \"Z\", not \"X\"");
    CHECK(refuse(head + R"("columns": []})") == "preset.json: /columns: must be an object");
}

namespace {

// Every human skeleton the suggestion is reviewed on (../shared/bvh, by its expectation file),
// and the test generator's three families (CMU, Mixamo, Bandai names), each with a motion.
std::vector<std::pair<std::string, Clip>> humanClips() {
    std::vector<std::pair<std::string, Clip>> out;
    for (const auto& entry :
         std::filesystem::directory_iterator(kg::test::dataPath("mappings/expected"))) {
        const std::string stem = entry.path().stem().string();
        out.emplace_back(stem, readBvhFile(kg::test::sharedPath("bvh/" + stem + ".bvh")).value());
    }
    for (auto family :
         {kg::test::Family::Cmu, kg::test::Family::Mixamo, kg::test::Family::Bandai}) {
        const kg::test::GeneratorSpec spec{family, {2, 1, 0}, UpAxis::Y, 30, 60, 0, 0, 7};
        const NotationSettings settings = NotationSettings::defaultsFor(1.0 / spec.fps);
        out.emplace_back(
            "generated family " + std::to_string(static_cast<int>(family)),
            kg::test::generateMotion(spec, kg::test::randomKnownScore(spec, settings), settings));
    }
    return out;
}

} // namespace

namespace {

// The clip with every joint of one side renamed "J<index>" (a name that says nothing), and the
// old name of each renamed joint -> its new one.
std::pair<Clip, std::map<std::string, std::string>> withSideRenamed(const Clip& clip, Side side) {
    Clip renamed = clip;
    std::map<std::string, std::string> names;
    for (std::size_t i = 0; i < renamed.nodes.size(); ++i) {
        ClipNode& node = renamed.nodes[i];
        if (node.endSite || parseJointName(node.name).side != side)
            continue;
        names[node.name] = "J" + std::to_string(i);
        node.name = names[node.name];
    }
    return {renamed, names};
}

std::string renamedJoint(const std::string& name, const std::map<std::string, std::string>& names) {
    const std::string end = "_End";
    if (auto it = names.find(name); it != names.end())
        return it->second;
    if (name.size() > end.size() && name.ends_with(end))
        return renamedJoint(name.substr(0, name.size() - end.size()), names) + end;
    return name;
}

} // namespace

TEST_CASE("with one side's names meaningless, the other side's mirror maps it the same",
          "[mapping][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    int files = 0, columns = 0, same = 0;
    for (const auto& [stem, clip] : humanClips()) {
        const MappingSuggestion named = suggestMapping(clip);
        for (Side side : {Side::Left, Side::Right}) {
            INFO(stem << (side == Side::Left ? ", left renamed" : ", right renamed"));
            const auto [renamed, names] = withSideRenamed(clip, side);
            const MappingSuggestion got = suggestMapping(renamed);
            for (const auto& [key, joints] : named.mapping.columns) {
                INFO(columnKeyText(key));
                ++columns;
                auto it = got.mapping.columns.find(key);
                const bool right = it != got.mapping.columns.end() &&
                                   it->second == SegmentJoints{renamedJoint(joints.proximal, names),
                                                               renamedJoint(joints.distal, names)};
                same += right;
                CHECK(right);
            }
            // As sure as with the names: a mirrored column is not a guess.
            CHECK(got.sure == named.sure);
            CHECK(got.mapping.columns.size() == named.mapping.columns.size());
        }
        ++files;
    }
    WARN("one side renamed: " << same << " of " << columns << " columns as with the names, over "
                              << files << " files, each side in turn");
    CHECK(files == 21);
}

TEST_CASE("a left thigh named like nothing known is mapped as the right one's mirror",
          "[mapping][shared]") {
    const std::string path = kg::test::sharedPath("bvh/cmu31_xia_angry_13_120fps.bvh");
    if (path.empty())
        return;
    Clip clip = readBvhFile(path).value();
    clip.nodes[static_cast<std::size_t>(findNode(clip, "LeftUpLeg"))].name = "LeftUpLegX";
    const MappingSuggestion got = suggestMapping(clip);
    CHECK(got.sure);
    CHECK(got.mapping.columns.at({Side::Left, BodyPart::Thigh}) ==
          SegmentJoints{"LeftUpLegX", "LeftLeg"});
    CHECK(got.mapping.leftHip == "LeftUpLegX");
    CHECK(std::any_of(got.evidence.begin(), got.evidence.end(), [](const ColumnEvidence& e) {
        return e.column == ColumnKey{Side::Left, BodyPart::Thigh} &&
               e.how == MappingEvidence::Mirror &&
               e.why == "LeftUpLegX -> LeftLeg, mirroring R.thigh (RightUpLeg -> RightLeg)";
    }));
    // A name with a letter outside ASCII says nothing either; the mirror places it the same.
    clip.nodes[static_cast<std::size_t>(findNode(clip, "LeftUpLegX"))].name =
        "Oberschenkel_\xc3\x9c";
    const MappingSuggestion umlaut = suggestMapping(clip);
    CHECK(umlaut.sure);
    CHECK(umlaut.mapping.columns.at({Side::Left, BodyPart::Thigh}) ==
          SegmentJoints{"Oberschenkel_\xc3\x9c", "LeftLeg"});
}

TEST_CASE("with every name meaningless, the shape alone maps the columns the names do, unsure",
          "[mapping][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    int columns = 0, same = 0;
    std::string report;
    for (const auto& [stem, clip] : humanClips()) {
        const MappingSuggestion named = suggestMapping(clip);
        Clip anonymous = clip;
        std::map<std::string, std::string> names;
        for (std::size_t i = 0; i < anonymous.nodes.size(); ++i)
            if (!anonymous.nodes[i].endSite) {
                names[anonymous.nodes[i].name] = anonymousName(static_cast<int>(i));
                anonymous.nodes[i].name = names[anonymous.nodes[i].name];
            }
        const MappingSuggestion got = suggestMapping(anonymous);
        INFO(stem);
        CHECK_FALSE(got.sure); // a guess is never sure
        int right = 0;
        std::string wrong;
        for (const auto& [key, joints] : named.mapping.columns) {
            auto it = got.mapping.columns.find(key);
            if (it != got.mapping.columns.end() &&
                it->second == SegmentJoints{renamedJoint(joints.proximal, names),
                                            renamedJoint(joints.distal, names)})
                ++right;
            else
                wrong += " " + columnKeyText(key);
        }
        columns += static_cast<int>(named.mapping.columns.size());
        same += right;
        report += "\n  " + stem + ": " + std::to_string(right) + " of " +
                  std::to_string(named.mapping.columns.size()) +
                  (wrong.empty() ? "" : ", not" + wrong);
    }
    WARN("every name meaningless: " << same << " of " << columns << " columns as with the names"
                                    << report);
}

TEST_CASE("with names shuffled between joints, the suggestion is never sure of a wrong column",
          "[mapping][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    int files = 0, wrongButSure = 0, inDoubt = 0;
    for (const auto& [stem, clip] : humanClips()) {
        const MappingSuggestion named = suggestMapping(clip);
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            INFO(stem << " shuffle " << seed);
            Clip shuffled = clip;
            std::vector<std::size_t> joints;
            for (std::size_t i = 0; i < clip.nodes.size(); ++i)
                if (!clip.nodes[i].endSite)
                    joints.push_back(i);
            std::vector<std::size_t> order = joints;
            std::mt19937_64 random(seed);
            std::shuffle(order.begin(), order.end(), random);
            std::map<std::string, std::string> names; // the joint's own name -> its new one
            for (std::size_t k = 0; k < joints.size(); ++k) {
                shuffled.nodes[joints[k]].name = clip.nodes[order[k]].name;
                names[clip.nodes[joints[k]].name] = clip.nodes[order[k]].name;
            }
            const MappingSuggestion got = suggestMapping(shuffled);
            // Right = the columns on the joints the real names gave (whatever they are called).
            bool right = got.mapping.columns.size() == named.mapping.columns.size();
            for (const auto& [key, segment] : named.mapping.columns) {
                auto it = got.mapping.columns.find(key);
                right = right && it != got.mapping.columns.end() &&
                        it->second == SegmentJoints{renamedJoint(segment.proximal, names),
                                                    renamedJoint(segment.distal, names)};
            }
            if (got.sure)
                CHECK(right);
            wrongButSure += got.sure && !right;
            inDoubt += !got.doubts().empty();
        }
        ++files;
    }
    WARN("names shuffled: " << inDoubt << " of " << 3 * files << " suggestions in doubt, "
                            << wrongButSure << " wrong but sure");
    CHECK(wrongButSure == 0);
}

namespace {

// A game-engine rig with short names: UpArm_L, LoArm_L, UpLeg_L, LoLeg_L, five fingers on each
// hand, eyes under the head. Y up, facing +Z, left +X.
std::string gameRig(bool shortNames) {
    std::string text = "HIERARCHY\n";
    int depth = 0;
    auto open = [&](const std::string& name, double x, double y, double z) {
        text += std::string(depth, ' ') + (depth == 0 ? "ROOT " : "JOINT ") + name + "\n" +
                std::string(depth, ' ') + "{\nOFFSET " + std::to_string(x) + " " +
                std::to_string(y) + " " + std::to_string(z) +
                "\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
        ++depth;
    };
    auto end = [&](double x, double y, double z) {
        text += "End Site\n{\nOFFSET " + std::to_string(x) + " " + std::to_string(y) + " " +
                std::to_string(z) + "\n}\n";
    };
    auto close = [&](int n) {
        for (int i = 0; i < n; ++i) {
            text += "}\n";
            --depth;
        }
    };
    open("Pelvis", 0, 95, 0);
    for (const char* s : {"L", "R"}) {
        const double x = std::string(s) == "L" ? 1 : -1;
        open(std::string(shortNames ? "UpLeg_" : "Thigh_") + s, 9 * x, -6, 0);
        open(std::string(shortNames ? "LoLeg_" : "Calf_") + s, 0, -42, 0);
        open(std::string("Foot_") + s, 0, -41, 0);
        open(std::string("Toe_") + s, 0, -6, 13);
        end(0, 0, 6);
        close(4);
    }
    open("Spine", 0, 12, 0);
    open("Chest", 0, 25, 0);
    for (const char* s : {"L", "R"}) {
        const double x = std::string(s) == "L" ? 1 : -1;
        open(std::string("Clavicle_") + s, 4 * x, 12, 0);
        open(std::string(shortNames ? "UpArm_" : "UpperArm_") + s, 14 * x, 0, 0);
        open(std::string(shortNames ? "LoArm_" : "LowerArm_") + s, 28 * x, 0, 0);
        open(std::string("Hand_") + s, 25 * x, 0, 0);
        const char* fingers[] = {"Thumb", "Index", "Middle", "Ring", "Pinky"};
        for (int f = 0; f < 5; ++f) {
            open(std::string(fingers[f]) + "1_" + s, (f == 0 ? 3 : 9) * x, 0, 3.0 - 1.5 * f);
            open(std::string(fingers[f]) + "2_" + s, 3 * x, 0, 0);
            end(2 * x, 0, 0);
            close(2);
        }
        close(4);
    }
    open("Neck", 0, 15, 0);
    open("Head", 0, 8, 1);
    end(0, 17, 0);
    for (const char* s : {"L", "R"}) {
        open(std::string("Eye_") + s, (std::string(s) == "L" ? 3 : -3), 6, 8);
        end(0, 0, 1);
        close(1);
    }
    close(5); // head, neck, chest, spine, pelvis
    text += "MOTION\nFrames: 1\nFrame Time: 0.0333333\n";
    for (std::size_t at = text.find("CHANNELS 3"); at != std::string::npos;
         at = text.find("CHANNELS 3", at + 1))
        text += "0 0 0 ";
    text += "\n";
    return text;
}

} // namespace

TEST_CASE("a game-engine rig's short names map, and where names and shape disagree it is unsure",
          "[mapping]") {
    Clip rig = readBvhText(gameRig(true), "game.bvh").value();
    MappingSuggestion got = suggestMapping(rig);
    INFO(got.unresolved);
    CHECK(got.sure);
    CHECK(got.mapping.columns.at({Side::Left, BodyPart::UpperArm}) ==
          SegmentJoints{"UpArm_L", "LoArm_L"});
    CHECK(got.mapping.columns.at({Side::Left, BodyPart::LowerArm}) ==
          SegmentJoints{"LoArm_L", "Hand_L"});
    CHECK(got.mapping.columns.at({Side::Right, BodyPart::Thigh}) ==
          SegmentJoints{"UpLeg_R", "LoLeg_R"});
    CHECK(got.mapping.columns.at({Side::Right, BodyPart::LowerLeg}) ==
          SegmentJoints{"LoLeg_R", "Foot_R"});
    CHECK(got.mapping.columns.at({Side::Left, BodyPart::Hand}).proximal == "Hand_L");
    CHECK(got.mapping.columns.at({Side::Centre, BodyPart::Head}).proximal == "Neck");
    CHECK(got.mapping.columns.at({Side::Centre, BodyPart::Torso}) ==
          SegmentJoints{"Pelvis", "Neck"});
    // The same rig with its upper arms' names swapped between the sides: the names no longer
    // make an arm; the shape places both, and the suggestion says they are its guess.
    std::string swapped = gameRig(true);
    for (auto [a, b] : {std::pair{"UpArm_L", "UpArm_X"}, std::pair{"UpArm_R", "UpArm_L"},
                        std::pair{"UpArm_X", "UpArm_R"}})
        for (std::size_t at = swapped.find(a); at != std::string::npos; at = swapped.find(a))
            swapped.replace(at, std::string(a).size(), b);
    MappingSuggestion doubted = suggestMapping(readBvhText(swapped, "swapped.bvh").value());
    CHECK_FALSE(doubted.sure);
    const std::vector<ColumnEvidence> doubts = doubted.doubts();
    CHECK(std::any_of(doubts.begin(), doubts.end(), [](const ColumnEvidence& e) {
        return e.column == ColumnKey{Side::Left, BodyPart::UpperArm} &&
               e.how == MappingEvidence::Shape && e.why.find("UpArm_R -> LoArm_L") == 0;
    }));
    // And names that make whole limbs on the wrong joints: the legs' names swapped between the
    // sides, which the shape (the toes point forward, left = up x forward) contradicts.
    std::string misnamed = gameRig(true);
    for (const std::string joint : {"UpLeg_", "LoLeg_", "Foot_", "Toe_"})
        for (auto [a, b] : {std::pair{"L", "X"}, std::pair{"R", "L"}, std::pair{"X", "R"}})
            for (std::size_t at = misnamed.find(joint + a); at != std::string::npos;
                 at = misnamed.find(joint + a))
                misnamed.replace(at, joint.size() + 1, joint + b);
    const MappingSuggestion contradicted =
        suggestMapping(readBvhText(misnamed, "misnamed.bvh").value());
    CHECK_FALSE(contradicted.sure);
    const std::vector<ColumnEvidence> conflicts = contradicted.doubts();
    CHECK(std::any_of(conflicts.begin(), conflicts.end(), [](const ColumnEvidence& e) {
        return e.column == ColumnKey{Side::Left, BodyPart::Thigh} &&
               e.how == MappingEvidence::Conflict &&
               e.why == "UpLeg_L -> LoLeg_L by name, but the skeleton's shape puts it at UpLeg_R "
                        "-> LoLeg_R";
    }));
}
