// geotext_check_solid on small meshes whose answers are known by construction: unit cubes
// (outward, reversed, one triangle reversed, open, nested, interpenetrating), a zero-area
// face and two triangles that cross at a shared vertex.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/test_support.h"

namespace geotext {
namespace {

namespace fs = std::filesystem;
using Vec = std::array<double, 3>;
using Tri = std::array<int, 3>;

struct Soup {
  std::vector<Vec> v;
  std::vector<Tri> f;
};

// The cube [o, o + s]^3, every triangle counter-clockwise seen from outside.
Soup cube(Vec o = {0, 0, 0}, double s = 1) {
  Soup c;
  for (int k = 0; k < 8; ++k) {
    const int x = (k == 1 || k == 2 || k == 5 || k == 6), y = (k == 2 || k == 3 || k == 6 || k == 7);
    const int z = k >= 4;
    c.v.push_back({o[0] + s * x, o[1] + s * y, o[2] + s * z});
  }
  c.f = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
         {3, 7, 6}, {3, 6, 2}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
  return c;
}

Soup reversed(Soup s) {
  for (Tri& t : s.f) std::swap(t[1], t[2]);
  return s;
}

Soup joined(const Soup& a, const Soup& b) {
  Soup s = a;
  const int n = static_cast<int>(a.v.size());
  s.v.insert(s.v.end(), b.v.begin(), b.v.end());
  for (Tri t : b.f) s.f.push_back({t[0] + n, t[1] + n, t[2] + n});
  return s;
}

std::string off(const Soup& s) {
  std::ostringstream o;
  o.precision(17);
  o << "OFF\n" << s.v.size() << " " << s.f.size() << " 0\n";
  for (const Vec& p : s.v) o << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const Tri& t : s.f) o << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return o.str();
}

// Binary little-endian PLY with double coordinates and a per-face uchar property, the layout
// GeoText's PLY writer uses.
std::string binary_ply(const Soup& s) {
  std::ostringstream o;
  o << "ply\nformat binary_little_endian 1.0\nelement vertex " << s.v.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << s.f.size()
    << "\nproperty list uchar int vertex_indices\nproperty uchar text\nend_header\n";
  auto put = [&o](const void* p, std::size_t n) { o.write(static_cast<const char*>(p), n); };
  for (const Vec& p : s.v) put(p.data(), sizeof(double) * 3);
  for (const Tri& t : s.f) {
    const std::uint8_t three = 3, flag = 0;
    put(&three, 1);
    for (int i : t) {
      const std::int32_t idx = i;
      put(&idx, 4);
    }
    put(&flag, 1);
  }
  return o.str();
}

struct Check {
  int exit_code = -1;
  nlohmann::json j;
  std::string err;
};

class CheckSolid : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("check_solid"); }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& bytes) {
    fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  Check run(const fs::path& file, const std::string& flags = "") {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string cmd = std::string("'") + GEOTEXT_CHECK_SOLID + "' " + flags + " '" +
                            file.string() + "' >'" + out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    Check c;
    if (status != -1 && WIFEXITED(status)) c.exit_code = WEXITSTATUS(status);
    std::ifstream o(out), e(err);
    std::string line;
    if (std::getline(o, line) && !line.empty()) c.j = nlohmann::json::parse(line);
    std::stringstream es;
    es << e.rdbuf();
    c.err = es.str();
    return c;
  }
  Check run_off(const Soup& s, const std::string& flags = "") {
    return run(write("case.off", off(s)), flags);
  }
  fs::path dir_;
};

TEST_F(CheckSolid, ClosedOutwardCubeIsValid) {
  const Check c = run_off(cube());
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.j["faces"], 12);
  EXPECT_EQ(c.j["vertices"], 8);
  EXPECT_EQ(c.j["oriented_manifold"], true);
  EXPECT_EQ(c.j["closed"], true);
  EXPECT_EQ(c.j["self_intersection_pairs"], 0);
  EXPECT_EQ(c.j["outward_oriented"], true);
  EXPECT_EQ(c.j["bounds_volume"], true);
  EXPECT_EQ(c.j["valid"], true);
  EXPECT_TRUE(c.j["file"].get<std::string>().ends_with("case.off"));
}

TEST_F(CheckSolid, InsideOutCubeIsNotOutward) {
  const Check c = run_off(reversed(cube()));
  EXPECT_EQ(c.exit_code, 3);
  EXPECT_EQ(c.j["closed"], true);
  EXPECT_EQ(c.j["self_intersection_pairs"], 0);
  EXPECT_EQ(c.j["outward_oriented"], false);
  // does_bound_a_volume asks only that the components nest consistently, which one
  // reversed component does; outward_oriented is what catches it.
  EXPECT_EQ(c.j["bounds_volume"], true);
  EXPECT_EQ(c.j["valid"], false);
}

