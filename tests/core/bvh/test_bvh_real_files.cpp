// The 20 real files of ../shared/bvh: counts and frame times as MANIFEST.md gives them, the
// warnings their quirks call for, and write/read identity.

#include "testsupport.h"

#include "bvh/bvhreader.h"
#include "bvh/bvhwriter.h"
#include "bvh/skeleton.h"
#include "kinematics/forwardkinematics.h"
#include "util/atomicfile.h"

#include <algorithm>
#include <glm/geometric.hpp>

using namespace kg::core;

namespace {

struct ManifestEntry {
    const char* file;
    std::size_t joints;
    std::size_t endSites;
    std::size_t channels; // from the manifest's layout: 6 on the root (or as listed), 3 elsewhere
    std::size_t frames;
    const char* frameTime;
    std::vector<std::string> warnings; // exact messages, in order
};

const std::string kReplace21 = "position channels on 21 non-root joints read as replacing the "
                               "OFFSET (replace rule, the default)";

const std::vector<ManifestEntry>& manifest() {
    static const std::vector<ManifestEntry> entries = {
        {"cmu31_01_01_hops_zyx.bvh", 31, 7, 96, 2752, ".0083333", {}},
        {"cmu31_01_03_ladder_large.bvh", 31, 7, 96, 4511, ".0083333", {}},
        {"boxing_toes_frames_mismatch.bvh",
         21,
         5,
         66,
         3069,
         "0.010000",
         {"1 line after the 3069 declared frames ignored"}},
        {"cmu31_pfnn_hierarchy_crlf_noeol.bvh", 31, 7, 96, 60, "0.0333333", {}},
        {"synthetic_sinusoidal_no_endsite.bvh", 4, 0, 15, 120, "0.016666666666666666", {}},
        {"cmu31_dme_example_mixed_eol.bvh", 31, 7, 96, 278, ".0083333", {}},
        {"cmu31_xia_angry_13_120fps.bvh", 31, 7, 96, 140, "0.008333", {}},
        {"cmu31_dme_rest_single_frame.bvh", 31, 7, 96, 1, "0.041667", {}},
        {"bandai1_dance_short_allpos_sci.bvh", 22, 5, 132, 1901, "0.0333333", {kReplace21}},
        {"bandai2_walk_elderly_004_allpos.bvh", 22, 5, 132, 466, "0.0333333", {kReplace21}},
        {"mixamo_rig_colon_names_zyx.bvh", 55, 15, 168, 69, "0.0333333", {}},
        {"mocapbank_19j_zxy_crlf.bvh", 19, 5, 60, 455, "0.033333", {}},
        {"pymo_av8walk_xyz_120fps.bvh", 23, 7, 72, 1064, "0.008333", {}},
        {"video2bvh_cxk_zup_spaces.bvh", 22, 5, 69, 900, "0.03333333333333333", {}},
        {"makehuman_face_poseunits_163j.bvh", 163, 49, 492, 60, "0.041667", {}},
        {"makehuman_tpose_173j_nonroot_pos.bvh",
         173,
         49,
         144 * 6 + 29 * 3,
         1,
         "0.041667",
         {"position channels on 143 non-root joints read as deltas added to the OFFSET (add rule, "
          "detected: their "
          "values are near zero where the OFFSET is not)"}},
        {"secondlife_foot_bottom_mixed_orders_qavimator.bvh",
         19,
         5,
         60,
         290,
         "0.033333",
         {"24 lines after the 290 declared frames ignored"}},
        {"secondlife_bento_tower_69j.bvh", 69, 43, 210, 71, "0.041667", {}},
        {"secondlife_stiffneck_partial.bvh",
         8,
         1,
         30,
         2,
         "0.041667",
         {"position channels on 1 non-root joint read as replacing the OFFSET (replace rule, the "
          "default)"}},
        {"manipnet_cup1_single_joint_yxz.bvh", 1, 1, 6, 4000, "0.008333334", {}},
    };
    return entries;
}

std::vector<std::string> messages(const Clip& clip) {
    std::vector<std::string> out;
    for (const Warning& w : clip.warnings)
        out.push_back(w.message);
    return out;
}

int nodeNamed(const Clip& clip, const std::string& name) {
    for (std::size_t i = 0; i < clip.nodes.size(); ++i)
        if (clip.nodes[i].name == name)
            return static_cast<int>(i);
    return -1;
}

// World positions of frame `f`.
std::vector<glm::dvec3> pose(const Clip& clip, std::size_t f) {
    Skeleton skeleton = compileSkeleton(clip).value();
    std::vector<glm::dvec3> positions(skeleton.size());
    std::vector<glm::dmat3> rotations(skeleton.size());
    ForwardKinematicsJob job{&skeleton, {clip.frame(f), clip.channelCount()}, positions, rotations};
    REQUIRE(job.run().ok());
    return positions;
}

} // namespace

