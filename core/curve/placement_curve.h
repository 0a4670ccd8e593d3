// The placement curve (docs/ARCHITECTURE.md, "The data"): a geodesic cubic Hermite spline
// through the clicked surface points, with centripetal Catmull-Rom tangents (Barry &
// Goldman 1988; Yuksel, Schaefer & Keyser 2011) taken from the log map of the neighbours.
// Each span is a cubic geodesic Bézier (de Casteljau with glerp, GeoText paper §3.3) whose
// inner control points are the exponential map (straightest geodesic) of ±T·Δ/3, so the
// spline is C1 at the joints. Sampled as a SurfacePath with cumulative arc length.
#pragma once

#include <string>
#include <vector>

#include "core/geodesic/geodesic_bezier.h"
#include "core/geodesic/mesh_geometry.h"

namespace geotext {

struct CurveOptions {
  bool closed = false;        // a loop: the last point connects back to the first (>= 3 points)
  int samples_per_span = 16;  // de Casteljau samples per span (uniform in the spline parameter)
  double alpha = 0.5;         // knot exponent: 0 uniform, 0.5 centripetal, 1 chordal
  PathOptions path;           // for every log map, glerp and joining path
};

struct PlacementCurve {
  std::vector<SurfacePoint> points;  // the interpolated points, as given
  bool closed = false;
  SurfacePath path;                  // samples; consecutive points share a face; closed: no repeated end
  std::vector<Vec3> positions;       // world position of each path point
  std::vector<double> arc;           // cumulative arc length per path point; closed: one extra = length
  std::vector<int> knots;            // index in path.points of each interpolated point
  std::vector<int> leaves;           // index in path.points of each de Casteljau sample (knots included)
  std::vector<double> leaf_s;        // arc length of each leaf
  std::vector<double> leaf_kappa;    // geodesic curvature at each leaf (1/mesh units, + turns toward N)
  double length = 0.0;               // total arc length
  // Where a span is not the spline asked for, in words: an inner Bézier control point whose
  // straightest geodesic (the exponential map of ±T·Δ/3) stops at the mesh boundary or on
  // a face it cannot cross ends there, so that span leaves its point with a shorter tangent.
  std::vector<std::string> warnings;
  int segment_count() const {        // segments i -> i+1 of the sampled path
    const int n = static_cast<int>(path.points.size());
    return closed ? n : n - 1;
  }
};

// Builds the curve. Throws InputError for fewer than 2 points (3 when closed), for two
// consecutive points that coincide (naming the point index), or when no surface path joins
// two consecutive points.
PlacementCurve make_placement_curve(const MeshGeometry& geom, const std::vector<SurfacePoint>& points,
                                    const CurveOptions& options = {});

// The curve's frame at arc length s (conventions.h: T x N = n, N = n x T).
struct CurveFrame {
  double s = 0.0;         // arc length actually evaluated (clamped / wrapped)
  SurfacePoint point;     // D(s), in the face of the sampled segment that contains it
  Vec3 position{0.0};     // world position of D(s)
  Vec3 T{1, 0, 0};        // unit tangent (world)
  Vec3 N{0, 1, 0};        // unit, n x T: T rotated +90 degrees about n
  Vec3 n{0, 0, 1};        // unit surface normal of point.face
  Vec2 T_face{1, 0};      // T in point.face's 2D frame (unit), for trace_geodesic
  Vec2 N_face{0, 1};      // N in point.face's 2D frame (unit)
  double kappa_g = 0.0;   // geodesic curvature, interpolated between leaves
  int segment = 0;        // sampled segment index containing s
};

// Evaluates D(s), T(s), N(s), n(s), kappa_g(s). s is clamped to [0, length] on an open curve
// and wrapped on a closed one. D(s) is interpolated inside the face the two samples share.
CurveFrame eval_curve(const MeshGeometry& geom, const PlacementCurve& curve, double s);

}  // namespace geotext
