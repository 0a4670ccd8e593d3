// Per-mesh geometry cache for the geodesic toolkit (docs/ARCHITECTURE.md, "The data"):
// built once per mesh load, flat arrays indexed by face / vertex, so every query touches
// only what it visits.
// Frames: each face has a 2D layout with corner 0 at the origin and corner 1 on +x, and the
// matching orthonormal 3D frame (e1 along corner0->corner1, e2 = n x e1, n the unit normal).
// Angles come from atan2 (robust on slivers); angle sums Theta_v drive the vertex rule of
// Polthier & Schmies, "Straightest geodesics on polyhedral surfaces" (1998).
// A degenerate face (zero area at the snap tolerance: collinear or coincident corners) has
// a segment on the x axis as its layout, zero area, and the normal of the surface around it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/base/types.h"
#include "core/geodesic/surface_point.h"
#include "core/mesh/mesh.h"

namespace geotext {

struct FaceFrame {
  Vec3 e1;  // unit, along corner 0 -> corner 1
  Vec3 e2;  // unit, n x e1
  Vec3 n;   // unit face normal (right-hand rule over the corner order); degenerate: from its corners
};

struct MeshGeometry {
  int num_vertices = 0;
  int num_faces = 0;
  std::vector<Vec3> positions;                    // per vertex
  std::vector<std::array<int, 3>> corners;        // per face: vertex ids, face_corners() order
  std::vector<std::array<Vec2, 3>> layout;        // per face: corner positions in the face frame
  std::vector<FaceFrame> frames;                  // per face
  std::vector<std::array<double, 3>> edge_length; // per face, slot i: corner i -> corner i+1
  std::vector<std::array<double, 3>> corner_angle;  // per face, at corner i (radians)
  std::vector<double> face_area;                  // per face
  std::vector<std::uint8_t> face_degenerate;      // per face: 1 if of zero area at the snap tolerance
  std::vector<double> angle_sum;                  // per vertex: Theta_v, sum of corner angles
  std::vector<std::uint8_t> vertex_on_boundary;   // per vertex: 1 if on a boundary edge
  std::vector<std::array<int, 3>> neighbor;       // per face, slot i: face across it, -1 = boundary
  std::vector<std::array<std::int8_t, 3>> neighbor_slot;  // per face, slot i: that edge's slot in the neighbour
  std::vector<int> vertex_face;                   // per vertex: one incident face (-1 if isolated)
  std::vector<Vec3> vertex_normals;               // per vertex, angle-weighted over non-degenerate faces, unit
  double mean_edge_length = 0.0;
  double max_edge_length = 0.0;
  BBox bbox;
};

// Builds the cache. Requires a triangle mesh without deleted elements (garbage-collected).
MeshGeometry make_mesh_geometry(const Mesh& mesh);

// World position of a surface point (edge points are evaluated canonically, so the two
// faces of an edge give bit-identical positions).
Vec3 position(const MeshGeometry& geom, const SurfacePoint& p);
// A 2D point of face `face`'s layout (same coordinates as geom.layout[face]).
Vec2 layout_position(const MeshGeometry& geom, const SurfacePoint& p);
// Direction conversions between a face's 2D frame and world space. to_face projects onto
// the face plane (drops the normal component); neither normalises.
Vec3 to_world(const MeshGeometry& geom, int face, Vec2 dir);
Vec2 to_face(const MeshGeometry& geom, int face, Vec3 dir);
// Barycentrics in `face` of a 2D layout point. On a degenerate face, those of the point
// of its nearest edge closest to q (two nonzero weights), as it has no interior.
Vec3 bary_from_layout(const MeshGeometry& geom, int face, Vec2 q);

// Classifies p: snaps to a corner or an edge when within kSnapRelativeTolerance times the
// face's longest edge, clamps tiny negative barycentrics, renormalises. A point of a
// degenerate face always ends on a corner or on the edge that holds its position. Edge points are made
// canonical: their two nonzero barycentrics are (1 - t, t) with t measured from the edge's
// lower vertex id, so either face of the edge yields the identical point.
SurfacePoint classify(const MeshGeometry& geom, SurfacePoint p);
// Canonical points, built directly.
SurfacePoint vertex_point(const MeshGeometry& geom, int face, int corner);
// Point on edge slot `slot` of `face` at fraction s from corner slot to corner slot+1.
SurfacePoint edge_point(const MeshGeometry& geom, int face, int slot, double s);
// The same point expressed in `face`, which must contain it (p's own face, the face across
// p's edge, or any face around p's vertex). Throws AssertionError if it does not.
SurfacePoint point_in_face(const MeshGeometry& geom, int face, const SurfacePoint& p);
// True if `face` contains p (its own face, or incident to its edge / vertex).
bool face_contains(const MeshGeometry& geom, int face, const SurfacePoint& p);
// A face containing both points, if any (prefers a.face, then b.face).
std::optional<int> common_face(const MeshGeometry& geom, const SurfacePoint& a,
                               const SurfacePoint& b);
// Vertex id of a Vertex point; -1 otherwise.
int vertex_of(const MeshGeometry& geom, const SurfacePoint& p);
// Faces around vertex v in counter-clockwise order (seen from outside). For a boundary
// vertex the list starts at the face after the boundary, going CCW. Appends to `out`.
void vertex_faces(const MeshGeometry& geom, int v, std::vector<int>& out);
// Corner slot of vertex v in face f, or -1.
int corner_of(const MeshGeometry& geom, int face, int v);

// Per-thread scratch for searches over faces: a table of only the faces a query touches
// (open addressing, cleared in O(touched)), so a query costs what it visits. Arrays with an
// entry per face of the mesh would be allocated and first touched once per thread and mesh:
// on a large mesh that cost more than all of a placement curve's searches.
class FaceScratch {
 public:
  struct Entry {
    int face = -1;          // -1: a free slot
    std::uint8_t closed = 0;  // expanded
    int parent = -1;        // predecessor face
    double cost = 0.0;      // search cost
    Vec3 point{0.0};        // search position
  };
  void reset();             // forgets every face touched since the last reset
  const Entry* find(int face) const;  // nullptr when not touched since reset()
  Entry* find(int face);
  bool seen(int face) const { return find(face) != nullptr; }
  // The face's entry, made when new: not closed, no parent, cost +infinity. A later touch of
  // another face may move the entries: do not keep references across it.
  Entry& touch(int face);

 private:
  size_t slot_of(int face) const;
  void grow();
  std::vector<Entry> table_;  // a power of two in size, at most half full
  std::vector<size_t> used_;  // slots in use, for reset()
  int bits_ = 0;
};
FaceScratch& thread_face_scratch();

}  // namespace geotext