TEST_CASE("every shared BVH file reads with the manifest's counts and warnings", "[bvh][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    REQUIRE(manifest().size() == 20);
    for (const ManifestEntry& entry : manifest()) {
        INFO(entry.file);
        Result<Clip> clip = readBvhFile(kg::test::sharedPath(std::string("bvh/") + entry.file));
        REQUIRE(clip.ok());
        CHECK(clip->jointCount() == entry.joints);
        CHECK(clip->endSiteCount() == entry.endSites);
        CHECK(clip->channelCount() == entry.channels);
        CHECK(clip->frameCount == entry.frames);
        CHECK(clip->frames.size() == entry.frames * entry.channels);
        CHECK(clip->frameTimeText == entry.frameTime);
        CHECK(messages(*clip) == entry.warnings);
    }
}

TEST_CASE("writing then reading gives back the same clip, bit for bit", "[bvh][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    for (const ManifestEntry& entry : manifest()) {
        INFO(entry.file);
        Clip clip = readBvhFile(kg::test::sharedPath(std::string("bvh/") + entry.file)).value();
        std::string text = writeBvhText(clip);
        Result<Clip> again = readBvhText(text, "written.bvh");
        REQUIRE(again.ok());
        CHECK(sameContent(clip, *again));
        CHECK(again->positionRule == clip.positionRule);
        CHECK(writeBvhText(*again) == text);
    }
}

TEST_CASE("streaming a file and reading it from memory agree", "[bvh][shared]") {
    if (kg::test::sharedPath("bvh").empty())
        return;
    for (const ManifestEntry& entry : manifest()) {
        INFO(entry.file);
        std::string path = kg::test::sharedPath(std::string("bvh/") + entry.file);
        Clip streamed = readBvhFile(path).value();
        Clip inMemory = readBvhText(readWholeFile(path).value(), path).value();
        CHECK(sameContent(streamed, inMemory));
    }
}

TEST_CASE("CRLF and LF versions of a file read the same", "[bvh][shared]") {
    std::string path = kg::test::sharedPath("bvh/mocapbank_19j_zxy_crlf.bvh");
    if (path.empty())
        return;
    std::string crlf = readWholeFile(path).value();
    REQUIRE(crlf.find("\r\n") != std::string::npos);
    std::string lf = crlf;
    lf.erase(std::remove(lf.begin(), lf.end(), '\r'), lf.end());
    std::string cr = crlf; // bare CR endings
    cr.erase(std::remove(cr.begin(), cr.end(), '\n'), cr.end());
    Clip a = readBvhText(crlf, "crlf").value();
    CHECK(sameContent(a, readBvhText(lf, "lf").value()));
    CHECK(sameContent(a, readBvhText(cr, "cr").value()));
}

TEST_CASE("position channels follow the rule each file needs", "[bvh][shared][kinematics]") {
    std::string bandai = kg::test::sharedPath("bvh/bandai1_dance_short_allpos_sci.bvh");
    if (bandai.empty())
        return;
    SECTION("Bandai Namco: values equal the OFFSET, replace keeps bone lengths") {
        Clip clip = readBvhFile(bandai).value();
        REQUIRE(clip.positionRule == PositionRule::Replace);
        int spine = nodeNamed(clip, "Spine");
        REQUIRE(spine > 0);
        int hips = clip.nodes[static_cast<size_t>(spine)].parent;
        std::vector<glm::dvec3> p = pose(clip, 100);
        double length = glm::distance(p[static_cast<size_t>(spine)], p[static_cast<size_t>(hips)]);
        CHECK(length ==
              Approx(glm::length(clip.nodes[static_cast<size_t>(spine)].offset)).epsilon(1e-6));
        Clip forcedAdd = readBvhFile(bandai, {PositionRule::Add}).value();
        std::vector<glm::dvec3> q = pose(forcedAdd, 100);
        CHECK(glm::distance(q[static_cast<size_t>(spine)], q[static_cast<size_t>(hips)]) ==
              Approx(2 * length).epsilon(1e-3));
    }
    SECTION("MakeHuman: values near zero, add keeps bones from collapsing") {
        Clip clip =
            readBvhFile(kg::test::sharedPath("bvh/makehuman_tpose_173j_nonroot_pos.bvh")).value();
        REQUIRE(clip.positionRule == PositionRule::Add);
        Clip replaced =
            readBvhFile(kg::test::sharedPath("bvh/makehuman_tpose_173j_nonroot_pos.bvh"),
                        {PositionRule::Replace})
                .value();
        std::vector<glm::dvec3> added = pose(clip, 0);
        std::vector<glm::dvec3> collapsed = pose(replaced, 0);
        auto height = [](const std::vector<glm::dvec3>& p) {
            auto [lo, hi] =
                std::minmax_element(p.begin(), p.end(), [](auto& a, auto& b) { return a.z < b.z; });
            return hi->z - lo->z; // MakeHuman is Z-up
        };
        CHECK(height(added) > 10.0);
        CHECK(height(collapsed) < 0.5 * height(added));
    }
    SECTION("PyMO: root position channels are absolute") {
        Clip clip = readBvhFile(kg::test::sharedPath("bvh/pymo_av8walk_xyz_120fps.bvh")).value();
        std::vector<glm::dvec3> p = pose(clip, 0);
        CHECK(p[0].y == Approx(clip.frame(0)[1]));
    }
}
