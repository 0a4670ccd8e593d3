// Static and dynamic glyph mapping; see map_glyph.h.
#include "core/layout/map_glyph.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/geodesic/trace_geodesic.h"
#include "core/layout/layout_text.h"

namespace geotext {
namespace {

// Frame at the end of a trace: the transported direction is the new T.
CurveFrame frame_from_trace(const MeshGeometry& geom, const TraceResult& tr, double s, bool backwards) {
  CurveFrame f;
  f.s = s;
  f.point = tr.end;
  f.position = position(geom, tr.end);
  f.T_face = backwards ? -tr.end_direction : tr.end_direction;
  f.N_face = Vec2(-f.T_face.y, f.T_face.x);
  f.n = geom.frames[tr.end.face].n;
  f.T = glm::normalize(to_world(geom, tr.end.face, f.T_face));
  f.N = glm::cross(f.n, f.T);
  f.kappa_g = 0.0;
  return f;
}

struct Traced {
  SurfacePoint end;
  bool hit_boundary = false;
  bool stopped = false;  // stopped inside the mesh (a degenerate face, or the step limit)
};

Traced trace(const MeshGeometry& geom, const SurfacePoint& from, Vec2 v) {
  const double len = glm::length(v);
  if (!(len > 0.0)) return {from, false, false};
  const TraceResult tr = trace_geodesic(geom, from, v / len, len);
  return {tr.end, tr.hit_boundary, tr.hit_degenerate_face || tr.hit_step_limit};
}

}  // namespace

GlyphSkeleton make_glyph_skeleton(const ShapedGlyph& glyph) {
  GlyphSkeleton sk;
  const Vec2 lift(0.0, glyph.pen.y);
  for (const Contour& c : glyph.outline.contours) {
    if (c.segments.empty()) continue;
    const int first = static_cast<int>(sk.em.size());
    std::vector<GlyphSkeleton::Seg> segs;
    for (size_t i = 0; i < c.segments.size(); ++i) {
      const Segment& s = c.segments[i];
      GlyphSkeleton::Seg seg;
      seg.kind = s.kind;
      seg.count = s.point_count();
      for (int k = 0; k + 1 < seg.count; ++k) {
        seg.idx[k] = static_cast<int>(sk.em.size());
        sk.em.push_back(s.p[k] + lift);
      }
      segs.push_back(seg);
    }
    // Each segment ends where the next begins; the last ends at the contour's first point.
    for (size_t i = 0; i < segs.size(); ++i)
      segs[i].idx[segs[i].count - 1] = i + 1 < segs.size() ? segs[i + 1].idx[0] : first;
    sk.contours.push_back(std::move(segs));
    sk.winding.push_back(c.winding >= 0 ? +1 : -1);
  }
  if (!sk.em.empty()) {
    sk.min = sk.max = sk.em[0];
    for (const Vec2& p : sk.em) {
      sk.min = glm::min(sk.min, p);
      sk.max = glm::max(sk.max, p);
    }
  }
  return sk;
}

ExtendedFrame frame_at(const MeshGeometry& geom, const PlacementCurve& curve, double s) {
  ExtendedFrame ef;
  if (curve.closed || (s >= 0.0 && s <= curve.length)) {
    ef.frame = eval_curve(geom, curve, s);
    return ef;
  }
  const bool before = s < 0.0;
  const CurveFrame end = eval_curve(geom, curve, before ? 0.0 : curve.length);
  const double extra = before ? -s : s - curve.length;
  const TraceResult tr =
      trace_geodesic(geom, end.point, before ? -end.T_face : end.T_face, extra);
  ef.frame = frame_from_trace(geom, tr, s, before);
  ef.hit_boundary = tr.hit_boundary;
  ef.trace_stopped = tr.hit_degenerate_face || tr.hit_step_limit;
  return ef;
}

GlyphMapping map_glyph(const MeshGeometry& geom, const PlacementCurve& curve, const CurveDevelopment& dev,
                       const GlyphSkeleton& sk, Mapping mapping, double scale, double s_origin,
                       const CurveParallel* line) {
  GlyphMapping gm;
  gm.origin = frame_at(geom, curve, s_origin);
  gm.chart_origin = developed_frame(dev, s_origin);
  const DevelopedFrame& od = gm.chart_origin;
  gm.hit_boundary = gm.origin.hit_boundary;
  gm.trace_stopped = gm.origin.trace_stopped;
  const CurveFrame& o = gm.origin.frame;
  const size_t n = sk.em.size();
  gm.points.resize(n);
  gm.world.resize(n);
  gm.chart.resize(n);
  // Each point is traced on its own: all on all cores (chunks of eight, a trace being about
  // a microsecond), then the flags and counts gathered in order, as one loop gives them.
  std::vector<std::uint8_t> hit(n, 0), stopped(n, 0);
  std::vector<double> h_kappa(n, 0.0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 8), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) {
      const Vec2 q = sk.em[i] * scale;
      Traced t;
      if (mapping == Mapping::Static) {
        t = trace(geom, o.point, o.T_face * q.x + o.N_face * q.y);
        gm.chart[i] = od.position + od.T * q.x + od.N * q.y;
      } else {
        const double sx = along_parallel(line, s_origin, q.x);
        const ExtendedFrame f = q.x == 0.0 ? gm.origin : frame_at(geom, curve, sx);
        t = trace(geom, f.frame.point, f.frame.N_face * q.y);
        t.hit_boundary = t.hit_boundary || f.hit_boundary;
        t.stopped = t.stopped || f.trace_stopped;
        h_kappa[i] = q.y * f.frame.kappa_g;
        const DevelopedFrame fd = q.x == 0.0 ? od : developed_frame(dev, sx);
        gm.chart[i] = fd.position + fd.N * q.y;
      }
      hit[i] = t.hit_boundary;
      stopped[i] = t.stopped;
      gm.points[i] = t.end;
      gm.world[i] = position(geom, t.end);
    }
  });
  for (size_t i = 0; i < n; ++i) {
    const Vec2 q = sk.em[i] * scale;
    if (q.x != 0.0 || q.y != 0.0) ++gm.traces;
    if (mapping == Mapping::Dynamic) gm.max_h_kappa = std::max(gm.max_h_kappa, h_kappa[i]);
    gm.hit_boundary = gm.hit_boundary || hit[i];
    gm.trace_stopped = gm.trace_stopped || stopped[i];
  }
  return gm;
}

}  // namespace geotext
