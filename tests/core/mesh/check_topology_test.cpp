#include "core/mesh/check_topology.h"

#include <gtest/gtest.h>

#include "core/mesh/make_shapes.h"

namespace geotext {
namespace {

using Tris = std::vector<std::array<int, 3>>;

// A tetrahedron, outward oriented.
const Tris kTetra = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};

TEST(CheckTopology, ClosedTetrahedron) {
  TopologyCheck c = check_topology(kTetra, 4);
  EXPECT_TRUE(c.closed);
  EXPECT_TRUE(c.manifold);
  EXPECT_TRUE(c.oriented);
  EXPECT_EQ(c.components, 1);
  EXPECT_EQ(c.boundary_edges, 0);
}

TEST(CheckTopology, MissingFaceIsOpen) {
  Tris t(kTetra.begin(), kTetra.end() - 1);
  TopologyCheck c = check_topology(t, 4);
  EXPECT_FALSE(c.closed);
  EXPECT_TRUE(c.manifold);
  EXPECT_EQ(c.boundary_edges, 3);
}

TEST(CheckTopology, FlippedFaceIsNotOriented) {
  Tris t = kTetra;
  std::swap(t[2][0], t[2][1]);
  TopologyCheck c = check_topology(t, 4);
  EXPECT_TRUE(c.closed);
  EXPECT_FALSE(c.oriented);
  EXPECT_EQ(c.misoriented_edges, 3);
}

TEST(CheckTopology, FinEdgeAndBowtieVertexAreNonManifold) {
  Tris fin = kTetra;
  fin.push_back({0, 1, 4});  // a third face on edge 0-1
  TopologyCheck c = check_topology(fin, 5);
  EXPECT_FALSE(c.manifold);
  EXPECT_FALSE(c.closed);
  EXPECT_EQ(c.non_manifold_edges, 1);
  // Two tetrahedra sharing only vertex 3: closed, but vertex 3 has two fans.
  Tris bowtie = kTetra;
  for (auto f : kTetra) {
    for (int& v : f)
      if (v != 3) v += 4;
    bowtie.push_back(f);
  }
  c = check_topology(bowtie, 8);
  EXPECT_TRUE(c.closed);
  EXPECT_FALSE(c.manifold);
  EXPECT_EQ(c.non_manifold_vertices, 1);
  EXPECT_EQ(c.components, 2);
}

TEST(CheckTopology, ProceduralShapesAreClosedAndOpenPlaneIsNot) {
  EXPECT_TRUE(check_topology(make_icosphere({.radius = 1, .subdivisions = 2})).closed);
  EXPECT_TRUE(check_topology(make_torus({})).manifold);
  TopologyCheck plane = check_topology(make_plane({.res_x = 3, .res_y = 2}));
  EXPECT_FALSE(plane.closed);
  EXPECT_EQ(plane.boundary_edges, 2 * (3 + 2));
  EXPECT_TRUE(plane.oriented);
}

// The halfedge reading of a Mesh gives the figures of its triangle list.
TEST(CheckTopology, MeshAndTriangleListAgree) {
  Mesh bowtie;  // two triangles sharing only vertex 0: one vertex with two fans
  for (int i = 0; i < 5; ++i) bowtie.add_vertex({double(i), double(i * i % 3), 0});
  bowtie.add_face(OpenMesh::VertexHandle(0), OpenMesh::VertexHandle(1), OpenMesh::VertexHandle(2));
  bowtie.add_face(OpenMesh::VertexHandle(0), OpenMesh::VertexHandle(3), OpenMesh::VertexHandle(4));
  ASSERT_EQ(bowtie.n_faces(), 2u);
  for (const Mesh& m : {make_icosphere({.radius = 1, .subdivisions = 2}), make_torus({}),
                        make_plane({.res_x = 3, .res_y = 2}), bowtie}) {
    Tris t;
    for (auto f : m.faces()) t.push_back(face_corners(m, f));
    TopologyCheck a = check_topology(m), b = check_topology(t, static_cast<int>(m.n_vertices()));
    EXPECT_EQ(a.closed, b.closed);
    EXPECT_EQ(a.manifold, b.manifold);
    EXPECT_EQ(a.oriented, b.oriented);
    EXPECT_EQ(a.boundary_edges, b.boundary_edges);
    EXPECT_EQ(a.non_manifold_vertices, b.non_manifold_vertices);
    EXPECT_EQ(a.components, b.components);
  }
  TopologyCheck c = check_topology(bowtie);
  EXPECT_EQ(c.non_manifold_vertices, 1);
  EXPECT_EQ(c.boundary_edges, 6);
  EXPECT_EQ(c.components, 2);
}

}  // namespace
}  // namespace geotext
