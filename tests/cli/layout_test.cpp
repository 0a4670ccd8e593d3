// `geotext layout`: the real binary on a generated plane; the outlines and report files,
// and errors that leave no file behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/export/save_mesh.h"
#include "core/mesh/make_shapes.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

struct Fixture {
  std::filesystem::path dir, mesh;
  explicit Fixture(const std::string& tag) : dir(test::make_temp_dir(tag)), mesh(dir / "plane.ply") {
    save_mesh(mesh, make_plane({.size_x = 20, .size_y = 6, .res_x = 40, .res_y = 12, .jitter = 0.2, .seed = 4}));
  }
};

// A logo is one glyph, --size high: on the plane its outline spans y = -1 (the curve, where
// the ring's lowest point stands: an arc's extreme, not a control point) to y = 1 (the
// star's tip, a vertex, so mapped exactly).
TEST(LayoutCli, LogoIsOneGlyphSizeHigh) {
  const Fixture fx("layout_logo");
  const auto out = fx.dir / "out.json";
  const std::string logo = std::string(GEOTEXT_SOURCE_DIR) + "/assets/logo.svg";
  const auto r = test::run_geotext("layout --mesh " + fx.mesh.string() + " --svg " + logo +
                                   " --curve \"-8,-1,0;8,-1,0\" --size 2 --samples 16 --outlines " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = read_json(out);
  EXPECT_EQ(j["svg"], logo);
  ASSERT_EQ(j["glyphs"].size(), 1u);
  ASSERT_EQ(j["glyphs"][0]["contours"].size(), 3u);  // the star and the ring's two circles
  double lo = 1e9, hi = -1e9;
  for (const auto& c : j["glyphs"][0]["contours"])
    for (const auto& p : c["points"]) {
      lo = std::min(lo, p["xyz"][1].get<double>());
      hi = std::max(hi, p["xyz"][1].get<double>());
    }
  EXPECT_NEAR(lo, -1.0, 2e-3);  // 16 samples on a quarter circle of radius ~1 sag ~1e-3
  EXPECT_NEAR(hi, 1.0, 1e-6);

  const auto both = test::run_geotext("layout --mesh " + fx.mesh.string() + " --svg " + logo +
                                      " --text A --curve \"-8,-1,0;8,-1,0\" --outlines " + out.string());
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_NE(both.err.find("either --text or --svg"), std::string::npos) << both.err;
}

TEST(LayoutCli, WritesOutlinesAndReport) {
  const Fixture fx("layout_cli");
  const auto out = fx.dir / "out.json", rep = fx.dir / "r.json";
  for (const char* mapping : {"static", "dynamic"}) {
    const auto r = test::run_geotext("layout --mesh " + fx.mesh.string() +
                                     " --text GeoText --curve \"-8,-1,0;8,-1,0\" --size 1.5 --start 0.5 --mapping " +
                                     mapping + " --outlines " + out.string() + " --report " + rep.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = read_json(out);
    EXPECT_EQ(j["mapping"], mapping);
    EXPECT_NEAR(j["scale"].get<double>(), 1.5, 1e-12);
    ASSERT_EQ(j["glyphs"].size(), 7u);
    EXPECT_EQ(j["glyphs"][0]["text"], "G");
    for (const auto& g : j["glyphs"]) {
      EXPECT_EQ(g["shift"].get<double>(), 0.0);
      EXPECT_EQ(g["box"].size(), 4u);
      EXPECT_NEAR(g["frame"]["T"][0].get<double>(), 1.0, 1e-12);
      EXPECT_NEAR(g["frame"]["N"][1].get<double>(), 1.0, 1e-12);
      ASSERT_FALSE(g["contours"].empty());
      for (const auto& c : g["contours"]) {
        EXPECT_TRUE(c["winding"] == 1 || c["winding"] == -1);
        ASSERT_GE(c["points"].size(), 3u);
        for (const auto& p : c["points"]) {
          EXPECT_NEAR(p["xyz"][2].get<double>(), 0.0, 1e-12);
          EXPECT_GE(p["face"].get<int>(), 0);
          EXPECT_EQ(p["bary"].size(), 3u);
        }
      }
    }
    const auto rj = read_json(rep);
    for (const char* k : {"outline_mapping", "curve_generation", "self_intersection", "collision"})
      EXPECT_GE(rj["times_ms"][k].get<double>(), 0.0) << k;
    EXPECT_EQ(rj["counts"]["glyphs"], 7);
    EXPECT_GT(rj["counts"]["outline_points"].get<int>(), 100);
    // The entries the emboss report writes too (one writer, core/project/report.h).
    for (const char* k : {"text", "start", "shift", "self_intersection_shift", "collision_shift",
                          "hit_boundary", "self_intersecting", "colliding"})
      EXPECT_TRUE(rj["glyphs"][0].contains(k)) << k;
    ASSERT_EQ(rj["curve_points"].size(), 2u);
    for (const char* k : {"given", "xyz", "face", "bary", "distance", "resnapped", "reason"})
      EXPECT_TRUE(rj["curve_points"][0].contains(k)) << k;
    EXPECT_GE(rj["curve_points"][0]["face"].get<int>(), 0);
  }
}

TEST(LayoutCli, OverlongTextFailsAndWritesNothing) {
  const Fixture fx("layout_cli_long");
  const auto out = fx.dir / "out.json";
  auto r = test::run_geotext("layout --mesh " + fx.mesh.string() + " --text GeoText --curve \"-1,0,0;1,0,0\" --size 2" +
                             " --outlines " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  r = test::run_geotext("layout --mesh " + fx.mesh.string() + " --text GeoText --curve \"-1,0,0;1,0,0\" --size 2 --fit" +
                        " --outlines " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  r = test::run_geotext("layout --mesh " + fx.mesh.string() + " --text GeoText --curve \"-1,0,0;1,0,0\" --mapping wavy" +
                        " --outlines " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("wavy"), std::string::npos);
  r = test::run_geotext("layout --mesh " + fx.mesh.string() + " --text GeoText --curve \"-1,0,0;1,0,0\" --fit" +
                        " --outlines " + (fx.dir / "nowhere" / "out.json").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(out));
  r = test::run_geotext("layout --mesh " + fx.mesh.string() + " --text GeoText --curve \"-1,0,0;1,0,0\" --fit" +
                        " --outlines " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(read_json(out)["text_length"].get<double>(), 2.0, 1e-9);
}

}  // namespace
}  // namespace geotext
