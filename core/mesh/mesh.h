// The in-memory mesh: an OpenMesh triangle mesh with double-precision points.
// The base mesh is never modified by building text (docs/ARCHITECTURE.md, "The data").
#pragma once

#include <array>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "core/base/types.h"

namespace geotext {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
};

using Mesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

inline Vec3 to_glm(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }
inline OpenMesh::Vec3d to_om(const Vec3& p) { return {p.x, p.y, p.z}; }

// The canonical corner order of a face (see core/base/conventions.h): corner 0 is the
// from-vertex of the face's halfedge handle, corners 1 and 2 follow along the face.
inline std::array<int, 3> face_corners(const Mesh& mesh, OpenMesh::FaceHandle f) {
  auto h0 = mesh.halfedge_handle(f);
  auto h1 = mesh.next_halfedge_handle(h0);
  return {mesh.from_vertex_handle(h0).idx(), mesh.to_vertex_handle(h0).idx(),
          mesh.to_vertex_handle(h1).idx()};
}

// Halfedge of edge slot i of face f: runs from corner i to corner (i + 1) % 3.
inline OpenMesh::HalfedgeHandle face_edge_halfedge(const Mesh& mesh, OpenMesh::FaceHandle f,
                                                   int slot) {
  auto h = mesh.halfedge_handle(f);
  for (int i = 0; i < slot; ++i) h = mesh.next_halfedge_handle(h);
  return h;
}

inline Vec3 point(const Mesh& mesh, int vertex) {
  return to_glm(mesh.point(OpenMesh::VertexHandle(vertex)));
}

}  // namespace geotext
