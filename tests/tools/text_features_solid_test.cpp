// Multi-line text and variable-font instances embossed on the bundled bunny, every output
// judged by geotext_check_solid (CGAL's exact predicates alone), and rebuilt from the
// project file `--save-project` wrote.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/mesh/load_mesh.h"
#include "core/mesh/mesh_info.h"
#include "tests/support/test_support.h"
#include "tests/tools/judge_solid.h"

namespace geotext {
namespace {

namespace fs = std::filesystem;

class TextFeaturesSolid : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("text_features"); }
  void TearDown() override { fs::remove_all(dir_); }

  std::string q(const std::string& name) const { return "'" + (dir_ / name).string() + "'"; }
  static std::string bunny() { return "'" + std::string(GEOTEXT_SOURCE_DIR) + "/assets/bunny.ply'"; }

  nlohmann::json judge(const std::string& name) {
    return test::judge_solid(dir_ / name, dir_ / (name + ".judge"));
  }
  std::string read(const std::string& name) const {
    std::ifstream in(dir_ / name, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  nlohmann::json read_json(const std::string& name) const { return nlohmann::json::parse(read(name)); }

  fs::path dir_;
};

constexpr const char* kCurve = " --curve '-2,3,3.2;0,3.5,3.4;2,3,3.0'";

TEST_F(TextFeaturesSolid, TwoLinesEmbossAsAValidSolidAndRebuildFromTheProject) {
  for (const char* mapping : {"static", "dynamic"}) {
    SCOPED_TRACE(mapping);
    const auto r = test::run_geotext("emboss --mesh " + bunny() + " --text \"$(printf 'Geo\\nText')\"" + kCurve +
                                     " --size 0.8 --line-spacing 1.1 --align center --offset 0.06 --mapping " +
                                     mapping + " --out " + q("two.off") + " --outlines " + q("o.json") +
                                     " --save-project " + q("p.json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = judge("two.off");
    EXPECT_EQ(j.value("valid", false), true) << j.dump();
    const nlohmann::json outlines = read_json("o.json");
    int second_line = 0;
    for (const auto& g : outlines["items"][0]["glyphs"]) second_line += g["line"].get<int>() == 1;
    EXPECT_EQ(second_line, 4);  // "Text"
    const nlohmann::json project = read_json("p.json");
    EXPECT_EQ(project["items"][0]["text"], "Geo\nText");
    EXPECT_EQ(project["items"][0]["line_spacing"], 1.1);
    const auto b = test::run_geotext("build " + q("p.json") + " --out " + q("rebuilt.off"));
    ASSERT_EQ(b.exit_code, 0) << b.err;
    EXPECT_EQ(read("rebuilt.off"), read("two.off"));
  }
}

TEST_F(TextFeaturesSolid, VariableFontWeightsGiveDifferentValidSolids) {
  const auto probe = test::run_geotext("outline --text H --font Inter --variation wght=700 --json");
  if (probe.exit_code != 0) GTEST_SKIP() << "the variable font Inter is not installed: " << probe.err;
  double volume[2] = {0, 0};
  const char* weights[2] = {"300", "850"};
  for (int k = 0; k < 2; ++k) {
    const std::string name = std::string("w") + weights[k] + ".off";
    const auto r = test::run_geotext("emboss --mesh " + bunny() + " --text GeoText --font Inter --variation wght=" +
                                     weights[k] + kCurve + " --size 0.8 --offset 0.06 --text-only --out " + q(name) +
                                     " --report " + q("r.json") + " --save-project " + q("p.json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = judge(name);
    EXPECT_EQ(j.value("valid", false), true) << weights[k] << ": " << j.dump();
    LoadedMesh back = load_mesh(dir_ / name);
    const MeshInfo info = compute_mesh_info(back.mesh, &back.report);
    ASSERT_TRUE(info.volume.has_value());
    volume[k] = *info.volume;
    EXPECT_EQ(read_json("p.json")["items"][0]["variations"]["wght"], std::stod(weights[k]));
  }
  // Heavier strokes: more than half as much volume again at the same size and depth.
  EXPECT_GT(volume[1], 1.5 * volume[0]) << volume[0] << " vs " << volume[1];
  const auto bad = test::run_geotext("emboss --mesh " + bunny() + " --text GeoText --font Inter --variation wdth=80" +
                                     kCurve + " --size 0.8 --out " + q("bad.off"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("font 'Inter' has no axis 'wdth'; its axes: wght 100..900"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad.off"));
}

}  // namespace
}  // namespace geotext
