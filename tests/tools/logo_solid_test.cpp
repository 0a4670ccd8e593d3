// `geotext emboss --svg` on the bundled bunny with the bundled logo, embossed and engraved,
// each output judged by geotext_check_solid (CGAL alone, no GeoText code): a closed, valid
// solid whatever GeoText's own checks say.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/test_support.h"
#include "tests/tools/judge_solid.h"

namespace geotext {
namespace {

namespace fs = std::filesystem;

TEST(LogoSolid, LogoOnTheBunnyIsAValidClosedSolid) {
  const fs::path dir = test::make_temp_dir("logo_solid");
  const std::string src = GEOTEXT_SOURCE_DIR;
  for (const char* offset : {"0.1", "-0.06"}) {
    SCOPED_TRACE(offset);
    const fs::path out = dir / "logo.off";
    const auto r = test::run_geotext("emboss --mesh '" + src + "/assets/bunny.ply' --svg '" + src +
                                     "/assets/logo.svg' --curve '-2,3,3.2;0,3.5,3.4;2,3,3.0'"
                                     " --size 1.3 --offset " + std::string(offset) + " --out '" +
                                     out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = test::judge_solid(out, dir / "judge.json");
    EXPECT_EQ(j.value("valid", false), true) << j.dump();
    EXPECT_EQ(j.value("closed", false), true) << j.dump();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace geotext
