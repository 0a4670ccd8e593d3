#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.h"

namespace geotext {
namespace {

namespace fs = std::filesystem;
using test::run_geotext;

class MakeMeshCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("make_mesh_cli"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) { return "'" + (dir_ / name).string() + "'"; }
  nlohmann::json info(const std::string& name) {
    auto r = run_geotext("info --json " + path(name));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  }
  fs::path dir_;
};

TEST_F(MakeMeshCli, EveryShapeInEveryFormat) {
  struct Case { std::string args, file; bool closed; int genus_or_loops; };
  const std::vector<Case> cases = {
      {"plane --size 2,3 --res 4,6 --jitter 0.2", "plane.obj", false, 1},
      {"cylinder --segments 10 --rings 3", "cyl.ply", true, 0},
      {"cylinder --open --cap-rings 2", "open.off", false, 2},
      {"sphere --subdivisions 2 --radius 2", "ico.glb", true, 0},
      {"uvsphere --segments 12 --rings 6", "uv.gltf", true, 0},
      {"cone --segments 8 --height 2", "cone.stl", true, 0},
      {"cone --open", "open_cone.ply", false, 1},
      {"torus --major 2 --minor 0.5", "torus.obj", true, 1},
      {"box --size 1,2,3 --subdivisions 2 --subdivide 1", "box.ply", true, 0},
      {"sphere --noise 0.05,3 --noise-seed 4", "noisy.ply", true, 0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    auto r = run_geotext("make-mesh " + c.args + " --out " + path(c.file));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("wrote"), std::string::npos);
    auto j = info(c.file);
    EXPECT_EQ(j["closed"], c.closed);
    EXPECT_EQ(j["dropped_faces"], 0);
    EXPECT_EQ(j["flipped_faces"], 0);
    if (c.closed) {
      EXPECT_EQ(j["genus"], c.genus_or_loops);
      EXPECT_GT(j["volume"].get<double>(), 0);  // outward
    } else {
      EXPECT_EQ(j["boundary_loops"], c.genus_or_loops);
    }
  }
  auto box = info("box.ply");
  EXPECT_NEAR(box["volume"].get<double>(), 6.0, 1e-12);
  EXPECT_EQ(box["faces"], 6 * 2 * 2 * 2 * 4);
  auto plane = info("plane.obj");
  EXPECT_NEAR(plane["area"].get<double>(), 6.0, 1e-12);
  EXPECT_EQ(plane["faces"], 48);
}

TEST_F(MakeMeshCli, AsciiFlagAndDeterminism) {
  ASSERT_EQ(run_geotext("make-mesh plane --jitter 0.3 --ascii --out " + path("a.ply")).exit_code, 0);
  ASSERT_EQ(run_geotext("make-mesh plane --jitter 0.3 --ascii --out " + path("b.ply")).exit_code, 0);
  auto read = [&](const char* n) {
    std::ifstream in(dir_ / n);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_NE(read("a.ply").find("format ascii"), std::string::npos);
  EXPECT_EQ(read("a.ply"), read("b.ply"));
}

TEST_F(MakeMeshCli, BadInputExitsOneWithAClearMessage) {
  struct Case { std::string args, message; };
  const std::vector<Case> cases = {
      {"make-mesh --out " + path("x.obj"), "missing SHAPE"},
      {"make-mesh teapot --out " + path("x.obj"), "unknown shape 'teapot'"},
      {"make-mesh plane", "missing required option --out"},
      {"make-mesh cylinder --segments 2 --out " + path("x.obj"), "at least 3 segments"},
      {"make-mesh sphere --height 2 --out " + path("x.obj"), "unknown option --height"},
      {"make-mesh plane --size 1,2,3 --out " + path("x.obj"), "--size"},
      {"make-mesh plane --res 2.5 --out " + path("x.obj"), "whole numbers"},
      {"make-mesh box --out " + path("x.xyz"), "unknown mesh format"},
      {"make-mesh box --out '" + (dir_ / "no" / "x.obj").string() + "'", "does not exist"},
      {"make-mesh torus --minor 2 --out " + path("x.obj"), "minor radius"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    auto r = run_geotext(c.args);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    // The verb is named once: "geotext make-mesh: ...", not "geotext make-mesh: make-mesh: ...".
    EXPECT_EQ(r.err.rfind("geotext make-mesh: ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find("make-mesh: make-mesh:"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "x.obj"));
  auto help = run_geotext("make-mesh --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--noise AMP[,FREQ]"), std::string::npos);
}

}  // namespace
}  // namespace geotext
