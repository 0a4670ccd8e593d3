// merge_patches carries the shading fields: two items' patches on a plane, merged, keep one
// normal per vertex and one kind per face, each still belonging to the same vertex / face.
#include <gtest/gtest.h>

#include "core/patch/build_text.h"
#include "core/mesh/make_shapes.h"
#include "core/patch/merge_patches.h"
#include "tests/core/cut/contour_fixture.h"

namespace geotext {
namespace {

using test::ContourFixture;

// A square of side 2 centred at (cx, 0) on the sphere's top cap (z > 0).
std::vector<Vec3> square_at(double cx, double r) {
  return {{cx - 1, -1, r}, {cx + 1, -1, r}, {cx + 1, 1, r}, {cx - 1, 1, r}};
}

TEST(MergePatches, KeepsVertexNormalsAndFaceKindsAligned) {
  const double r = 5;
  Mesh sphere = make_icosphere({r, 4});
  ContourFixture left(sphere), right(sphere);
  left.polygon(square_at(-1.6, r), +1);
  right.polygon(square_at(1.6, r), +1);
  BuildOptions opt;
  opt.offset = 0.2;
  TextPatch a = build_text(sphere, left.geom, left.all(), opt);
  TextPatch b = build_text(sphere, right.geom, right.all(), opt);
  ASSERT_FALSE(a.vertex_normals.empty());
  TextPatch m = merge_patches({&a, &b});
  ASSERT_EQ(m.vertex_normals.size(), m.vertices.size());
  ASSERT_EQ(m.face_kind.size(), m.faces.size());
  ASSERT_EQ(m.faces.size(), a.faces.size() + b.faces.size());
  const int nb = m.base_vertex_count;
  // Face by face, corner by corner: the merged vertex has the source patch's position and
  // normal, and the face its kind.
  auto check = [&](const TextPatch& src, size_t first_face) {
    for (size_t f = 0; f < src.faces.size(); ++f) {
      EXPECT_EQ(m.face_kind[first_face + f], src.face_kind[f]);
      for (int k = 0; k < 3; ++k) {
        int vs = src.faces[f][k], vm = m.faces[first_face + f][k];
        if (vs < nb) {
          EXPECT_EQ(vm, vs);
          continue;
        }
        EXPECT_EQ(m.vertices[vm - nb], src.vertices[vs - nb]);
        EXPECT_EQ(m.vertex_normals[vm - nb], src.vertex_normals[vs - nb]);
      }
    }
  };
  check(a, 0);
  check(b, a.faces.size());
}

TEST(MergePatches, DropsShadingFieldsWhenAPatchLacksThem) {
  Mesh plane = make_plane({.size_x = 10, .size_y = 10});
  ContourFixture fx(plane);
  fx.polygon({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, +1);
  TextPatch built = build_text(plane, fx.geom, fx.all(), {});
  TextPatch hand;  // made by hand, without normals or kinds, far from the built one
  hand.base_vertex_count = built.base_vertex_count;
  hand.vertices = {Vec3(4, 4, 0)};
  hand.faces = {{0, 1, built.base_vertex_count}};
  hand.face_is_text = {1};
  TextPatch m = merge_patches({&built, &hand});
  EXPECT_EQ(m.vertices.size(), built.vertices.size() + 1);
  EXPECT_TRUE(m.vertex_normals.empty());
  EXPECT_TRUE(m.face_kind.empty());
  EXPECT_EQ(m.face_is_text.size(), m.faces.size());
}

}  // namespace
}  // namespace geotext
