// Local shortest geodesics between two surface points. A* on the face graph
// (Euclidean heuristic, a visit budget) finds a strip of faces; the strip is unfolded in
// double and shortened by the funnel algorithm (Lee & Preparata 1984); then every bend vertex
// whose other side is shorter (angle < pi there) is rerouted around that side, as in the
// flip-out straightening of Sharp & Crane, "You can find geodesic paths in triangle meshes
// by just flipping edges" (2020), accepting a reroute only if it shortens the path. Strips
// never cross an edge of zero length (coincident vertices), whose far side has no defined
// unfolding; zero-area faces are crossed through their other edges.
// Cost grows with the path's length, never with the mesh size.
#pragma once

#include <string>
#include <utility>

#include "core/geodesic/mesh_geometry.h"

namespace geotext {

struct PathOptions {
  int max_visited_faces = 200'000;      // A* budget; exceeding it is a failure, not a sweep
  int max_straighten_iterations = 256;  // funnel + reroute rounds
  double heuristic_weight = 1.0;        // A* weight (> 1 visits fewer faces, strip less direct)
};

struct PathResult {
  SurfacePath path;        // a, every edge / vertex crossing, b; segment i lies in path.points[i].face
  double length = 0.0;     // sum of the segment lengths
  bool ok = false;         // false: no path found (see failure); path then holds only a
  std::string failure;     // why, when !ok: "different components", "visit budget exceeded"
  int visited_faces = 0;   // faces expanded by the search (locality measure)
  int straighten_rounds = 0;  // reroutes accepted
};

// Shortest geodesic from a to b. a == b gives a one-point path of length 0.
PathResult shortest_path(const MeshGeometry& geom, const SurfacePoint& a, const SurfacePoint& b,
                         const PathOptions& options = {});

// shortest_path(a, b) and shortest_path(b, a) from one search: both are found in the same
// canonical direction, one of them walked back.
std::pair<PathResult, PathResult> shortest_paths_both_ways(const MeshGeometry& geom,
                                                           const SurfacePoint& a,
                                                           const SurfacePoint& b,
                                                           const PathOptions& options = {});

// Point at fraction t of the arc length along a path (t clamped to [0, 1]); t = 0 and t = 1
// return the path's first and last point exactly.
SurfacePoint point_along(const MeshGeometry& geom, const SurfacePath& path, double t);
// Arc length of a path whose consecutive points share a face.
double path_length(const MeshGeometry& geom, const SurfacePath& path);
// World-space polyline of a path.
std::vector<Vec3> path_positions(const MeshGeometry& geom, const SurfacePath& path);

// Geodesic linear interpolation: the point at fraction t along the shortest geodesic from a
// to b. t = 0 returns a, t = 1 returns b, a == b returns a, exactly. When no path is found
// the result says so (path_failed) instead of guessing a point.
struct GlerpResult {
  SurfacePoint point;        // at fraction t; a when path_failed (not an interpolation then)
  bool path_failed = false;  // no shortest path from a to b was found
  std::string failure;       // shortest_path's reason, when path_failed
};
GlerpResult glerp(const MeshGeometry& geom, const SurfacePoint& a, const SurfacePoint& b,
                  double t, const PathOptions& options = {});

// Discrete log map: initial direction and length of the shortest geodesic a -> b, so that
// trace_geodesic(geom, a, direction, length) reaches b on developable meshes. The direction
// is that of the path's first segment longer than the snap tolerance, carried back to a
// over any shorter ones (zero-area faces, coincident vertices).
struct LogMap {
  Vec2 direction{1.0, 0.0};  // unit, in a.face's frame (a vertex: see trace_geodesic's convention)
  double length = 0.0;       // geodesic distance; 0 when a == b
  SurfacePoint start;        // where that first segment starts (a, or a point at a's position), in its face
  Vec2 start_direction{1.0, 0.0};  // unit, the same direction in start.face's frame
  bool ok = false;           // false when no path was found (direction then arbitrary)
  std::string failure;       // shortest_path's reason, when !ok
};
LogMap log_map(const MeshGeometry& geom, const SurfacePoint& a, const SurfacePoint& b,
               const PathOptions& options = {});
// log_map(a, b) and log_map(b, a) from one search (shortest_paths_both_ways).
std::pair<LogMap, LogMap> log_maps_both_ways(const MeshGeometry& geom, const SurfacePoint& a,
                                             const SurfacePoint& b, const PathOptions& options = {});

}  // namespace geotext