TEST_F(CheckSolid, DisjointCubesFacingOppositeWaysBoundNoVolume) {
  const Check c = run_off(joined(cube(), reversed(cube({2, 0, 0}))));
  EXPECT_EQ(c.exit_code, 3);
  EXPECT_EQ(c.j["self_intersection_pairs"], 0);
  EXPECT_EQ(c.j["bounds_volume"], false);
}

TEST_F(CheckSolid, OneReversedTriangleIsNotAnOrientedManifold) {
  Soup s = cube();
  std::swap(s.f[2][1], s.f[2][2]);
  const Check c = run_off(s);
  EXPECT_EQ(c.exit_code, 3) << c.err;
  EXPECT_EQ(c.j["oriented_manifold"], false);
  EXPECT_EQ(c.j["faces"], 12);
  EXPECT_EQ(c.j["self_intersection_pairs"], 0);  // counted on the reoriented soup
  EXPECT_TRUE(c.j["outward_oriented"].is_null());
  EXPECT_TRUE(c.j["bounds_volume"].is_null());
  EXPECT_EQ(c.j["valid"], false);
}

TEST_F(CheckSolid, OpenBoxIsNotClosed) {
  Soup s = cube();
  s.f.erase(s.f.begin() + 2, s.f.begin() + 4);  // the top, z = 1
  const Check c = run_off(s);
  EXPECT_EQ(c.exit_code, 3);
  EXPECT_EQ(c.j["oriented_manifold"], true);
  EXPECT_EQ(c.j["closed"], false);
  EXPECT_EQ(c.j["self_intersection_pairs"], 0);
  EXPECT_TRUE(c.j["outward_oriented"].is_null());
  EXPECT_EQ(c.j["valid"], false);
}

TEST_F(CheckSolid, InterpenetratingCubesSelfIntersectAcrossTheTwo) {
  const Check c = run_off(joined(cube(), cube({0.5, 0.5, 0.5})), "--pairs");
  EXPECT_EQ(c.exit_code, 3);
  EXPECT_EQ(c.j["closed"], true);
  EXPECT_GT(c.j["self_intersection_pairs"].get<int>(), 0);
  EXPECT_TRUE(c.j["bounds_volume"].is_null());  // undefined for a self-intersecting mesh
  EXPECT_EQ(c.j["valid"], false);
  ASSERT_EQ(c.j["pairs"].size(), c.j["self_intersection_pairs"].get<std::size_t>());
  for (const auto& p : c.j["pairs"]) {  // each pair: one face of each cube
    const int a = p[0], b = p[1];
    EXPECT_NE(a < 12, b < 12) << a << " " << b;
  }
}

TEST_F(CheckSolid, DisjointCubesAreValid) {
  const Check c = run_off(joined(cube(), cube({2, 0, 0})));
  EXPECT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.j["faces"], 24);
}

TEST_F(CheckSolid, NestedCubeMustFaceInwardToBoundAVolume) {
  const Soup outer = cube({0, 0, 0}, 4);
  Check c = run_off(joined(outer, cube({1, 1, 1})));  // both outward: no consistent solid
  EXPECT_EQ(c.exit_code, 3);
  EXPECT_EQ(c.j["self_intersection_pairs"], 0);
  EXPECT_EQ(c.j["outward_oriented"], true);  // CGAL tests the outer shell only
  EXPECT_EQ(c.j["bounds_volume"], false);
  c = run_off(joined(outer, reversed(cube({1, 1, 1}))));  // a hollow shell
  EXPECT_EQ(c.exit_code, 0) << c.j.dump();
  EXPECT_EQ(c.j["bounds_volume"], true);
}

// A = (0, 1, 2) lies in z = 0; C = (0, 3, 4) is in the plane x = y and its edge 3-4 pierces
// A at (1, 1, 0): C cuts A along (0,0,0)-(1,1,0) although the two share the vertex 0.
Soup folded_fan() {
  Soup s;
  s.v = {{0, 0, 0}, {3, 0, 0}, {0, 3, 0}, {1, 1, 1}, {1, 1, -1}};
  s.f = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};  // one fan round vertex 0, B = (0, 2, 3) between
  return s;
}

std::pair<int, int> sorted_pair(const nlohmann::json& p) {
  const int a = p[0], b = p[1];
  return {std::min(a, b), std::max(a, b)};
}

