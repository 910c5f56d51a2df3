// The bundled sample is exactly what the generator in tools/samplegen writes.

#include "testsupport.h"

#include "bvh/bvhreader.h"

TEST_CASE("the bundled sample is the generator's output, byte for byte", "[sample]") {
    const std::string out = kg::test::tempPath(".bvh");
    const std::string command = std::string("'") + KG_SAMPLEGEN_PATH + "' '" + out + "'";
    REQUIRE(std::system(command.c_str()) == 0);
    const std::string bundled =
        kg::test::slurp(std::string(KG_SOURCE_DIR) + "/resources/sample/kinetograph_sample.bvh");
    CHECK(kg::test::slurp(out) == bundled);
    std::filesystem::remove(out);
    kg::core::Clip clip = kg::core::readBvhText(bundled, "sample").value();
    CHECK(clip.jointCount() == 31);
    CHECK(clip.endSiteCount() == 7);
    CHECK(clip.frameCount == 1200);
    CHECK(clip.frameTime * 1200 == Approx(10.0));
    CHECK(clip.warnings.empty());
}
