// Constrained triangulation of one mesh face in its own 2D chart: the general case of
// cutting (several chords, sample points inside the face, crossing contours). The only file
// in the project that includes CGAL: a constrained Delaunay triangulation with exact
// predicates (CGAL Constrained_Delaunay_triangulation_2 + Constrained_triangulation_plus_2),
// which inserts the intersection points of crossing constraints as new vertices.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/base/types.h"

namespace geotext {

struct FaceTriangulationInput {
  std::vector<Vec2> points;                     // every point of the face, chart coordinates
  std::vector<int> boundary;                    // closed CCW loop of point indices: the face outline
  std::vector<std::array<int, 2>> constraints;  // directed chords (point indices) inside the face
};

struct FaceSubsegment {
  int a = -1, b = -1;           // output point indices, a -> b
  std::vector<int> constraints;  // input chords this piece lies on (a chord covered twice appears twice)
};

struct FaceTriangulation {
  std::vector<Vec2> points;  // the input points, then new points where chords cross
  std::vector<std::array<int, 3>> triangles;  // CCW triangles covering the face outline exactly
  std::vector<FaceSubsegment> subsegments;     // pieces of the chords, one per triangulation edge
};

// Triangulates the region inside `boundary` so that every chord is a union of triangle
// edges. Points must be distinct; an input point that CGAL merges with another (a bug in the
// caller's snapping) throws AssertionError. Chords that meet only at shared ends (the
// common case: an outline's polyline through the face) take the path without crossings,
// the rest the one that inserts crossing points; both give the constrained Delaunay
// triangulation of the same constraints.
FaceTriangulation triangulate_face_cdt(const FaceTriangulationInput& in);

// The two paths. Without crossings: nullopt when two chords or outline pieces meet other
// than at a shared end (cross, overlap, or one runs through a point); otherwise every chord
// is one subsegment, in input order. With crossings: CGAL's constraint hierarchy
// (Constrained_triangulation_plus_2) splits chords where they cross, about three times the
// cost per face.
std::optional<FaceTriangulation> triangulate_face_without_crossings(const FaceTriangulationInput& in);
FaceTriangulation triangulate_face_with_crossings(const FaceTriangulationInput& in);

}  // namespace geotext
