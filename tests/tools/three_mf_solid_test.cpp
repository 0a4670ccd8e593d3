// `geotext emboss --out X.3mf` on the bundled bunny, read back with lib3mf and every part
// judged by geotext_check_solid (CGAL alone): embossed and engraved, two parts (base, text)
// in millimetres, each a valid closed solid; text-only, one part; --unit in the file.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/export/write_3mf.h"
#include "tests/support/test_support.h"
#include "tests/tools/judge_solid.h"

namespace geotext {
namespace {

namespace fs = std::filesystem;

class ThreeMfSolid : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("three_mf"); }
  void TearDown() override { fs::remove_all(dir_); }

  ReadModel emboss(const std::string& name, const std::string& extra) {
    const fs::path out = dir_ / name;
    const auto r = test::run_geotext(
        "emboss --mesh '" + std::string(GEOTEXT_SOURCE_DIR) + "/assets/bunny.ply'"
        " --text GeoText --curve '-2,3,3.2;0,3.5,3.4;2,3,3.0' " + extra + " --out '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return read_3mf(out);
  }

  // The part as an OFF file (its float coordinates exactly) judged by geotext_check_solid.
  nlohmann::json judge(const ReadPart& part) {
    const fs::path off = dir_ / (part.name + ".off"), out = dir_ / "judge.json";
    {
      std::ofstream o(off);
      o.precision(9);
      o << "OFF\n" << part.vertices.size() << " " << part.triangles.size() << " 0\n";
      for (const Vec3& p : part.vertices) o << p.x << " " << p.y << " " << p.z << "\n";
      for (const auto& t : part.triangles) o << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    }
    return test::judge_solid(off, out);
  }

  fs::path dir_;
};

TEST_F(ThreeMfSolid, EmbossedBunnyHasABaseAndATextPartEachAValidSolid) {
  const ReadModel m = emboss("emboss.3mf", "--offset 0.1");
  EXPECT_EQ(m.unit, "millimeter");
  EXPECT_EQ(m.build_items, 1);
  EXPECT_EQ(m.components, 2);
  ASSERT_EQ(m.parts.size(), 2u);
  EXPECT_EQ(m.parts[0].name, "base");
  EXPECT_EQ(m.parts[1].name, "text");
  for (const ReadPart& part : m.parts) {
    const nlohmann::json j = judge(part);
    EXPECT_EQ(j.value("valid", false), true) << part.name << ": " << j.dump();
    EXPECT_EQ(j.value("faces", 0), static_cast<int>(part.triangles.size()));
  }
  bool titled = false;
  for (const auto& [k, v] : m.metadata) titled |= k == "Title" && v == "GeoText";
  EXPECT_TRUE(titled);
}

TEST_F(ThreeMfSolid, EngravedAndTextOnlyPartsAreValidSolidsInTheGivenUnit) {
  const ReadModel engraved = emboss("engrave.3mf", "--offset -0.05 --unit cm");
  EXPECT_EQ(engraved.unit, "centimeter");
  ASSERT_EQ(engraved.parts.size(), 2u);
  for (const ReadPart& part : engraved.parts)
    EXPECT_EQ(judge(part).value("valid", false), true) << part.name;
  const ReadModel solid = emboss("solid.3mf", "--offset 0.1 --text-only");
  ASSERT_EQ(solid.parts.size(), 1u);
  EXPECT_EQ(solid.parts[0].name, "text");
  EXPECT_EQ(judge(solid.parts[0]).value("valid", false), true);
}

TEST_F(ThreeMfSolid, AnUnknownUnitIsRefusedBeforeAnyWork) {
  const auto r = test::run_geotext("emboss --mesh '" + std::string(GEOTEXT_SOURCE_DIR) +
                                   "/assets/bunny.ply' --text A --curve '-2,3,3.2;0,3.5,3.4'"
                                   " --unit furlong --out '" + (dir_ / "x.3mf").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown length unit 'furlong'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.3mf"));
}

}  // namespace
}  // namespace geotext
