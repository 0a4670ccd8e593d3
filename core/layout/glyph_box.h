// Collision boxes of mapped glyphs and the test between two of them (GeoText paper §4.2),
// done in charts true to the surface rather than in a tangent plane, which folds a glyph
// that wraps round a thin part of the mesh:
//  - a glyph's box is its ink's extents in its own chart: the (x, y) of the mapping, so a
//    static box is the flat rectangle rolled out from the origin, and a dynamic box is the
//    rectangle of the glyph's (x, y) parameters, which follows the curve;
//  - two glyphs near each other along the curve are compared in the curve's development
//    (develop_curve.h), by the exact separating-axis test on the boxes' convex outlines;
//  - two glyphs far apart along the curve that still come close on the surface (a curve
//    that comes back on itself) are compared in the log map at the later glyph's origin.
#pragma once

#include <array>
#include <vector>

#include "core/layout/map_glyph.h"

namespace geotext {

struct GlyphBox {
  bool empty = true;             // a blank glyph: it collides with nothing
  Mapping mapping = Mapping::Static;
  double s = 0.0;                // arc length of the glyph origin
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // extents in the glyph's chart, mesh units from the origin
  CurveFrame origin;             // the origin's surface frame
  DevelopedFrame chart_origin;   // the origin's frame in the development
  std::vector<Vec2> chart;       // the box outline in the development: convex, counter-clockwise
  Vec2 chart_centre{0.0};
  double chart_radius = 0.0;     // every point of `chart` is this close to chart_centre
  Vec3 world_centre{0.0};
  double world_radius = 0.0;     // the box lies on the surface inside this ball
  std::array<Vec3, 4> world{};   // corners in the tangent plane at the origin (for display)
  std::vector<SurfacePoint> surface;  // the box outline on the surface; made by the first far test
};

// The box of a mapped glyph whose ink spans `em_min`..`em_max` (em units, from the origin),
// x clipped to [x_lo, x_hi] (em; the flat layout's trims). `line` as for map_glyph.
GlyphBox make_glyph_box(const CurveDevelopment& dev, const GlyphMapping& map, Mapping mapping, double s,
                        double scale, Vec2 em_min, Vec2 em_max, double x_lo, double x_hi,
                        const CurveParallel* line = nullptr);

struct BoxTestContext {
  const MeshGeometry& geom;
  const PlacementCurve& curve;
  const CurveDevelopment& dev;
  PathOptions path;  // for the log maps of far tests
  double eps = 0.0;  // overlap below this (mesh units) is touching
  int traces = 0;    // straightest geodesics traced for surface outlines (added up)
};

// How far the boxes of `earlier` (whose surface outline is made and kept on first use) and
// `b` overlap in the chart they are compared in (convex_overlap_depth: negative when apart);
// -infinity when they are not compared at all (a blank glyph, balls apart, a box outline
// with too few log maps). They collide when it is above ctx.eps.
double glyph_boxes_overlap_depth(BoxTestContext& ctx, GlyphBox& earlier, const GlyphBox& b);

}  // namespace geotext
