#include "core/export/save_mesh.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>

#include "core/base/errors.h"
#include "core/mesh/load_mesh.h"
#include "core/mesh/make_shapes.h"
#include "core/mesh/mesh_info.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

namespace fs = std::filesystem;

class SaveMesh : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("save_mesh"); }
  void TearDown() override {
    ::chmod(dir_.c_str(), 0755);
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

std::vector<Vec3> sorted_points(const Mesh& m, bool as_float) {
  std::vector<Vec3> p;
  for (auto v : m.vertices()) {
    Vec3 q = to_glm(m.point(v));
    if (as_float) q = Vec3(glm::vec3(q));
    p.push_back(q);
  }
  std::sort(p.begin(), p.end(), [](const Vec3& a, const Vec3& b) {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  });
  return p;
}

// A face's corners rotated to start at the smallest index: same cycle, same orientation.
std::array<int, 3> canonical(std::array<int, 3> c) {
  std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
  return c;
}

struct Case {
  const char* file;
  bool binary;
  bool exact;         // stores doubles: positions and vertex order come back unchanged
};

TEST_F(SaveMesh, RoundTripThroughEveryFormat) {
  const std::vector<std::pair<std::string, Mesh>> shapes = {
      {"box", make_box({.size = {1, 2, 3}, .subdivisions = 2})},
      {"torus", make_torus({.major_segments = 16, .minor_segments = 8})},
      {"plane", make_plane({.res_x = 5, .res_y = 3, .jitter = 0.3, .seed = 4})},
      {"noisy", [] {
         Mesh m = make_icosphere({.subdivisions = 2});
         displace_noise(m, {.amplitude = 0.05});
         return m;
       }()}};
  const Case cases[] = {{"m.obj", true, true},   {"m.ply", true, true},   {"ma.ply", false, true},
                        {"m.off", true, true},   {"m.stl", true, false},  {"ma.stl", false, false},
                        {"m.gltf", true, false}, {"m.glb", true, false}};
  for (const auto& [name, mesh] : shapes)
    for (const Case& c : cases) {
      SCOPED_TRACE(name + " " + c.file);
      fs::path p = dir_ / c.file;
      save_mesh(p, mesh, {.binary = c.binary});
      LoadedMesh back = load_mesh(p);
      ASSERT_EQ(back.mesh.n_vertices(), mesh.n_vertices());
      ASSERT_EQ(back.mesh.n_faces(), mesh.n_faces());
      EXPECT_EQ(back.report.dropped_faces, 0);
      EXPECT_EQ(back.report.flipped_faces, 0);
      const bool ascii_stl = std::string(c.file) == "ma.stl";
      if (c.exact) {
        for (auto v : mesh.vertices()) ASSERT_EQ(back.mesh.point(v), mesh.point(v));
        for (auto f : mesh.faces())
          ASSERT_EQ(canonical(face_corners(back.mesh, f)), canonical(face_corners(mesh, f)));
      } else {
        // STL repeats vertices per facet and glTF stores floats: compare the point sets.
        EXPECT_EQ(sorted_points(back.mesh, !ascii_stl), sorted_points(mesh, !ascii_stl));
      }
      MeshInfo a = compute_mesh_info(mesh), b = compute_mesh_info(back.mesh);
      EXPECT_NEAR(a.area, b.area, 1e-5 * a.area);
      EXPECT_EQ(a.closed, b.closed);
      EXPECT_EQ(a.boundary_loops, b.boundary_loops);
    }
}

TEST_F(SaveMesh, TextFacesBecomeTheirOwnGroupPrimitiveOrProperty) {
  Mesh m = make_box({.subdivisions = 2});
  std::vector<bool> text(m.n_faces(), false);
  for (size_t f = 0; f < 8; ++f) text[f] = true;
  for (const char* file : {"t.obj", "t.gltf", "t.glb", "t.ply"}) {
    SCOPED_TRACE(file);
    save_mesh(dir_ / file, m, {.text_faces = text});
    LoadedMesh back = load_mesh(dir_ / file);
    EXPECT_EQ(back.mesh.n_faces(), m.n_faces());
    EXPECT_EQ(back.mesh.n_vertices(), m.n_vertices());
    EXPECT_EQ(back.report.welded_vertices, 0);  // both primitives share one vertex array
    EXPECT_TRUE(compute_mesh_info(back.mesh).closed);
  }
  std::stringstream obj;
  obj << std::ifstream(dir_ / "t.obj").rdbuf();
  EXPECT_NE(obj.str().find("usemtl geotext_text"), std::string::npos);
  EXPECT_NE(obj.str().find("mtllib t.mtl"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "t.mtl"));
  std::stringstream gltf;
  gltf << std::ifstream(dir_ / "t.gltf").rdbuf();
  EXPECT_NE(gltf.str().find("\"text\""), std::string::npos);
  EXPECT_THROW(save_mesh(dir_ / "bad.glb", m, {.text_faces = {true}}), IoError);
}

TEST_F(SaveMesh, UnwritablePathIsAnIoErrorAndLeavesNoFile) {
  Mesh m = make_plane({});
  EXPECT_THROW(save_mesh(dir_ / "missing" / "m.obj", m), IoError);
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
  EXPECT_THROW(save_mesh(dir_ / "m.xyz", m), IoError);
  EXPECT_FALSE(fs::exists(dir_ / "m.xyz"));
  fs::create_directories(dir_ / "d.ply");
  EXPECT_THROW(save_mesh(dir_ / "d.ply", m), IoError);
  if (::geteuid() != 0) {  // root writes anywhere
    fs::create_directories(dir_ / "ro");
    ::chmod((dir_ / "ro").c_str(), 0555);
    for (const char* file : {"m.obj", "m.ply", "m.stl", "m.off", "m.gltf", "m.glb"}) {
      try {
        save_mesh(dir_ / "ro" / file, m);
        ADD_FAILURE() << file << " was written into a read-only folder";
      } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
      }
    }
    EXPECT_TRUE(fs::is_empty(dir_ / "ro"));
    ::chmod((dir_ / "ro").c_str(), 0755);
  }
  // A save over an existing file replaces it whole and leaves no temporary beside it.
  save_mesh(dir_ / "x.obj", make_box({}));
  save_mesh(dir_ / "x.obj", m);
  EXPECT_EQ(load_mesh(dir_ / "x.obj").mesh.n_faces(), m.n_faces());
  int entries = 0;
  for (auto& e : fs::directory_iterator(dir_)) entries += e.path().filename().string()[0] == '.';
  EXPECT_EQ(entries, 0);
}

