// Geodesic Catmull-Rom / Hermite placement curve; see placement_curve.h.
#include "core/curve/placement_curve.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <tuple>

#include "core/base/errors.h"
#include "core/geodesic/trace_geodesic.h"

namespace geotext {
namespace {

// Tangent vectors at a vertex are given to trace_geodesic / by log_map as an angle measured
// from the edge corner -> corner+1 of the point's face, around a cone of total angle Θv.
// Linear combinations (the Catmull-Rom tangent) need a flat tangent plane, so at a vertex we
// scale angles by 2π/Θv before combining and back afterwards; elsewhere this is the identity.
struct TangentChart {
  bool cone = false;
  double base = 0.0;   // angle of the reference edge in the face frame
  double scale = 1.0;  // 2π / Θv
};

TangentChart tangent_chart(const MeshGeometry& geom, const SurfacePoint& p) {
  TangentChart c;
  if (p.kind != SurfacePointKind::Vertex || p.element < 0) return c;
  const int v = geom.corners[p.face][p.element];
  const double theta = geom.angle_sum[v];
  if (geom.vertex_on_boundary[v] || std::abs(theta - 2 * std::numbers::pi) < 1e-12) return c;
  const auto& l = geom.layout[p.face];
  const Vec2 e = l[(p.element + 1) % 3] - l[p.element];
  c.cone = true;
  c.base = std::atan2(e.y, e.x);
  c.scale = 2 * std::numbers::pi / theta;
  return c;
}

Vec2 flatten(const TangentChart& c, Vec2 v) {
  if (!c.cone) return v;
  const double len = glm::length(v);
  const double a = (std::atan2(v.y, v.x) - c.base) * c.scale;
  return {len * std::cos(a), len * std::sin(a)};
}

Vec2 unflatten(const TangentChart& c, Vec2 v) {
  if (!c.cone) return v;
  const double len = glm::length(v);
  const double a = std::atan2(v.y, v.x) / c.scale + c.base;
  return {len * std::cos(a), len * std::sin(a)};
}

// End of the straightest geodesic from p along tangent vector v (p.face frame). A trace
// that stops early is said in `warning` (empty when it went the whole way).
SurfacePoint exp_map(const MeshGeometry& geom, const SurfacePoint& p, Vec2 v, std::string& warning) {
  warning.clear();
  const double len = glm::length(v);
  if (len <= 0.0) return p;
  const TraceResult t = trace_geodesic(geom, p, v / len, len);
  if (t.remaining_length > 1e-9 * len) {
    const char* why = t.hit_boundary        ? "reaches the mesh boundary"
                      : t.hit_degenerate_face ? "stops on a zero-area face"
                                              : "stops after too many faces";
    const long percent = std::lround(100 * t.length_traced / len);
    warning = why + std::string(" after ") + std::to_string(percent) + " %";
  }
  return t.end;
}

// Signed turning angle at path point k between segment (k-1, k) and (k, k+1), positive
// toward N (counter-clockwise about n). Zero-length neighbours are skipped.
double turning_at(const MeshGeometry& geom, const PlacementCurve& c, int k) {
  const int n = static_cast<int>(c.path.points.size());
  auto idx = [&](int i) { return c.closed ? (i % n + n) % n : i; };
  const double tiny = 1e-12 * std::max(1.0, c.length);
  int a = k - 1, b = k + 1;
  while ((c.closed || a >= 0) && glm::length(c.positions[idx(k)] - c.positions[idx(a)]) <= tiny &&
         a > k - n)
    --a;
  while ((c.closed || b < n) && glm::length(c.positions[idx(b)] - c.positions[idx(k)]) <= tiny &&
         b < k + n)
    ++b;
  if (!c.closed && (a < 0 || b >= n)) return 0.0;
  const SurfacePoint& pa = c.path.points[idx(a)];
  const SurfacePoint& pk = c.path.points[idx(k)];
  const SurfacePoint& pb = c.path.points[idx(b)];
  const auto fa = common_face(geom, pa, pk);
  const auto fb = common_face(geom, pk, pb);
  if (!fa || !fb) return 0.0;
  Vec2 din = to_face(geom, *fa, c.positions[idx(k)] - c.positions[idx(a)]);
  if (*fa != *fb) din = direction_in_face(geom, point_in_face(geom, *fa, pk), *fa, din, *fb);
  const Vec2 dout = to_face(geom, *fb, c.positions[idx(b)] - c.positions[idx(k)]);
  return std::atan2(din.x * dout.y - din.y * dout.x, glm::dot(din, dout));
}

void finish_arc_length(const MeshGeometry& geom, PlacementCurve& c) {
  const int n = static_cast<int>(c.path.points.size());
  c.positions.resize(n);
  for (int i = 0; i < n; ++i) c.positions[i] = position(geom, c.path.points[i]);
  c.arc.assign(1, 0.0);
  for (int i = 0; i < c.segment_count(); ++i)
    c.arc.push_back(c.arc.back() + glm::length(c.positions[(i + 1) % n] - c.positions[i]));
  c.length = c.arc.back();
}

void finish_curvature(const MeshGeometry& geom, PlacementCurve& c) {
  const int m = static_cast<int>(c.leaves.size());
  c.leaf_kappa.assign(m, 0.0);
  c.leaf_s.resize(m);
  for (int j = 0; j < m; ++j) c.leaf_s[j] = c.arc[c.leaves[j]];
  if (m < 3 && !c.closed) return;
  auto leaf_s = [&](int j) {
    if (c.closed) {
      const int jj = (j % m + m) % m;
      return c.arc[c.leaves[jj]] + c.length * std::floor(static_cast<double>(j) / m);
    }
    return c.arc[c.leaves[j]];
  };
  for (int j = 0; j < m; ++j) {
    if (!c.closed && (j == 0 || j == m - 1)) continue;
    const double ds = 0.5 * (leaf_s(j + 1) - leaf_s(j - 1));
    if (ds > 0) c.leaf_kappa[j] = turning_at(geom, c, c.leaves[j]) / ds;
  }
  if (!c.closed) {
    c.leaf_kappa.front() = c.leaf_kappa[1];
    c.leaf_kappa.back() = c.leaf_kappa[m - 2];
  }
}

}  // namespace

PlacementCurve make_placement_curve(const MeshGeometry& geom, const std::vector<SurfacePoint>& points,
                                    const CurveOptions& options) {
  const int m = static_cast<int>(points.size());
  if (m < 2) throw InputError("a curve needs at least 2 points, got " + std::to_string(m));
  if (options.closed && m < 3)
    throw InputError("a closed curve needs at least 3 points, got " + std::to_string(m));
  if (options.samples_per_span < 1)
    throw InputError("samples per curve span must be at least 1, got " +
                     std::to_string(options.samples_per_span));
  for (const auto& p : points)
    if (p.face < 0 || p.face >= geom.num_faces)
      throw InputError("curve point on face " + std::to_string(p.face) + ", which the mesh does not have");

  PlacementCurve c;
  c.closed = options.closed;
  for (const auto& p : points) c.points.push_back(classify(geom, p));
  const auto& P = c.points;
  const int spans = c.closed ? m : m - 1;
  const double coincide = 1e-9 * std::max(geom.bbox.diagonal(), 1e-300);

  // Log maps to both neighbours, flattened at cone vertices.
  std::vector<Vec2> fwd(m, Vec2(0)), bwd(m, Vec2(0));
  std::vector<double> dist(spans, 0.0);
  // The spans' searches are independent: on all cores, each span's results in its own slots,
  // then read in order, so the first span that fails is the one reported.
  auto coincident = [&](int i) {
    return glm::length(position(geom, P[i]) - position(geom, P[(i + 1) % m])) <= coincide;
  };
  std::vector<LogMap> ahead(spans), back(spans);
  tbb::parallel_for(0, spans, [&](int i) {
    if (coincident(i)) return;
    const int j = (i + 1) % m;
    std::tie(ahead[i], back[i]) = log_maps_both_ways(geom, P[i], P[j], options.path);
  });
  for (int i = 0; i < spans; ++i) {
    const int j = (i + 1) % m;
    if (coincident(i))
      throw InputError("curve points " + std::to_string(i) + " and " + std::to_string(j) +
                       " coincide; remove one of them");
    const LogMap &a = ahead[i], &b = back[i];
    if (!a.ok || !b.ok)
      throw InputError("no path on the surface from curve point " + std::to_string(i) + " to point " +
                       std::to_string(j) + " (different components, or too far apart)");
    fwd[i] = flatten(tangent_chart(geom, P[i]), a.direction * a.length);
    bwd[j] = flatten(tangent_chart(geom, P[j]), b.direction * b.length);
    dist[i] = a.length;
  }
  std::vector<double> delta(spans);
  for (int i = 0; i < spans; ++i) delta[i] = std::pow(dist[i], options.alpha);

  // Hermite tangents (per unit knot parameter) in each point's flattened tangent plane.
  std::vector<Vec2> tangent(m, Vec2(0));
  for (int i = 0; i < m; ++i) {
    const bool has_prev = c.closed || i > 0;
    const bool has_next = c.closed || i < m - 1;
    if (has_prev && has_next) {
      const double d0 = delta[(i - 1 + spans) % spans], d1 = delta[i % spans];
      tangent[i] = fwd[i] * (d0 / (d1 * (d0 + d1))) - bwd[i] * (d1 / (d0 * (d0 + d1)));
    } else if (has_next) {
      tangent[i] = fwd[i] / delta[i];
    } else {
      tangent[i] = -bwd[i] / delta[i - 1];
    }
  }

  BezierOptions bo;
  bo.sampling = BezierSampling::Uniform;
  bo.samples = options.samples_per_span;
  bo.path = options.path;
  struct Span {
    BezierResult bezier;
    std::vector<std::string> warnings;
    std::string error;  // an InputError's message
  };
  std::vector<Span> made(spans);
  tbb::parallel_for(0, spans, [&](int i) {
    const int j = (i + 1) % m;
    Span& out = made[i];
    BezierResult& span = out.bezier;
    if (!c.closed && m == 2) {
      // Two points: the geodesic segment itself.
      PathResult r = shortest_path(geom, P[0], P[1], options.path);
      if (!r.ok) {
        out.error = "no path on the surface between curve points 0 and 1: " + r.failure;
        return;
      }
      span.path = std::move(r.path);
      span.sample_indices = {0, static_cast<int>(span.path.points.size()) - 1};
    } else {
      const TangentChart ci = tangent_chart(geom, P[i]), cj = tangent_chart(geom, P[j]);
      std::string w1, w2;
      const SurfacePoint b1 = exp_map(geom, P[i], unflatten(ci, tangent[i] * (delta[i] / 3)), w1);
      const SurfacePoint b2 = exp_map(geom, P[j], unflatten(cj, -tangent[j] * (delta[i] / 3)), w2);
      auto say = [&](const std::string& w, int at) {
        if (w.empty()) return;
        out.warnings.push_back("the curve's tangent at point " + std::to_string(at) + " (span " +
                             std::to_string(i) + " to " + std::to_string(j) + ") " + w +
                             " of its length, so the curve leaves that point less steeply than a "
                             "smooth spline would; move the point away from the edge of the mesh");
      };
      say(w1, i);
      say(w2, j);
      const SurfacePoint ctrl[4] = {P[i], b1, b2, P[j]};
      span = geodesic_bezier(geom, ctrl, bo);
      if (!span.ok)
        out.error = "no surface path for the curve span from point " + std::to_string(i) +
                    " to point " + std::to_string(j);
    }
  });
  for (int i = 0; i < spans; ++i) {
    if (!made[i].error.empty()) throw InputError(made[i].error);
    c.warnings.insert(c.warnings.end(), made[i].warnings.begin(), made[i].warnings.end());
    const BezierResult& span = made[i].bezier;
    const int offset = static_cast<int>(c.path.points.size()) - (i > 0 ? 1 : 0);
    c.knots.push_back(offset);
    for (size_t k = (i > 0 ? 1 : 0); k < span.path.points.size(); ++k) c.path.points.push_back(span.path.points[k]);
    for (size_t k = (i > 0 ? 1 : 0); k < span.sample_indices.size(); ++k)
      c.leaves.push_back(offset + span.sample_indices[k]);
  }
  if (c.closed) {
    c.path.points.pop_back();  // the loop's end repeats its start
    c.leaves.pop_back();
  } else {
    c.knots.push_back(static_cast<int>(c.path.points.size()) - 1);
  }
  c.path.closed = c.closed;
  finish_arc_length(geom, c);
  finish_curvature(geom, c);
  return c;
}

CurveFrame eval_curve(const MeshGeometry& geom, const PlacementCurve& c, double s) {
  GEOTEXT_ASSERT(c.segment_count() >= 1, "eval_curve: empty curve");
  const int n = static_cast<int>(c.path.points.size());
  if (c.closed) {
    s = std::fmod(s, c.length);
    if (s < 0) s += c.length;
  } else {
    s = std::clamp(s, 0.0, c.length);
  }
  // Segment i spans [arc[i], arc[i+1]]; skip zero-length segments.
  int i = static_cast<int>(std::upper_bound(c.arc.begin(), c.arc.end(), s) - c.arc.begin()) - 1;
  i = std::clamp(i, 0, c.segment_count() - 1);
  while (i > 0 && c.arc[i + 1] - c.arc[i] <= 0.0) --i;
  while (i + 1 < c.segment_count() && c.arc[i + 1] - c.arc[i] <= 0.0) ++i;
  const SurfacePoint& a = c.path.points[i];
  const SurfacePoint& b = c.path.points[(i + 1) % n];
  const auto f = common_face(geom, a, b);
  GEOTEXT_ASSERT(f.has_value(), "eval_curve: consecutive curve samples share no face");
  const double len = c.arc[i + 1] - c.arc[i];
  const double t = len > 0 ? std::clamp((s - c.arc[i]) / len, 0.0, 1.0) : 0.0;

  CurveFrame fr;
  fr.s = s;
  fr.segment = i;
  const SurfacePoint fa = point_in_face(geom, *f, a), fb = point_in_face(geom, *f, b);
  SurfacePoint p;
  p.face = *f;
  p.bary = fa.bary * (1 - t) + fb.bary * t;
  fr.point = classify(geom, p);
  if (fr.point.face != *f) fr.point = point_in_face(geom, *f, fr.point);
  fr.position = position(geom, fr.point);
  const FaceFrame& ff = geom.frames[*f];
  fr.n = ff.n;
  Vec3 d = c.positions[(i + 1) % n] - c.positions[i];
  d -= glm::dot(d, fr.n) * fr.n;
  const double dl = glm::length(d);
  fr.T = dl > 0 ? d / dl : ff.e1;
  fr.N = glm::cross(fr.n, fr.T);
  fr.T_face = glm::normalize(to_face(geom, *f, fr.T));
  fr.N_face = Vec2(-fr.T_face.y, fr.T_face.x);

  // kappa_g: linear between leaves.
  const int m = static_cast<int>(c.leaves.size());
  if (m >= 2) {
    const std::vector<double>& ls = c.leaf_s;
    int j = static_cast<int>(std::upper_bound(ls.begin(), ls.end(), s) - ls.begin()) - 1;
    if (c.closed && (j < 0 || j >= m - 1)) {
      // between the last leaf and the first (wrapping)
      const int last = m - 1;
      const double s0 = ls[last], s1 = c.length + ls[0];
      const double ss = j < 0 ? s + c.length : s;
      const double u = s1 > s0 ? std::clamp((ss - s0) / (s1 - s0), 0.0, 1.0) : 0.0;
      fr.kappa_g = c.leaf_kappa[last] * (1 - u) + c.leaf_kappa[0] * u;
    } else {
      j = std::clamp(j, 0, m - 2);
      const double w = ls[j + 1] - ls[j];
      const double u = w > 0 ? std::clamp((s - ls[j]) / w, 0.0, 1.0) : 0.0;
      fr.kappa_g = c.leaf_kappa[j] * (1 - u) + c.leaf_kappa[j + 1] * u;
    }
  }
  return fr;
}

}  // namespace geotext
