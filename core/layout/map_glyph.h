// Static and dynamic mapping of one glyph's outline control points onto the surface
// (GeoText paper §3.2.2). Static: one frame at D(s_k); each control point (x, y) is the end of
// the straightest geodesic of (x·scale, y·scale) in that frame. Dynamic: the point takes the
// frame at s = s_k + x·scale and is traced by y·scale along ±N(s). Straightest geodesics are
// the exponential map of Polthier & Schmies (core/geodesic/trace_geodesic.h).
#pragma once

#include <array>
#include <vector>

#include "core/curve/placement_curve.h"
#include "core/font/glyph_run.h"
#include "core/layout/develop_curve.h"
#include "core/layout/layout_text.h"

namespace geotext {

// A glyph's outline as indexed control points: each distinct on/off-curve point once, the
// segments referring to them (a segment's end is the next segment's start, by index).
struct GlyphSkeleton {
  struct Seg {
    SegmentKind kind = SegmentKind::Line;
    std::array<int, 4> idx{};  // indices into em, point_count() of them
    int count = 2;
  };
  std::vector<Vec2> em;                 // em units, relative to the glyph origin (pen.y included)
  std::vector<std::vector<Seg>> contours;
  std::vector<int> winding;             // per contour, from the font contour
  Vec2 min{0.0}, max{0.0};              // bounding box of em
  bool empty() const { return em.empty(); }
};
GlyphSkeleton make_glyph_skeleton(const ShapedGlyph& glyph);

// The frame at arc length s. Beyond the ends of an open curve the curve is continued by the
// straightest geodesic along ±T (hit_boundary when that continuation leaves the mesh).
struct ExtendedFrame {
  CurveFrame frame;
  bool hit_boundary = false;
  bool trace_stopped = false;  // that continuation stopped inside the mesh (TraceResult::hit_degenerate_face, step limit)
};
ExtendedFrame frame_at(const MeshGeometry& geom, const PlacementCurve& curve, double s);

struct GlyphMapping {
  ExtendedFrame origin;               // frame at the glyph origin D(s_k)
  std::vector<SurfacePoint> points;   // per skeleton point
  std::vector<Vec3> world;            // their world positions
  DevelopedFrame chart_origin;        // the origin's frame in the curve's development
  std::vector<Vec2> chart;            // per skeleton point: its place in the development (develop_curve.h)
  double max_h_kappa = 0.0;           // dynamic: max over points of y·scale·kappa_g(s) (>= 1: fold)
  bool hit_boundary = false;          // some trace stopped at a mesh boundary
  bool trace_stopped = false;         // some trace stopped inside the mesh (degenerate face, step limit)
  int traces = 0;                     // straightest geodesics traced
};
// Maps every skeleton point of a glyph whose origin is at arc length s_origin, and places it
// in `dev`, the development of `curve`. `line`: the glyph is on a further line of the text,
// whose baseline is that parallel of the curve; the dynamic mapping then measures x along
// it, so the line's letters keep their width (null: x along the curve itself).
GlyphMapping map_glyph(const MeshGeometry& geom, const PlacementCurve& curve, const CurveDevelopment& dev,
                       const GlyphSkeleton& skeleton, Mapping mapping, double scale, double s_origin,
                       const CurveParallel* line = nullptr);

}  // namespace geotext
