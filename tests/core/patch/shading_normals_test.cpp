// Shading normals of a text patch on analytic shapes: on a plane every surface and top
// normal is +z and every wall is vertical; on an icosphere they are radial; a text-only
// solid's bottom faces the other way; the corner normals for drawing shade the surface
// exactly like the base and put a crease between the top and the walls.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/patch/build_text.h"
#include "core/mesh/make_shapes.h"
#include "tests/core/cut/contour_fixture.h"

namespace geotext {
namespace {

using test::at_height;
using test::ContourFixture;

Vec3 patch_pos(const TextPatch& p, const MeshGeometry& g, int v) {
  return v < p.base_vertex_count ? g.positions[v] : p.vertices[v - p.base_vertex_count];
}

Vec3 face_normal(const TextPatch& p, const MeshGeometry& g, int f) {
  const auto& c = p.faces[f];
  Vec3 a = patch_pos(p, g, c[0]);
  return glm::normalize(glm::cross(patch_pos(p, g, c[1]) - a, patch_pos(p, g, c[2]) - a));
}

// Sizes line up, normals are unit, and face_is_text agrees with face_kind.
void expect_consistent(const TextPatch& p) {
  ASSERT_EQ(p.vertex_normals.size(), p.vertices.size());
  ASSERT_EQ(p.face_kind.size(), p.faces.size());
  ASSERT_EQ(p.face_is_text.size(), p.faces.size());
  for (const Vec3& n : p.vertex_normals) EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
  for (size_t f = 0; f < p.faces.size(); ++f)
    EXPECT_EQ(p.face_is_text[f] != 0, p.face_kind[f] != PatchFaceKind::Surface) << "face " << f;
}

int count_kind(const TextPatch& p, PatchFaceKind k) {
  return static_cast<int>(std::count(p.face_kind.begin(), p.face_kind.end(), k));
}

struct PlaneText {
  Mesh mesh = make_plane({.size_x = 10, .size_y = 10, .res_x = 12, .res_y = 12});
  ContourFixture fx{mesh};
  PlaneText() {
    fx.polygon(at_height(test::b_outer(), 0.0), +1);
    fx.polygon(at_height(test::b_hole_low(), 0.0), -1);
  }
};

TEST(ShadingNormals, PlaneSurfaceAndTopAreUpAndWallsAreVertical) {
  PlaneText t;
  for (double d : {0.0, 0.3, -0.3}) {
    BuildOptions opt;
    opt.offset = d;
    BuildReport rep;
    TextPatch p = build_text(t.mesh, t.fx.geom, t.fx.all(), opt, &rep);
    SCOPED_TRACE("d = " + std::to_string(d));
    expect_consistent(p);
    for (const Vec3& n : p.vertex_normals) EXPECT_NEAR(glm::distance(n, Vec3(0, 0, 1)), 0.0, 1e-12);
    EXPECT_GT(count_kind(p, PatchFaceKind::Surface), 0);
    EXPECT_GT(count_kind(p, PatchFaceKind::Top), 0);
    EXPECT_EQ(count_kind(p, PatchFaceKind::Wall), d == 0 ? 0 : rep.wall_faces);
    EXPECT_EQ(count_kind(p, PatchFaceKind::Bottom), 0);
    for (size_t f = 0; f < p.faces.size(); ++f) {
      Vec3 n = face_normal(p, t.fx.geom, static_cast<int>(f));
      if (p.face_kind[f] == PatchFaceKind::Wall)
        EXPECT_NEAR(n.z, 0.0, 1e-9) << "wall face " << f;
      else
        EXPECT_NEAR(n.z, 1.0, 1e-9) << "face " << f;
    }
  }
}

TEST(ShadingNormals, PlaneCornerNormalsShadeLikeTheBaseWithACreaseAtTheWalls) {
  PlaneText t;
  BuildOptions opt;
  opt.offset = 0.3;
  TextPatch p = build_text(t.mesh, t.fx.geom, t.fx.all(), opt);
  std::vector<Vec3> c = patch_corner_normals(p, t.fx.geom.positions, t.fx.geom.vertex_normals);
  ASSERT_EQ(c.size(), 3 * p.faces.size());
  int walls = 0;
  for (size_t f = 0; f < p.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Vec3& n = c[3 * f + k];
      int v = p.faces[f][k];
      if (p.face_kind[f] == PatchFaceKind::Wall) {
        EXPECT_NEAR(glm::distance(n, face_normal(p, t.fx.geom, static_cast<int>(f))), 0.0, 1e-12);
        EXPECT_NEAR(n.z, 0.0, 1e-9);  // the crease: 90 degrees from the top at the same vertex
        ++walls;
      } else if (v < p.base_vertex_count) {
        EXPECT_EQ(n, t.fx.geom.vertex_normals[v]);  // exactly the base's normal
      } else {
        EXPECT_EQ(n, p.vertex_normals[v - p.base_vertex_count]);
      }
    }
  EXPECT_GT(walls, 0);
}

TEST(ShadingNormals, HandMadePatchFallsBackToFaceNormalsForText) {
  PlaneText t;
  TextPatch p;
  p.base_vertex_count = static_cast<int>(t.mesh.n_vertices());
  p.vertices = {{0.1, 0.1, 0.5}};
  const int nv = p.base_vertex_count;
  p.faces = {{0, 1, nv}, {0, 1, 2}};
  p.face_is_text = {1, 0};
  std::vector<Vec3> c = patch_corner_normals(p, t.fx.geom.positions, t.fx.geom.vertex_normals);
  ASSERT_EQ(c.size(), 6u);
  Vec3 fn = face_normal(p, t.fx.geom, 0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(glm::distance(c[k], fn), 0.0, 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(c[3 + k], t.fx.geom.vertex_normals[p.faces[1][k]]);
}

TEST(ShadingNormals, TextOnlyBottomPointsTheOtherWay) {
  PlaneText t;
  for (double d : {0.3, -0.3}) {
    BuildOptions opt;
    opt.offset = d;
    opt.text_only = true;
    TextPatch p = build_text(t.mesh, t.fx.geom, t.fx.all(), opt);
    SCOPED_TRACE("d = " + std::to_string(d));
    expect_consistent(p);
    EXPECT_EQ(count_kind(p, PatchFaceKind::Surface), 0);
    EXPECT_GT(count_kind(p, PatchFaceKind::Bottom), 0);
    EXPECT_EQ(count_kind(p, PatchFaceKind::Top), count_kind(p, PatchFaceKind::Bottom));
    const int nb = p.base_vertex_count;
    for (size_t f = 0; f < p.faces.size(); ++f) {
      PatchFaceKind k = p.face_kind[f];
      if (k == PatchFaceKind::Wall) continue;
      // Each vertex normal is its face's outward normal: +z on the top, -z on the bottom.
      Vec3 out = face_normal(p, t.fx.geom, static_cast<int>(f));
      EXPECT_NEAR(out.z, k == PatchFaceKind::Top ? 1.0 : -1.0, 1e-9) << "face " << f;
      for (int v : p.faces[f]) EXPECT_NEAR(glm::distance(p.vertex_normals[v - nb], out), 0.0, 1e-9);
    }
  }
}

TEST(ShadingNormals, SphereSurfaceAndTopNormalsAreRadial) {
  const double r = 5;
  Mesh sphere = make_icosphere({r, 4});
  ContourFixture fx(sphere);
  fx.polygon({{-1.6, -1.4, r}, {1.5, -1.6, r}, {1.6, 1.5, r}, {-1.5, 1.6, r}});
  for (OffsetNormals mode : {OffsetNormals::Vertex, OffsetNormals::GlyphAverage})
    for (double d : {0.0, 0.4, -0.4}) {
      BuildOptions opt;
      opt.offset = d;
      opt.normals = mode;
      TextPatch p = build_text(sphere, fx.geom, fx.all(), opt);
      SCOPED_TRACE("d = " + std::to_string(d) + (mode == OffsetNormals::Vertex ? " vertex" : " average"));
      expect_consistent(p);
      // A vertex is on the surface or on the top; used by a top face it is the top copy.
      const int nb = p.base_vertex_count;
      std::vector<uint8_t> on_top(p.vertices.size(), 0);
      for (size_t f = 0; f < p.faces.size(); ++f)
        if (p.face_kind[f] == PatchFaceKind::Top)
          for (int v : p.faces[f])
            if (v >= nb) on_top[v - nb] = 1;
      for (size_t i = 0; i < p.vertices.size(); ++i) {
        Vec3 radial = glm::normalize(p.vertices[i]);
        double cosine = glm::dot(p.vertex_normals[i], radial);
        // Vertex offsets move along the normals (still radial); a glyph-average top is the
        // surface translated along one direction, whose normals are those at the source
        // point, a few degrees from the translated point's radial direction.
        double tol = (on_top[i] && d != 0 && mode == OffsetNormals::GlyphAverage) ? 2e-3 : 1e-4;
        EXPECT_GT(cosine, 1 - tol) << "vertex " << i;
      }
      // Vertex offsets make walls along the radius; glyph-average walls follow one direction.
      for (size_t f = 0; f < p.faces.size() && mode == OffsetNormals::Vertex; ++f)
        if (p.face_kind[f] == PatchFaceKind::Wall) {
          const auto& c = p.faces[f];
          Vec3 mid = (patch_pos(p, fx.geom, c[0]) + patch_pos(p, fx.geom, c[1]) + patch_pos(p, fx.geom, c[2])) / 3.0;
          EXPECT_LT(std::abs(glm::dot(face_normal(p, fx.geom, static_cast<int>(f)), glm::normalize(mid))), 0.1)
              << "wall face " << f;
        }
    }
}

}  // namespace
}  // namespace geotext
