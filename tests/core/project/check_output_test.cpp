#include "core/project/check_output.h"

#include <gtest/gtest.h>

#include "core/base/errors.h"
#include "core/mesh/make_shapes.h"
#include "core/project/merge_patches.h"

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

TEST(MergePatches, RenumbersNewVerticesAndRefusesOverlap) {
  TextPatch a, b;
  a.base_vertex_count = b.base_vertex_count = 10;
  a.replaced_faces = {1, 2};
  a.vertices = {Vec3(0), Vec3(1)};
  a.faces = {{0, 10, 11}};
  a.face_is_text = {1};
  b.replaced_faces = {5};
  b.vertices = {Vec3(2)};
  b.faces = {{3, 10, 4}, {3, 4, 5}};
  b.face_is_text = {1, 0};
  TextPatch m = merge_patches({&a, &b});
  EXPECT_EQ(m.replaced_faces, (std::vector<int>{1, 2, 5}));
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.vertices[2], Vec3(2));
  ASSERT_EQ(m.faces.size(), 3u);
  EXPECT_EQ(m.faces[0], (std::array<int, 3>{0, 10, 11}));
  EXPECT_EQ(m.faces[1], (std::array<int, 3>{3, 12, 4}));  // b's vertex 10 is now 12
  EXPECT_EQ(m.face_is_text, (std::vector<uint8_t>{1, 1, 0}));
  b.replaced_faces = {2, 7};
  try {
    merge_patches({&a, &b});
    FAIL() << "overlapping patches merged";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("items[0] and items[1] overlap"), std::string::npos);
  }
}

}  // namespace
}  // namespace geotext