TEST_F(CheckSolid, FoldedFanCrossesAtASharedVertex) {
  Soup s = folded_fan();
  const Check c = run_off(s, "--pairs");
  EXPECT_EQ(c.exit_code, 3);
  EXPECT_EQ(c.j["oriented_manifold"], true);
  EXPECT_EQ(c.j["closed"], false);
  EXPECT_EQ(c.j["self_intersection_pairs"], 1);
  ASSERT_EQ(c.j["pairs"].size(), 1u);
  EXPECT_EQ(sorted_pair(c.j["pairs"][0]), std::make_pair(0, 2));

  // Unfolded (4 above A's plane on the far side of 0) the fan only meets at shared parts.
  s.v[4] = {-1, -1, 1};
  const Check flat = run_off(s);
  EXPECT_EQ(flat.j["self_intersection_pairs"], 0) << flat.j.dump();
}

TEST_F(CheckSolid, CrossingTrianglesMeetingOnlyAtAVertex) {
  // A and C of the folded fan without B between them: vertex 0 joins two separate fans (not
  // manifold); split there, the two still cross.
  Soup s = folded_fan();
  s.f.erase(s.f.begin() + 1);
  const Check c = run_off(s, "--pairs");
  EXPECT_EQ(c.exit_code, 3);
  EXPECT_EQ(c.j["oriented_manifold"], false);
  EXPECT_EQ(c.j["self_intersection_pairs"], 1);
  ASSERT_EQ(c.j["pairs"].size(), 1u);
  EXPECT_EQ(sorted_pair(c.j["pairs"][0]), std::make_pair(0, 1));
}

TEST_F(CheckSolid, ZeroAreaFaceIsReportedFirstAsItsOwnPair) {
  // The bottom edge 0-1 gets its midpoint m; the bottom uses m and a collinear (0, m, 1)
  // closes the cube: closed and oriented, one degenerate face, which CGAL reports as (f, f)
  // before the rest. The rest: the bottom triangles (0, 2, m) and (m, 2, 1) each run along
  // the front face (0, 1, 5) over 0-m and m-1, edges they do not share with it.
  Soup s = cube();
  s.v.push_back({0.5, 0, 0});
  const int m = 8;
  s.f[0] = {0, 2, m};
  s.f.push_back({m, 2, 1});
  s.f.push_back({0, m, 1});
  const Check c = run_off(s, "--pairs");
  EXPECT_EQ(c.exit_code, 3);
  EXPECT_EQ(c.j["closed"], true);
  ASSERT_EQ(c.j["self_intersection_pairs"], 3);
  EXPECT_EQ(sorted_pair(c.j["pairs"][0]), std::make_pair(13, 13));
  const std::set<std::pair<int, int>> rest = {sorted_pair(c.j["pairs"][1]),
                                              sorted_pair(c.j["pairs"][2])};
  EXPECT_EQ(rest, (std::set<std::pair<int, int>>{{0, 4}, {4, 12}}));
}

TEST_F(CheckSolid, ReadsBinaryPlyWithDoublesAndAsciiPly) {
  Check c = run(write("cube.ply", binary_ply(cube({0.25, -1, 3}, 0.5))));
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.j["faces"], 12);
  std::ostringstream ascii;
  const Soup s = reversed(cube());
  ascii << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
           "property float z\nelement face 12\nproperty list uchar int vertex_indices\n"
           "end_header\n";
  for (const Vec& p : s.v) ascii << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const Tri& t : s.f) ascii << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  c = run(write("inverted.ply", ascii.str()));
  EXPECT_EQ(c.exit_code, 3);
  EXPECT_EQ(c.j["outward_oriented"], false);
}

TEST_F(CheckSolid, UnreadableFilesExitTwoWithAMessage) {
  Check c = run(dir_ / "missing.off");
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.err.find("no such file"), std::string::npos) << c.err;
  c = run(write("garbage.off", "this is not a mesh\n"));
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_FALSE(c.err.empty());
  c = run(write("bad_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"));
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_FALSE(c.err.empty());
  c = run(write("cube.xyz", off(cube())));
  EXPECT_EQ(c.exit_code, 2);
}

TEST_F(CheckSolid, GeotextProceduralShapesAreValidSolids) {
  for (const std::string shape : {"sphere --subdivisions 2", "torus", "box --subdivide 1"}) {
    SCOPED_TRACE(shape);
    const fs::path out = dir_ / "shape.ply";
    auto r = test::run_geotext("make-mesh " + shape + " --out '" + out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Check c = run(out);
    EXPECT_EQ(c.exit_code, 0) << c.j.dump() << c.err;
  }
}

}  // namespace
}  // namespace geotext
