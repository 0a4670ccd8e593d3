// The placement curve developed into the plane: the surface rolled out along the curve, so
// that the planar curve has the same arc length and the same turning at every sample (hence
// the same geodesic curvature). It is the chart in which layout tests a glyph for
// self-intersection and glyphs for collisions (GeoText paper §4.1-§4.2): a dynamically
// mapped control point (x, y) lies at gamma(s_k + x·scale) + y·scale·nu there, and a
// statically mapped one at gamma(s_k) + scale·(x·tau + y·nu) of its origin. On a developable
// surface (plane, cylinder, cone) this is the surface unrolled, exactly, whatever the glyph's
// wrap in space; on a curved one it is exact along the curve and along each normal geodesic.
#pragma once

#include <vector>

#include "core/curve/placement_curve.h"

namespace geotext {

// A frame of the development: gamma(s), its unit tangent tau and normal nu = tau turned +90°.
struct DevelopedFrame {
  Vec2 position{0.0};
  Vec2 T{1.0, 0.0};
  Vec2 N{0.0, 1.0};
};

struct CurveDevelopment {
  std::vector<Vec2> start;     // per sampled segment i: developed position of path point i
  std::vector<double> angle;   // per sampled segment i: direction of segment i (radians)
  std::vector<double> arc;     // the curve's cumulative arc length (PlacementCurve::arc)
  double length = 0.0;         // the curve's arc length
  bool closed = false;
  // Closed curves: the rigid motion from one loop of the development to the next (the
  // holonomy of the loop), p -> loop_end + R(loop_turn) (p - start[0]).
  Vec2 loop_end{0.0};
  double loop_turn = 0.0;
};

// Develops `curve`: O(samples), once per layout.
CurveDevelopment develop_curve(const MeshGeometry& geom, const PlacementCurve& curve);

// The developed frame at arc length s, on the segment eval_curve(s) uses. Beyond the ends
// of an open curve the development goes on straight along the end tangent (as frame_at
// continues the curve by a straightest geodesic); a closed curve is unwrapped, so s and
// s + length give frames one loop motion apart.
DevelopedFrame developed_frame(const CurveDevelopment& dev, double s);

// The loop motion applied `loops` times (negative: its inverse); the identity on open curves.
Vec2 apply_loops(const CurveDevelopment& dev, Vec2 p, int loops);

// The development's turning theta(s) - theta(0): the integral of kappa_g along the curve,
// its tangent angle interpolated linearly between segment midpoints, constant beyond the
// ends of an open curve; a closed curve turns loop_turn more per loop.
struct CurveTurning {
  std::vector<double> s;      // breakpoints: curve arc lengths, increasing (closed: 0 .. length)
  std::vector<double> theta;  // the turning at each
  double length = 0.0;        // the curve's length (closed: one loop)
  double loop_turn = 0.0;
  bool closed = false;
};
CurveTurning curve_turning(const CurveDevelopment& dev);  // O(samples)
double turning_at(const CurveTurning& t, double s);

// The parallel of the curve at signed distance `offset` along nu: the baseline of a further
// line of multi-line text. Its arc length as a function of the curve's is
// sigma(s) = s - offset * turning(s), piecewise linear and increasing while
// offset * kappa_g < 1 (beyond that the parallel has a cusp).
struct CurveParallel {
  const CurveTurning* turning = nullptr;
  double offset = 0.0;  // mesh units; 0 is the curve itself
};
double parallel_arc(const CurveParallel& p, double s);       // sigma(s)
double parallel_inverse(const CurveParallel& p, double sigma);  // the s with sigma(s) = sigma
// The curve arc length whose normal meets the parallel `x` further along it than the normal
// at s does: s + x on the curve itself (null or a zero offset).
double along_parallel(const CurveParallel* p, double s, double x);

}  // namespace geotext
