// Straightest geodesics: the discrete exponential map of Polthier & Schmies, "Straightest
// geodesics on polyhedral surfaces" (1998). Straight within a face, unfolded across edges;
// through a vertex the path leaves with exactly half of the vertex angle sum Theta_v on each
// side, measured around the vertex from the incoming direction. Stops at a mesh boundary.
// Zero-area faces are crossed at once through their edges; coincident vertices (joined by a
// zero-length edge) are turned around as the one point they are, with their summed angle.
// Where neither works (a direction along a zero-area face, a face whose corners all coincide)
// the trace stops and says so (hit_degenerate_face).
#pragma once

#include "core/geodesic/mesh_geometry.h"

namespace geotext {

struct TraceOptions {
  int max_steps = 1'000'000;  // face/edge/vertex events before giving up (never loops)
};

struct TraceResult {
  SurfacePoint end;               // where the trace stopped
  SurfacePath path;               // start, every edge / vertex crossing, end; segment i lies in path.points[i].face
  Vec2 end_direction{1.0, 0.0};   // unit, transported direction at `end`, in end.face's frame
  Vec3 end_direction_world{0.0};  // the same direction in world space
  double length_traced = 0.0;     // arc length actually travelled
  double remaining_length = 0.0;  // length - length_traced (> 0 when stopped early)
  bool hit_boundary = false;      // stopped on a boundary edge or boundary vertex
  bool hit_step_limit = false;    // stopped because max_steps was reached
  bool hit_degenerate_face = false;  // stopped inside: no way on through zero-area faces (see the header)
  int steps = 0;                  // crossings performed
};

// Traces from `start` along `direction` (in start.face's 2D frame, any nonzero length) for
// arc length `length` >= 0. At a vertex start the direction's angle is measured from the
// edge corner -> corner+1 of start.face, continued around the vertex (CCW for positive,
// CW for negative angles). Throws AssertionError on a zero direction or a NaN length.
TraceResult trace_geodesic(const MeshGeometry& geom, const SurfacePoint& start, Vec2 direction,
                           double length, const TraceOptions& options = {});

// Transports a tangent direction given in `from_face`'s frame at point p into `to_face`'s
// frame, both faces containing p: unfolding across an edge, or rotating around a vertex by
// the angle convention trace_geodesic uses. Not normalised beyond the input's length.
Vec2 direction_in_face(const MeshGeometry& geom, const SurfacePoint& p, int from_face, Vec2 dir,
                       int to_face);

}  // namespace geotext
