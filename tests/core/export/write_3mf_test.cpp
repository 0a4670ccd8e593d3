// 3MF through lib3mf, read back with lib3mf: parts, names, triangles, unit, materials,
// metadata; bad parts refused with nothing written.
#include "core/export/write_3mf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/base/errors.h"
#include "core/mesh/make_shapes.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

namespace fs = std::filesystem;

class Write3mf : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("write_3mf"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Write3mf, TwoPartsComeBackWithTheirTrianglesUnitAndMaterials) {
  const Mesh box = make_box({.size = {4, 4, 1}, .subdivisions = 2});
  const Mesh ball = make_icosphere({.radius = 0.5, .subdivisions = 2});
  ModelFile file;
  file.unit = LengthUnit::Centimeter;
  file.object_name = "tag";
  file.metadata = {{"Title", "Hello"}, {"Application", "GeoText"}, {"Designer", ""}};
  file.parts.push_back({.name = "base", .mesh = &box, .colour = {200, 200, 200}, .material = "base"});
  file.parts.push_back({.name = "text", .mesh = &ball, .colour = {220, 60, 40}, .material = "text"});
  const fs::path path = dir_ / "two.3mf";
  save_3mf(path, file);

  const ReadModel m = read_3mf(path);
  EXPECT_EQ(m.unit, "centimeter");
  EXPECT_EQ(m.build_items, 1);
  EXPECT_EQ(m.components, 2);
  ASSERT_EQ(m.parts.size(), 2u);
  EXPECT_EQ(m.parts[0].name, "base");
  EXPECT_EQ(m.parts[1].name, "text");
  EXPECT_EQ(m.parts[0].triangles.size(), box.n_faces());
  EXPECT_EQ(m.parts[0].vertices.size(), box.n_vertices());
  EXPECT_EQ(m.parts[1].triangles.size(), ball.n_faces());
  // Positions in vertex order (lib3mf writes six decimals).
  for (const auto v : box.vertices()) {
    const auto p = box.point(v);
    const Vec3& q = m.parts[0].vertices[v.idx()];
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(q[k], p[k], 1e-6);
  }
  // Triangles in face order, the same corners in the same cyclic order (orientation kept).
  const auto f0 = *box.faces().begin();
  std::vector<int> corners;
  for (auto v : box.fv_range(f0)) corners.push_back(v.idx());
  const auto& t = m.parts[0].triangles[0];
  const bool rotation = (t[0] == corners[0] && t[1] == corners[1] && t[2] == corners[2]) ||
                        (t[0] == corners[1] && t[1] == corners[2] && t[2] == corners[0]) ||
                        (t[0] == corners[2] && t[1] == corners[0] && t[2] == corners[1]);
  EXPECT_TRUE(rotation) << t[0] << " " << t[1] << " " << t[2];
  EXPECT_EQ(m.materials, (std::vector<std::string>{"base", "text"}));
  auto has = [&](const std::string& k, const std::string& v) {
    return std::find(m.metadata.begin(), m.metadata.end(), std::make_pair(k, v)) != m.metadata.end();
  };
  EXPECT_TRUE(has("Title", "Hello"));
  EXPECT_TRUE(has("Application", "GeoText"));
  for (const auto& [k, v] : m.metadata) EXPECT_NE(k, "Designer") << "empty values are left out";
}

TEST_F(Write3mf, MarkedFacesTakeTheirOwnMaterial) {
  const Mesh box = make_box({.size = {1, 1, 1}, .subdivisions = 1});
  ModelPart part{.name = "base", .mesh = &box, .colour = {200, 200, 200}, .material = "base"};
  part.marked_faces.assign(box.n_faces(), false);
  part.marked_faces[3] = true;
  part.marked_colour = {220, 60, 40};
  part.marked_material = "imprinted text";
  ModelFile file;
  file.parts.push_back(part);
  save_3mf(dir_ / "marked.3mf", file);
  const ReadModel m = read_3mf(dir_ / "marked.3mf");
  EXPECT_EQ(m.unit, "millimeter");
  ASSERT_EQ(m.parts.size(), 1u);
  EXPECT_EQ(m.materials, (std::vector<std::string>{"base", "imprinted text"}));

  part.marked_faces.pop_back();  // one mark short
  file.parts = {part};
  EXPECT_THROW(three_mf_bytes(file), IoError);
}

TEST_F(Write3mf, AnEmptyPartOrFolderIsAnErrorAndLeavesNoFile) {
  const Mesh empty;
  ModelFile file;
  file.parts.push_back({.name = "text", .mesh = &empty, .colour = {0, 0, 0}, .material = "text"});
  try {
    save_3mf(dir_ / "empty.3mf", file);
    FAIL() << "an empty part was written";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("'text' has no faces"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "empty.3mf"));
  EXPECT_THROW(three_mf_bytes(ModelFile{}), IoError);
  const Mesh box = make_box({});
  file.parts = {{.name = "base", .mesh = &box, .colour = {0, 0, 0}, .material = "base"}};
  EXPECT_THROW(save_3mf(dir_ / "no" / "such" / "folder.3mf", file), IoError);
  EXPECT_THROW(read_3mf(dir_ / "missing.3mf"), IoError);
}

TEST(Write3mfPath, TheExtensionInAnyCase) {
  EXPECT_TRUE(is_3mf_path("out/tag.3mf"));
  EXPECT_TRUE(is_3mf_path("TAG.3MF"));
  EXPECT_FALSE(is_3mf_path("tag.glb"));
  EXPECT_FALSE(is_3mf_path("tag.3mf.bak"));
  EXPECT_FALSE(is_3mf_path("3mf"));
}

}  // namespace
}  // namespace geotext