// Every prefix and many corrupted copies of a valid file of each format either load or
// throw IoError: never a crash, a hang or another exception (run under ASan/UBSan in CI).
TEST_F(SaveMesh, TruncatedAndCorruptedFilesNeverCrash) {
  Mesh m = make_cylinder({.segments = 5, .rings = 1});
  std::mt19937 rng(7);
  for (const Case& c : {Case{"f.obj", true, true}, Case{"f.ply", true, true}, Case{"fa.ply", false, true},
                        Case{"f.off", true, true}, Case{"f.stl", true, false}, Case{"fa.stl", false, false},
                        Case{"f.gltf", true, false}, Case{"f.glb", true, false}}) {
    SCOPED_TRACE(c.file);
    save_mesh(dir_ / c.file, m, {.binary = c.binary});
    std::stringstream ss;
    ss << std::ifstream(dir_ / c.file, std::ios::binary).rdbuf();
    const std::string good = ss.str();
    const fs::path p = dir_ / (std::string("x") + c.file);
    auto try_load = [&](const std::string& bytes) {
      std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
      try {
        load_mesh(p);
      } catch (const IoError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << "non-IoError: " << e.what();
      }
    };
    const size_t step = std::max<size_t>(1, good.size() / 100);
    for (size_t cut = 0; cut < good.size(); cut += step) try_load(good.substr(0, cut));
    for (int trial = 0; trial < 100; ++trial) {
      std::string bad = good;
      for (int k = 0; k < 1 + trial % 4; ++k) bad[rng() % bad.size()] = static_cast<char>(rng());
      try_load(bad);
    }
  }
}

// Khronos glTF-Validator through node, when installed (scripts/test.sh installs it; skipped
// otherwise): no errors and no warnings.
TEST_F(SaveMesh, GltfWithTextPrimitivePassesKhronosValidator) {
  if (test::gltf_validator_module().empty())
    GTEST_SKIP() << "glTF-Validator not available (set GEOTEXT_GLTF_VALIDATOR or "
                    "GEOTEXT_TOOLS_DIR; see tests/tools/validate_gltf.js)";
  Mesh m = make_torus({.major_segments = 24, .minor_segments = 12});
  std::vector<bool> text(m.n_faces(), false);
  for (size_t f = 0; f < m.n_faces(); f += 3) text[f] = true;
  for (const char* file : {"v.glb", "v.gltf", "plain.glb"}) {
    SCOPED_TRACE(file);
    fs::path p = dir_ / file;
    save_mesh(p, m, {.text_faces = std::string(file) == "plain.glb" ? std::vector<bool>{} : text});
    const test::CommandResult v = test::run_gltf_validator(p, /*no_warnings=*/true);
    EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
  }
}

}  // namespace
}  // namespace geotext
