// Glyph collision boxes; see glyph_box.h.
#include "core/layout/glyph_box.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/geodesic/trace_geodesic.h"
#include "core/layout/glyph_overlap.h"

namespace geotext {
namespace {

// Samples per long edge of a dynamic box: its image bends with the curve.
constexpr int kEdgeSamples = 16;

// The box outline as (x, y) chart points, counter-clockwise: the corners of a static box;
// for a dynamic one its bottom and top edges sampled along x as well.
std::vector<Vec2> outline_params(const GlyphBox& b) {
  if (b.mapping == Mapping::Static) return {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
  std::vector<Vec2> q;
  for (int i = 0; i <= kEdgeSamples; ++i) q.emplace_back(b.x0 + (b.x1 - b.x0) * i / kEdgeSamples, b.y0);
  for (int i = kEdgeSamples; i >= 0; --i) q.emplace_back(b.x0 + (b.x1 - b.x0) * i / kEdgeSamples, b.y1);
  return q;
}

// Surface points of the box outline, mapped as the glyph's own points are.
std::vector<SurfacePoint> surface_outline(BoxTestContext& ctx, const GlyphBox& b) {
  std::vector<SurfacePoint> out;
  for (const Vec2& q : outline_params(b)) {
    CurveFrame f = b.origin;
    Vec2 v = f.T_face * q.x + f.N_face * q.y;
    if (b.mapping == Mapping::Dynamic) {
      if (q.x != 0.0) f = frame_at(ctx.geom, ctx.curve, b.s + q.x).frame;
      v = f.N_face * q.y;
    }
    const double len = glm::length(v);
    if (len > 0) {
      out.push_back(trace_geodesic(ctx.geom, f.point, v / len, len).end);
      ++ctx.traces;
    } else {
      out.push_back(f.point);
    }
  }
  return out;
}

// The box outline of b in its own origin's frame of the development.
std::vector<Vec2> local_chart(const GlyphBox& b) {
  std::vector<Vec2> out;
  const DevelopedFrame& o = b.chart_origin;
  for (const Vec2& c : b.chart) out.emplace_back(glm::dot(c - o.position, o.T), glm::dot(c - o.position, o.N));
  return out;
}

}  // namespace

GlyphBox make_glyph_box(const CurveDevelopment& dev, const GlyphMapping& map, Mapping mapping, double s,
                        double scale, Vec2 em_min, Vec2 em_max, double x_lo, double x_hi,
                        const CurveParallel* line) {
  GlyphBox b;
  b.mapping = mapping;
  b.s = s;
  b.origin = map.origin.frame;
  b.chart_origin = map.chart_origin;
  const CurveFrame& o = b.origin;
  const DevelopedFrame& od = b.chart_origin;
  b.empty = map.chart.empty();
  if (b.empty) {
    b.world.fill(o.position);
    b.world_centre = o.position;
    b.chart = {od.position};
    b.chart_centre = od.position;
    return b;
  }
  // The displayed corners: the mapped points' extents in the origin's frame of the
  // development (for a static glyph the flat extents: the mapping is rigid in that chart).
  double cx0 = std::numeric_limits<double>::infinity(), cx1 = -cx0, cy0 = cx0, cy1 = -cx0;
  for (const Vec2& c : map.chart) {
    const Vec2 q(glm::dot(c - od.position, od.T), glm::dot(c - od.position, od.N));
    cx0 = std::min(cx0, q.x);
    cx1 = std::max(cx1, q.x);
    cy0 = std::min(cy0, q.y);
    cy1 = std::max(cy1, q.y);
  }
  b.x0 = std::max(em_min.x, x_lo) * scale;
  b.x1 = std::max(std::min(em_max.x, x_hi) * scale, b.x0);
  b.y0 = em_min.y * scale;
  b.y1 = em_max.y * scale;
  cx0 = std::max(cx0, x_lo * scale);
  cx1 = std::max(std::min(cx1, x_hi * scale), cx0);
  auto at = [&](double x, double y) { return o.position + o.T * x + o.N * y; };
  b.world = {at(cx0, cy0), at(cx1, cy0), at(cx1, cy1), at(cx0, cy1)};

  std::vector<Vec2> pts;
  for (const Vec2& q : outline_params(b)) {
    if (mapping == Mapping::Static) {
      pts.push_back(od.position + od.T * q.x + od.N * q.y);
    } else {
      const DevelopedFrame f = q.x == 0.0 ? od : developed_frame(dev, along_parallel(line, s, q.x));
      pts.push_back(f.position + f.N * q.y);
    }
  }
  b.chart = convex_hull(pts);
  b.chart_centre = Vec2(0.0);
  for (const Vec2& c : b.chart) b.chart_centre += c / static_cast<double>(b.chart.size());
  for (const Vec2& c : b.chart) b.chart_radius = std::max(b.chart_radius, glm::length(c - b.chart_centre));

  // A ball holding the box on the surface: round the mapped control points, wide enough for
  // the box corners (at most sqrt 2 times farther out than the points spanning the extents).
  for (const Vec3& w : map.world) b.world_centre += w / static_cast<double>(map.world.size());
  double r = 0.0;
  for (const Vec3& w : map.world) r = std::max(r, glm::length(w - b.world_centre));
  b.world_radius = 1.5 * r + b.chart_radius * 1e-9;
  return b;
}

double glyph_boxes_overlap_depth(BoxTestContext& ctx, GlyphBox& a, const GlyphBox& b) {
  constexpr double kApart = -std::numeric_limits<double>::infinity();
  if (a.empty || b.empty) return kApart;
  const CurveDevelopment& dev = ctx.dev;
  if (a.mapping == Mapping::Dynamic) {
    // On a closed curve a glyph recurs a loop further on; the copy of `a` nearest `b` along
    // the curve is the one to compare.
    const int loops = dev.closed ? static_cast<int>(std::lround((b.s - a.s) / dev.length)) : 0;
    const double a_s = a.s + loops * dev.length;
    const double gap = std::max(a_s + a.x0, b.s + b.x0) - std::min(a_s + a.x1, b.s + b.x1);
    if (gap <= std::max(a.y1 - a.y0, b.y1 - b.y0)) {
      // Near along the curve: the development is a faithful chart of both.
      if (glm::length(apply_loops(dev, a.chart_centre, loops) - b.chart_centre) >
          a.chart_radius + b.chart_radius + ctx.eps)
        return kApart;
      std::vector<Vec2> pa = a.chart;
      for (Vec2& c : pa) c = apply_loops(dev, c, loops);
      return convex_overlap_depth(pa, b.chart);
    }
  }
  // A static box, or a dynamic one far along the curve: in the log map at b's origin,
  // which sees a's box corners where they are on the surface (b's own box is its chart
  // rectangle there), and only where the surface brings the two together at all.
  if (glm::length(a.world_centre - b.world_centre) > a.world_radius + b.world_radius + ctx.eps) return kApart;
  if (a.surface.empty()) a.surface = surface_outline(ctx, a);
  // The corners' log maps are independent shortest paths: found on all cores, kept in order.
  std::vector<std::optional<Vec2>> at(a.surface.size());
  tbb::parallel_for(size_t{0}, a.surface.size(), [&](size_t i) {
    const LogMap lm = log_map(ctx.geom, b.origin.point, a.surface[i], ctx.path);
    if (!lm.ok) return;
    const Vec2 v = lm.direction * lm.length;
    at[i] = Vec2(glm::dot(v, b.origin.T_face), glm::dot(v, b.origin.N_face));
  });
  std::vector<Vec2> pa;
  for (const auto& q : at)
    if (q) pa.push_back(*q);
  if (pa.size() < 3) return kApart;
  const std::vector<Vec2> pb = b.mapping == Mapping::Static
                                   ? std::vector<Vec2>{{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}}
                                   : local_chart(b);
  return convex_overlap_depth(convex_hull(pa), pb);
}

}  // namespace geotext
