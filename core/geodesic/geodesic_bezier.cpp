#include "core/geodesic/geodesic_bezier.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <string>

#include "core/base/errors.h"
#include "core/geodesic/shortest_path.h"

namespace geotext {
namespace {

void check_control(std::span<const SurfacePoint> control) {
  if (control.size() < 2 || control.size() > 4)
    throw InputError("geodesic Bézier needs 2, 3 or 4 control points, got " +
                     std::to_string(control.size()));
}

struct Sample {
  double t;
  SurfacePoint p;
};

// Control polygon length minus chord, in world space: zero exactly when the control
// points are collinear in order; a cheap flatness measure (the leaves are then joined by
// true shortest paths).
double flatness(const MeshGeometry& geom, const std::vector<SurfacePoint>& c) {
  double poly = 0.0;
  for (size_t i = 1; i < c.size(); ++i) poly += glm::length(position(geom, c[i]) - position(geom, c[i - 1]));
  return poly - glm::length(position(geom, c.back()) - position(geom, c.front()));
}

// Adaptive samples; a glerp without a path sets `failure` and stops the subdivision there.
void subdivide(const MeshGeometry& geom, const std::vector<SurfacePoint>& c, double t0, double t1,
               int depth, double tol, const BezierOptions& opt, std::vector<Sample>& out,
               std::string& failure) {
  if (!failure.empty()) return;
  if (depth >= opt.max_depth || flatness(geom, c) <= tol) {
    out.push_back({t1, c.back()});
    return;
  }
  // de Casteljau at 1/2: the pyramid's left and right edges are the two halves' controls.
  std::vector<std::vector<SurfacePoint>> rows{c};
  while (rows.back().size() > 1) {
    const auto& r = rows.back();
    std::vector<SurfacePoint> next;
    for (size_t i = 0; i + 1 < r.size(); ++i) {
      GlerpResult g = glerp(geom, r[i], r[i + 1], 0.5, opt.path);
      if (g.path_failed) {
        failure = std::move(g.failure);
        return;
      }
      next.push_back(g.point);
    }
    rows.push_back(std::move(next));
  }
  std::vector<SurfacePoint> left, right;
  for (const auto& r : rows) left.push_back(r.front());
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) right.push_back(it->back());
  const double tm = 0.5 * (t0 + t1);
  subdivide(geom, left, t0, tm, depth + 1, tol, opt, out, failure);
  subdivide(geom, right, tm, t1, depth + 1, tol, opt, out, failure);
}

}  // namespace

GlerpResult eval_geodesic_bezier(const MeshGeometry& geom, std::span<const SurfacePoint> control,
                                 double t, const PathOptions& options) {
  check_control(control);
  GlerpResult r;
  r.point = control.front();
  if (!(t > 0.0)) return r;
  if (t >= 1.0) {
    r.point = control.back();
    return r;
  }
  std::vector<SurfacePoint> pts(control.begin(), control.end());
  while (pts.size() > 1) {
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
      GlerpResult g = glerp(geom, pts[i], pts[i + 1], t, options);
      if (g.path_failed) {
        g.point = control.front();
        return g;
      }
      pts[i] = g.point;
    }
    pts.pop_back();
  }
  r.point = pts.front();
  return r;
}

BezierResult geodesic_bezier(const MeshGeometry& geom, std::span<const SurfacePoint> control,
                             const BezierOptions& opt) {
  check_control(control);
  std::vector<Sample> samples{{0.0, control.front()}};
  std::string failure;  // a de Casteljau glerp without a path: the samples after it are unknown
  if (control.size() == 2) {
    samples.push_back({1.0, control.back()});
  } else if (opt.sampling == BezierSampling::Uniform) {
    if (opt.samples < 1) throw InputError("geodesic Bézier needs at least 1 sample interval");
    // de Casteljau's first row joins the same control points at every t: its shortest paths
    // are found once and each t reads its point off them (glerp's own point_along), which
    // is what eval_geodesic_bezier computes, with a third fewer searches for a cubic.
    std::vector<PathResult> first_row;
    for (size_t i = 0; i + 1 < control.size() && failure.empty(); ++i) {
      first_row.push_back(shortest_path(geom, control[i], control[i + 1], opt.path));
      if (!first_row.back().ok) failure = first_row.back().failure;
    }
    // The samples are independent of each other: they are found on all cores, then taken in
    // order up to the first that failed, as one loop over t would. An outline segment's few
    // samples stay one task; a placement curve span's many are taken one by one, so that the
    // core that finishes its span first helps with the other's.
    std::vector<GlerpResult> at(opt.samples + 1);
    const int grain = opt.samples >= 8 ? 1 : 4;
    if (failure.empty())
      tbb::parallel_for(tbb::blocked_range<int>(1, opt.samples, grain), [&](const tbb::blocked_range<int>& ks) {
        for (int k = ks.begin(); k != ks.end(); ++k) {
          const double t = static_cast<double>(k) / opt.samples;
          std::vector<SurfacePoint> pts;
          for (size_t i = 0; i < first_row.size(); ++i)
            pts.push_back(first_row[i].path.points.size() > 1 ? point_along(geom, first_row[i].path, t)
                                                               : control[i]);
          at[k] = eval_geodesic_bezier(geom, pts, t, opt.path);
        }
      });
    for (int k = 1; k <= opt.samples && failure.empty(); ++k) {
      const double t = static_cast<double>(k) / opt.samples;
      if (k == opt.samples) {  // t = 1: the last control point, as eval_geodesic_bezier gives
        samples.push_back({t, control.back()});
        break;
      }
      if (at[k].path_failed) {
        failure = std::move(at[k].failure);
        break;
      }
      samples.push_back({t, at[k].point});
    }
  } else {
    std::vector<SurfacePoint> c(control.begin(), control.end());
    double poly = 0.0;
    for (size_t i = 1; i < c.size(); ++i) poly += glm::length(position(geom, c[i]) - position(geom, c[i - 1]));
    const double tol = std::max(opt.edge_tolerance * geom.mean_edge_length, opt.size_tolerance * poly);
    subdivide(geom, c, 0.0, 1.0, 0, tol, opt, samples, failure);
  }
  BezierResult r;
  r.path.points.push_back(samples.front().p);
  r.sample_indices.push_back(0);
  r.sample_params.push_back(0.0);
  if (!failure.empty()) {
    r.ok = false;
    r.failure = std::move(failure);
  }
  for (size_t i = 1; i < samples.size(); ++i) {
    const PathResult p = shortest_path(geom, r.path.points.back(), samples[i].p, opt.path);
    if (!p.ok) {
      r.ok = false;
      r.failure = p.failure;
      break;
    }
    if (p.path.points.size() >= 2) {
      // The joining path's first point is the previous sample in the face its first
      // segment lies in: replace, so each segment lies in its start point's face.
      r.path.points.back() = p.path.points.front();
      r.path.points.insert(r.path.points.end(), p.path.points.begin() + 1, p.path.points.end());
    }
    r.sample_indices.push_back(static_cast<int>(r.path.points.size()) - 1);
    r.sample_params.push_back(samples[i].t);
  }
  return r;
}

}  // namespace geotext
