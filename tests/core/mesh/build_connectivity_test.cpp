// Bulk connectivity against OpenMesh's own add_face, halfedge by halfedge, on closed and
// bordered shapes in shuffled face orders; and the configurations it must leave to add_face.
#include "core/mesh/build_connectivity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/mesh/make_shapes.h"
#include "tests/support/mesh_triangles.h"

namespace geotext {
namespace {

using Tris = std::vector<std::array<int, 3>>;

using test::triangles_of;

Mesh with_vertices(int n) {
  Mesh m;
  for (int i = 0; i < n; ++i) m.add_vertex(Mesh::Point(i, i * i % 7, i % 3));
  return m;
}

Mesh by_add_face(int nv, const Tris& tris) {
  Mesh m = with_vertices(nv);
  for (const auto& t : tris) {
    auto f = m.add_face(Mesh::VertexHandle(t[0]), Mesh::VertexHandle(t[1]), Mesh::VertexHandle(t[2]));
    EXPECT_TRUE(f.is_valid());
  }
  return m;
}

// Everything add_face decides, compared; interior vertices only need a valid outgoing halfedge.
void expect_same_as_add_face(int nv, const Tris& tris) {
  const Mesh want = by_add_face(nv, tris);
  Mesh got = with_vertices(nv);
  ASSERT_TRUE(build_connectivity(got, tris));
  ASSERT_EQ(got.n_edges(), want.n_edges());
  ASSERT_EQ(got.n_faces(), want.n_faces());
  for (auto h : want.halfedges()) {
    const OpenMesh::HalfedgeHandle g(h.idx());
    ASSERT_EQ(got.to_vertex_handle(g), want.to_vertex_handle(h)) << "halfedge " << h.idx();
    ASSERT_EQ(got.face_handle(g), want.face_handle(h)) << "halfedge " << h.idx();
    ASSERT_EQ(got.next_halfedge_handle(g), want.next_halfedge_handle(h)) << "halfedge " << h.idx();
    ASSERT_EQ(got.prev_halfedge_handle(g), want.prev_halfedge_handle(h)) << "halfedge " << h.idx();
  }
  for (auto f : want.faces()) {
    ASSERT_EQ(got.halfedge_handle(OpenMesh::FaceHandle(f.idx())), want.halfedge_handle(f));
    const auto& t = tris[f.idx()];  // the face's halfedge runs from its last corner
    ASSERT_EQ(face_corners(got, OpenMesh::FaceHandle(f.idx())), (std::array<int, 3>{t[2], t[0], t[1]}));
  }
  for (auto v : want.vertices()) {
    const OpenMesh::VertexHandle u(v.idx());
    ASSERT_EQ(got.is_boundary(u), want.is_boundary(v)) << "vertex " << v.idx();
    ASSERT_EQ(got.is_isolated(u), want.is_isolated(v)) << "vertex " << v.idx();
    if (want.is_boundary(v)) {
      ASSERT_EQ(got.halfedge_handle(u), want.halfedge_handle(v)) << "vertex " << v.idx();
    } else if (!want.is_isolated(v)) {
      ASSERT_EQ(got.from_vertex_handle(got.halfedge_handle(u)), u) << "vertex " << v.idx();
      ASSERT_EQ(got.valence(u), want.valence(v)) << "vertex " << v.idx();
    }
  }
}

void shuffle(Tris& tris, uint32_t seed) {
  std::mt19937 rng(seed);
  std::shuffle(tris.begin(), tris.end(), rng);
  for (auto& t : tris) std::rotate(t.begin(), t.begin() + rng() % 3, t.end());
}

TEST(BuildConnectivity, ClosedShapesAsAddFaceBuildsThem) {
  for (const Mesh& m : {make_icosphere({.radius = 1, .subdivisions = 3}), make_torus({}),
                        make_box({.size = {1, 2, 3}, .subdivisions = 3})}) {
    Tris tris = triangles_of(m);
    expect_same_as_add_face(static_cast<int>(m.n_vertices()), tris);
    shuffle(tris, 5);
    expect_same_as_add_face(static_cast<int>(m.n_vertices()), tris);
  }
}

TEST(BuildConnectivity, BordersAsAddFaceLinksThem) {
  for (const Mesh& m : {make_plane({.size_x = 2, .size_y = 1, .res_x = 7, .res_y = 4}),
                        make_cylinder({.capped = false}), make_cone({.capped = false})}) {
    Tris tris = triangles_of(m);
    expect_same_as_add_face(static_cast<int>(m.n_vertices()), tris);
    for (uint32_t seed : {1u, 2u, 3u}) {
      shuffle(tris, seed);
      expect_same_as_add_face(static_cast<int>(m.n_vertices()), tris);
    }
  }
}

TEST(BuildConnectivity, AVertexUsedByNoFaceStaysIsolated) {
  expect_same_as_add_face(5, Tris{{0, 1, 2}, {0, 2, 3}});  // vertex 4: no face
}

// What only add_face may decide: it leaves the mesh untouched.
TEST(BuildConnectivity, LeavesNonManifoldInputsToAddFace) {
  const std::vector<Tris> cases = {
      // Two tetrahedra touching at vertex 0: two closed fans there.
      {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}},
      // A bow tie: two triangles sharing only vertex 0 (two open fans).
      {{0, 1, 2}, {0, 3, 4}},
      // Edge 0-1 with three faces.
      {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}},
      // Neighbours running edge 0-1 the same way.
      {{0, 1, 2}, {0, 1, 3}},
  };
  for (const Tris& tris : cases) {
    Mesh m = with_vertices(7);
    EXPECT_FALSE(build_connectivity(m, tris));
    EXPECT_EQ(m.n_edges(), 0u);
    EXPECT_EQ(m.n_faces(), 0u);
  }
}

}  // namespace
}  // namespace geotext
