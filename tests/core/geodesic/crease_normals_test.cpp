// Crease-aware shading normals against analytic answers: a box shades flat on every side, a
// capped cylinder is radial on its side and axial on its caps right up to the rim (where
// the vertex normals, the old look, lean 45 degrees), a sphere keeps its vertex normals, and
// the fandisk's creases split while its smooth patches do not.
#include "core/geodesic/crease_normals.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/load_mesh.h"
#include "core/mesh/make_shapes.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

double angle_deg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180 / M_PI;
}

TEST(CreaseNormals, ABoxShadesFlatOnEverySide) {
  const MeshGeometry g = make_mesh_geometry(make_box({.size = {2, 1, 1}, .subdivisions = 3}));
  const CreaseNormals c = crease_normals(g, 40);
  double worst = 0, old_worst = 0;
  for (size_t f = 0; f < g.corners.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      worst = std::max(worst, angle_deg(c.at(static_cast<int>(f), k), g.frames[f].n));
      old_worst = std::max(old_worst, angle_deg(g.vertex_normals[g.corners[f][k]], g.frames[f].n));
    }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(old_worst, 50);  // a box corner's vertex normal is 54.7 degrees off every side
  // A corner of the box is one vertex in three classes.
  int three = 0;
  for (size_t v = 0; v < g.positions.size(); ++v) three += c.vertex_first[v + 1] - c.vertex_first[v] == 3;
  EXPECT_EQ(three, 8);
}

TEST(CreaseNormals, ACylinderIsRadialOnItsSideAndAxialOnItsCaps) {
  const MeshGeometry g = make_mesh_geometry(make_cylinder({.radius = 1, .height = 2, .segments = 48}));
  const CreaseNormals c = crease_normals(g, 40);
  int rim_corners = 0;
  for (size_t f = 0; f < g.corners.size(); ++f) {
    const bool cap = std::abs(g.frames[f].n.z) > 0.99;
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = g.positions[g.corners[f][k]];
      const Vec3 n = c.at(static_cast<int>(f), k);
      if (cap) {
        EXPECT_NEAR(n.z, p.z > 0 ? 1.0 : -1.0, 1e-12);
      } else {
        EXPECT_NEAR(n.z, 0.0, 1e-12);
        EXPECT_NEAR(glm::dot(n, glm::normalize(Vec3(p.x, p.y, 0))), 1.0, 1e-12);  // radial
      }
      if ((p.z == 0 || p.z == 2) && std::hypot(p.x, p.y) > 0.5) {  // the rims (z from 0 to 2)
        ++rim_corners;
        EXPECT_GT(angle_deg(g.vertex_normals[g.corners[f][k]], n), 30);  // the old rounded rim
      }
    }
  }
  EXPECT_GT(rim_corners, 4 * 48);
  // All smooth at 180: the vertex normals.
  const CreaseNormals all = crease_normals(g, 180);
  EXPECT_EQ(all.class_vertex.size(), g.positions.size());
}

TEST(CreaseNormals, ASphereKeepsItsVertexNormals) {
  const MeshGeometry g = make_mesh_geometry(make_icosphere({.radius = 1, .subdivisions = 3}));
  const CreaseNormals c = crease_normals(g, 40);
  ASSERT_EQ(c.class_vertex.size(), g.positions.size());
  for (size_t f = 0; f < g.corners.size(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_LT(glm::length(c.at(static_cast<int>(f), k) - g.vertex_normals[g.corners[f][k]]), 1e-12);
}

TEST(CreaseNormals, TheFandisksCreasesSplitAndItsSmoothFacesDoNot) {
  const auto dir = test::test_meshes_dir();
  if (dir.empty() || !std::filesystem::exists(dir / "fandisk.ply"))
    GTEST_SKIP() << "fandisk.ply not found in " << test::test_meshes_location();
  const MeshGeometry g = make_mesh_geometry(load_mesh(dir / "fandisk.ply").mesh);
  const CreaseNormals c = crease_normals(g, 40);
  // Across edges bending more than 40 degrees the two faces' corners differ (all but where a
  // crease ends at the vertex, so that its fans join round the other side); at a vertex
  // with no crease they are one.
  int sharp = 0, split = 0, gentle = 0;
  for (size_t f = 0; f < g.corners.size(); ++f)
    for (int i = 0; i < 3; ++i) {
      const int h = g.neighbor[f][i];
      if (h < static_cast<int>(f)) continue;
      const int v = g.corners[f][i];
      const int kh = g.corners[h][0] == v ? 0 : g.corners[h][1] == v ? 1 : 2;
      const Vec3 a = c.at(static_cast<int>(f), i), b = c.at(h, kh);
      if (angle_deg(g.frames[f].n, g.frames[h].n) > 40) {
        ++sharp;
        split += angle_deg(a, b) > 1.0;
      } else if (c.vertex_first[v + 1] - c.vertex_first[v] == 1) {
        ++gentle;
        EXPECT_EQ(a, b);
      }
    }
  EXPECT_GT(sharp, 100);
  EXPECT_GT(split, 0.9 * sharp);
  EXPECT_GT(gentle, 1000);
  EXPECT_GT(c.class_vertex.size(), g.positions.size());
}

}  // namespace
}  // namespace geotext
