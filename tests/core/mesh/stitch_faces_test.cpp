// The one-pass stitch against OpenMesh's own add_face, halfedge by halfedge, filling holes cut
// into closed shapes (a vertex's star, poked faces, a vertex with two gaps, a shuffled region);
// and the configurations it must leave to add_face, with the mesh untouched.
#include "core/mesh/stitch_faces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/mesh/make_shapes.h"

namespace geotext {
namespace {

using Tris = std::vector<std::array<int, 3>>;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

// `m` with `faces` deleted (vertices kept, as the output's surgery does) and `extra` new
// vertices added after its own.
Mesh with_hole(const Mesh& m, const std::vector<int>& faces, int extra = 0) {
  Mesh out = m;
  for (int f : faces) out.delete_face(FaceHandle(f), false);
  for (int i = 0; i < extra; ++i) out.add_vertex(Mesh::Point(0.1 * i, 0.2, 0.3));
  return out;
}

// Everything add_face decides, compared; interior vertices only need a valid outgoing halfedge.
void expect_same_as_add_face(const Mesh& holed, const Tris& fill) {
  Mesh want = holed;
  for (const auto& t : fill)
    ASSERT_TRUE(want.add_face(VertexHandle(t[0]), VertexHandle(t[1]), VertexHandle(t[2])).is_valid());
  Mesh got = holed;
  ASSERT_TRUE(stitch_faces(got, fill));
  ASSERT_EQ(got.n_edges(), want.n_edges());
  ASSERT_EQ(got.n_faces(), want.n_faces());
  for (auto h : want.halfedges()) {
    const HalfedgeHandle g(h.idx());
    if (want.status(want.edge_handle(h)).deleted()) continue;  // the hole's old inner edges
    ASSERT_EQ(got.to_vertex_handle(g), want.to_vertex_handle(h)) << "halfedge " << h.idx();
    ASSERT_EQ(got.face_handle(g), want.face_handle(h)) << "halfedge " << h.idx();
    ASSERT_EQ(got.next_halfedge_handle(g), want.next_halfedge_handle(h)) << "halfedge " << h.idx();
    ASSERT_EQ(got.prev_halfedge_handle(g), want.prev_halfedge_handle(h)) << "halfedge " << h.idx();
  }
  for (auto f : want.faces()) ASSERT_EQ(got.halfedge_handle(FaceHandle(f.idx())), want.halfedge_handle(f));
  for (auto v : want.vertices()) {
    const VertexHandle u(v.idx());
    ASSERT_EQ(got.is_boundary(u), want.is_boundary(v)) << "vertex " << v.idx();
    ASSERT_EQ(got.is_isolated(u), want.is_isolated(v)) << "vertex " << v.idx();
    if (want.is_isolated(v)) continue;
    ASSERT_EQ(got.from_vertex_handle(got.halfedge_handle(u)), u) << "vertex " << v.idx();
    ASSERT_EQ(got.valence(u), want.valence(v)) << "vertex " << v.idx();
    if (want.is_boundary(v)) {
      ASSERT_TRUE(got.is_boundary(got.halfedge_handle(u))) << "vertex " << v.idx();
    }
  }
}

// Every halfedge link and handle of `m`, to tell that a refusal left it as it was.
std::vector<int> links(const Mesh& m) {
  std::vector<int> out{static_cast<int>(m.n_vertices()), static_cast<int>(m.n_edges()),
                       static_cast<int>(m.n_faces())};
  for (auto h : m.halfedges())
    for (int x : {m.to_vertex_handle(h).idx(), m.face_handle(h).idx(), m.next_halfedge_handle(h).idx(),
                  m.prev_halfedge_handle(h).idx()})
      out.push_back(x);
  for (auto v : m.vertices()) out.push_back(m.halfedge_handle(v).idx());
  for (auto f : m.faces()) out.push_back(m.halfedge_handle(f).idx());
  return out;
}

void expect_refused(const Mesh& holed, const Tris& fill) {
  Mesh m = holed;
  EXPECT_FALSE(stitch_faces(m, fill));
  EXPECT_EQ(links(m), links(holed));
}

Tris corners_of(const Mesh& m, const std::vector<int>& faces) {
  Tris t;
  for (int f : faces) t.push_back(face_corners(m, FaceHandle(f)));
  return t;
}

std::vector<int> star(const Mesh& m, int v) {
  std::vector<int> faces;
  for (auto f : m.vf_range(VertexHandle(v))) faces.push_back(f.idx());
  std::sort(faces.begin(), faces.end());
  return faces;
}

TEST(StitchFaces, AVertexStarRefilledAsAddFaceDoes) {
  const Mesh sphere = make_icosphere({.radius = 1, .subdivisions = 3});
  const std::vector<int> hole = star(sphere, 17);
  // The same faces: the emptied vertex closes its fan on itself.
  expect_same_as_add_face(with_hole(sphere, hole), corners_of(sphere, hole));
  // A fan from the ring's first vertex: the centre stays unused.
  Tris fan;
  std::vector<int> ring;
  for (auto h : sphere.voh_ccw_range(VertexHandle(17))) ring.push_back(h.to().idx());
  for (size_t i = 1; i + 1 < ring.size(); ++i) fan.push_back({ring[0], ring[i], ring[i + 1]});
  expect_same_as_add_face(with_hole(sphere, hole), fan);
}

TEST(StitchFaces, PokedFacesGetTheirNewVertices) {
  const Mesh sphere = make_icosphere({.radius = 1, .subdivisions = 2});
  const std::vector<int> hole = {3, 40, 41, 77, 150};  // 40 and 41 may share an edge
  const int nv = static_cast<int>(sphere.n_vertices());
  Tris fill;
  for (size_t i = 0; i < hole.size(); ++i) {
    const auto c = face_corners(sphere, FaceHandle(hole[i]));
    const int m = nv + static_cast<int>(i);
    for (int k = 0; k < 3; ++k) fill.push_back({c[k], c[(k + 1) % 3], m});
  }
  expect_same_as_add_face(with_hole(sphere, hole, static_cast<int>(hole.size())), fill);
}

TEST(StitchFaces, AVertexWithTwoGapsIsJoinedInOneTurn) {
  const Mesh sphere = make_icosphere({.radius = 1, .subdivisions = 2});
  // Two faces of one star that share only the centre: the centre has two gaps.
  std::vector<int> ordered;
  for (auto h : sphere.voh_ccw_range(VertexHandle(30))) ordered.push_back(sphere.face_handle(h).idx());
  ASSERT_GE(ordered.size(), 5u);
  const std::vector<int> hole = {ordered[0], ordered[2]};
  const Mesh holed = with_hole(sphere, hole);
  ASSERT_TRUE(holed.is_boundary(VertexHandle(30)));
  expect_same_as_add_face(holed, corners_of(sphere, hole));
  expect_same_as_add_face(holed, corners_of(sphere, {ordered[2], ordered[0]}));
}

// Two opposite faces of a six-face star taken out, and the two gaps at the centre filled
// crosswise: the new face on one gap's way out of the centre comes back in through the other
// gap, so the centre's faces make two cones touching there. Every side finds its partner, so
// only the turn around the centre tells.
TEST(StitchFaces, TwoGapsFilledCrosswiseAreRefused) {
  const Mesh sphere = make_icosphere({.radius = 1, .subdivisions = 2});
  int v = 0;
  while (sphere.valence(VertexHandle(v)) != 6) ++v;
  std::vector<int> star_faces, p;  // p: the ring, counter-clockwise like the faces
  for (auto h : sphere.voh_ccw_range(VertexHandle(v))) {
    star_faces.push_back(sphere.face_handle(h).idx());
    p.push_back(h.to().idx());
  }
  // Face i of the star is (v, p[i], p[i + 1]).
  const Mesh holed = with_hole(sphere, {star_faces[0], star_faces[3]});
  const Tris straight = {{v, p[0], p[1]}, {v, p[3], p[4]}};
  const Tris crosswise = {{v, p[0], p[4]}, {v, p[3], p[1]}, {p[0], p[1], p[3]}, {p[3], p[4], p[0]}};
  // The straight refill is accepted (it is the star again), the crosswise one refused.
  expect_same_as_add_face(holed, straight);
  expect_refused(holed, crosswise);
}

TEST(StitchFaces, AShuffledRegionAsAddFaceBuildsIt) {
  const Mesh sphere = make_icosphere({.radius = 1, .subdivisions = 4});
  // The faces within a cap, in a shuffled order with rotated corners.
  std::vector<int> hole;
  for (auto f : sphere.faces()) {
    const auto c = face_corners(sphere, f);
    if (point(sphere, c[0]).z > 0.6 && point(sphere, c[1]).z > 0.6 && point(sphere, c[2]).z > 0.6)
      hole.push_back(f.idx());
  }
  ASSERT_GT(hole.size(), 100u);
  Tris fill = corners_of(sphere, hole);
  std::mt19937 rng(7);
  std::shuffle(fill.begin(), fill.end(), rng);
  for (auto& t : fill) std::rotate(t.begin(), t.begin() + rng() % 3, t.end());
  expect_same_as_add_face(with_hole(sphere, hole), fill);
}

TEST(StitchFaces, LeavesWhatItCannotDecideToAddFace) {
  const Mesh sphere = make_icosphere({.radius = 1, .subdivisions = 2});
  const int nv = static_cast<int>(sphere.n_vertices());
  const auto c = face_corners(sphere, FaceHandle(5));
  const Mesh holed = with_hole(sphere, {5}, 4);
  // A side with nothing to fill: the hole is left half open.
  expect_refused(holed, {{c[0], c[1], nv}});
  // A directed side used twice; three sides on one edge (two of them run it the same way).
  expect_refused(holed, {c, c});
  expect_refused(holed, {c, {c[1], c[0], nv}, {c[0], c[1], nv + 1}});
  // New faces on both sides of the hole's edge c0-c1, whose other side is a kept face: a
  // third face on that edge.
  expect_refused(holed, {{c[0], c[1], nv}, {c[1], c[0], nv + 1}});
  // The hole refilled plus a closed tetrahedron at one of its corners: two fans there.
  const int a = c[0], x = nv, y = nv + 1, z = nv + 2;
  expect_refused(holed, {c, {a, x, y}, {a, y, z}, {a, z, x}, {x, z, y}});
  // Two closed tetrahedra of new vertices touching at one of them: two fans there.
  const Mesh spare = with_hole(sphere, {}, 7);
  Tris two_tetrahedra = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}};
  for (auto& t : two_tetrahedra)
    for (int& corner : t) corner += nv;
  expect_refused(spare, two_tetrahedra);
  two_tetrahedra.resize(4);  // one of them alone is fine
  Mesh one = spare;
  EXPECT_TRUE(stitch_faces(one, two_tetrahedra));
  // A corner out of the mesh's range.
  expect_refused(holed, {{c[0], c[1], nv + 10}});

  // A hole on a border: the border edge goes with the face, and its side finds nothing.
  const Mesh plane = make_plane({.res_x = 4, .res_y = 4});
  int border_face = -1;
  for (auto f : plane.faces())
    if (plane.is_boundary(f)) border_face = f.idx();
  ASSERT_GE(border_face, 0);
  expect_refused(with_hole(plane, {border_face}), corners_of(plane, {border_face}));

  // Two triangles meeting only at vertex 0: one boundary loop runs round both. A face on one
  // triangle's three boundary halfedges would leave the rest of that loop needing re-links.
  Mesh bow_tie;
  for (int i = 0; i < 5; ++i) bow_tie.add_vertex(Mesh::Point(i, i % 2, 0));
  bow_tie.add_face(VertexHandle(0), VertexHandle(1), VertexHandle(2));
  bow_tie.add_face(VertexHandle(0), VertexHandle(3), VertexHandle(4));
  expect_refused(bow_tie, {{0, 2, 1}});
}

}  // namespace
}  // namespace geotext
