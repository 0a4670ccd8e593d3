// The patch topology check on hand-made patches of a closed box, each with a known answer:
// a face replaced by itself or by a fan around a new vertex is seamless and manifold; a face
// left out opens its three sides; a face added twice doubles its edges and its corners' fans;
// a triangle hanging from one corner opens its sides and gives that corner a second fan; a
// text-only tetrahedron of new vertices is closed, and with one face turned over, each of that
// face's edges runs one way twice and the other way never; checked only at some vertices,
// a defect counts only where it touches them.
#include "core/patch/check_patch.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/make_shapes.h"

namespace geotext {
namespace {

struct Box {
  Mesh mesh = make_box({{2, 2, 2}, 2});
  int nb = static_cast<int>(mesh.n_vertices());
  int face = 5;
  std::array<int, 3> corners = face_corners(mesh, OpenMesh::FaceHandle(face));
  TextPatch patch() const {
    TextPatch p;
    p.base_vertex_count = nb;
    return p;
  }
  Vec3 at(int v) const { return point(mesh, v); }
};

TEST(CheckPatchTopology, AFaceReplacedByItselfOrByAFanIsSeamlessAndManifold) {
  Box b;
  TextPatch same = b.patch();
  same.replaced_faces = {b.face};
  same.faces = {b.corners};
  PatchTopology t = check_patch_topology(b.mesh, same);
  EXPECT_TRUE(t.seamless && t.manifold);
  EXPECT_EQ(t.open_edges + t.duplicate_edges + t.non_manifold_vertices, 0);

  TextPatch fan = b.patch();
  fan.replaced_faces = {b.face};
  const auto& c = b.corners;
  fan.vertices = {(b.at(c[0]) + b.at(c[1]) + b.at(c[2])) / 3.0};
  const int m = b.nb;
  fan.faces = {{c[0], c[1], m}, {c[1], c[2], m}, {c[2], c[0], m}};
  t = check_patch_topology(b.mesh, fan);
  EXPECT_TRUE(t.seamless && t.manifold);
}

TEST(CheckPatchTopology, AMissingFaceOpensItsSides) {
  Box b;
  TextPatch hole = b.patch();
  hole.replaced_faces = {b.face};
  PatchTopology t = check_patch_topology(b.mesh, hole);
  EXPECT_EQ(t.open_edges, 3);
  EXPECT_EQ(t.duplicate_edges, 0);
  EXPECT_FALSE(t.seamless);
}

TEST(CheckPatchTopology, AFaceAddedTwiceDoublesItsEdgesAndFans) {
  Box b;
  TextPatch twice = b.patch();
  twice.faces = {b.corners};  // the base face stays, so each of its edges is used twice
  PatchTopology t = check_patch_topology(b.mesh, twice);
  EXPECT_EQ(t.duplicate_edges, 3);
  EXPECT_EQ(t.open_edges, 0);
  EXPECT_EQ(t.non_manifold_vertices, 3);
  EXPECT_FALSE(t.seamless || t.manifold);
}

TEST(CheckPatchTopology, ATriangleHangingFromACornerIsOpenAndNonManifold) {
  Box b;
  TextPatch hang = b.patch();
  const int v = b.corners[0];
  hang.vertices = {b.at(v) + Vec3(0.3, 0.1, 0.5), b.at(v) + Vec3(0.1, 0.3, 0.5)};
  hang.faces = {{v, b.nb, b.nb + 1}};
  PatchTopology t = check_patch_topology(b.mesh, hang);
  EXPECT_EQ(t.open_edges, 3);
  EXPECT_EQ(t.duplicate_edges, 0);
  EXPECT_EQ(t.non_manifold_vertices, 1);  // v: its base fan and the hanging triangle
}

TEST(CheckPatchTopology, ATetrahedronOfNewVerticesIsClosedUntilAFaceTurnsOver) {
  Box b;
  TextPatch solid = b.patch();
  solid.text_only = true;
  solid.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  const int o = b.nb;
  solid.faces = {{o, o + 2, o + 1}, {o, o + 1, o + 3}, {o + 1, o + 2, o + 3}, {o, o + 3, o + 2}};
  PatchTopology t = check_patch_topology(b.mesh, solid);
  EXPECT_TRUE(t.seamless && t.manifold);
  EXPECT_EQ(t.open_edges + t.duplicate_edges + t.non_manifold_vertices, 0);

  std::swap(solid.faces[0][1], solid.faces[0][2]);
  t = check_patch_topology(b.mesh, solid);
  EXPECT_EQ(t.duplicate_edges, 3);
  EXPECT_EQ(t.open_edges, 3);
  EXPECT_EQ(t.non_manifold_vertices, 3);  // the turned face's corners; the fourth is fine
}

TEST(CheckPatchTopology, AtSomeVerticesOnlyTheDefectsThereCount) {
  Box b;
  TextPatch twice = b.patch();
  twice.faces = {b.corners};  // three doubled edges, three doubled fans (see above)
  const PatchTopology whole = check_patch_topology(b.mesh, twice);
  IndexMap all, one, far;
  for (int v : b.corners) all.emplace(v, 0);
  one.emplace(b.corners[0], 0);
  for (int v = 0; v < b.nb; ++v)
    if (v != b.corners[0] && v != b.corners[1] && v != b.corners[2]) far.emplace(v, 0);
  const PatchTopology at_all = check_patch_topology_at(b.mesh, twice, all);
  EXPECT_EQ(at_all.duplicate_edges, whole.duplicate_edges);
  EXPECT_EQ(at_all.open_edges, whole.open_edges);
  EXPECT_EQ(at_all.non_manifold_vertices, whole.non_manifold_vertices);
  // One corner: its two edges and its own fan.
  const PatchTopology at_one = check_patch_topology_at(b.mesh, twice, one);
  EXPECT_EQ(at_one.duplicate_edges, 2);
  EXPECT_EQ(at_one.non_manifold_vertices, 1);
  EXPECT_FALSE(at_one.seamless || at_one.manifold);
  // Every other vertex: the defect is not there.
  const PatchTopology at_far = check_patch_topology_at(b.mesh, twice, far);
  EXPECT_TRUE(at_far.seamless && at_far.manifold);

  TextPatch hole = b.patch();  // a missing face opens its sides, all at its corners
  hole.replaced_faces = {b.face};
  EXPECT_EQ(check_patch_topology_at(b.mesh, hole, one).open_edges, 2);
  EXPECT_EQ(check_patch_topology_at(b.mesh, hole, far).open_edges, 0);
}

// A closed bipyramid of new vertices around a ring of k: its apexes have k faces each. Two of
// them sharing an apex give that apex two fans, whether it has few faces or many (the check
// looks at few by pairs and at many by sorting).
TextPatch bipyramids(const Box& b, int k, bool two) {
  TextPatch p = b.patch();
  p.text_only = true;
  const int o = b.nb;
  auto ring = [&](double z) {
    const int first = o + static_cast<int>(p.vertices.size());
    for (int i = 0; i < k; ++i)
      p.vertices.push_back(Vec3(std::cos(2 * M_PI * i / k), std::sin(2 * M_PI * i / k), z));
    return first;
  };
  auto apex = [&](double z) {
    p.vertices.push_back(Vec3(0, 0, z));
    return o + static_cast<int>(p.vertices.size()) - 1;
  };
  auto add = [&](int r, int top, int bottom) {
    for (int i = 0; i < k; ++i) {
      const int a = r + i, c = r + (i + 1) % k;
      p.faces.push_back({a, c, top});
      p.faces.push_back({c, a, bottom});
    }
  };
  const int r = ring(0), top = apex(1), bottom = apex(-1);
  add(r, top, bottom);
  if (two) add(ring(2), apex(3), top);  // standing on the first one's top
  p.face_is_text.assign(p.faces.size(), 1);
  return p;
}

TEST(CheckPatchTopology, AVertexOfManyFacesIsJudgedAsOneOfFew) {
  Box b;
  for (int k : {4, 24}) {
    SCOPED_TRACE(k);
    const PatchTopology one = check_patch_topology(b.mesh, bipyramids(b, k, false));
    EXPECT_TRUE(one.seamless && one.manifold);
    EXPECT_EQ(one.non_manifold_vertices, 0);
    const PatchTopology two = check_patch_topology(b.mesh, bipyramids(b, k, true));
    EXPECT_TRUE(two.seamless);
    EXPECT_EQ(two.non_manifold_vertices, 1);  // the shared apex, with 2 k faces
  }
}

}  // namespace
}  // namespace geotext
