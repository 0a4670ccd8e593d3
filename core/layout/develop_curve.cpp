// The developed placement curve; see develop_curve.h.
#include "core/layout/develop_curve.h"

#include <algorithm>
#include <cmath>

#include "core/base/errors.h"
#include "core/geodesic/trace_geodesic.h"

namespace geotext {
namespace {

Vec2 unit(double a) { return Vec2(std::cos(a), std::sin(a)); }
Vec2 rotate(Vec2 v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return Vec2(c * v.x - s * v.y, s * v.x + c * v.y);
}

// The segment eval_curve uses at s in [0, length]: the last one starting at or before s,
// moved off zero-length segments.
int segment_at(const CurveDevelopment& dev, double s) {
  const int count = static_cast<int>(dev.start.size());
  int i = static_cast<int>(std::upper_bound(dev.arc.begin(), dev.arc.end(), s) - dev.arc.begin()) - 1;
  i = std::clamp(i, 0, count - 1);
  while (i > 0 && dev.arc[i + 1] - dev.arc[i] <= 0.0) --i;
  while (i + 1 < count && dev.arc[i + 1] - dev.arc[i] <= 0.0) ++i;
  return i;
}

DevelopedFrame frame_on_segment(const CurveDevelopment& dev, int i, double s) {
  DevelopedFrame f;
  f.T = unit(dev.angle[i]);
  f.N = Vec2(-f.T.y, f.T.x);
  f.position = dev.start[i] + f.T * (s - dev.arc[i]);
  return f;
}

// The turning within one loop: linear between breakpoints, constant beyond them.
double turning_in_loop(const CurveTurning& t, double s) {
  if (s <= t.s.front()) return t.theta.front();
  if (s >= t.s.back()) return t.theta.back();
  const size_t k = size_t(std::upper_bound(t.s.begin(), t.s.end(), s) - t.s.begin());
  const double u = (s - t.s[k - 1]) / (t.s[k] - t.s[k - 1]);
  return t.theta[k - 1] + u * (t.theta[k] - t.theta[k - 1]);
}

}  // namespace

CurveDevelopment develop_curve(const MeshGeometry& geom, const PlacementCurve& curve) {
  const int count = curve.segment_count();
  GEOTEXT_ASSERT(count >= 1, "develop_curve: empty curve");
  const int n = static_cast<int>(curve.path.points.size());
  CurveDevelopment dev;
  dev.arc = curve.arc;
  dev.length = curve.length;
  dev.closed = curve.closed;
  dev.start.resize(count);
  dev.angle.resize(count);

  // Each segment's face and direction in that face's frame (eval_curve's face choice).
  std::vector<int> face(count, -1);
  std::vector<Vec2> dir(count, Vec2(0.0));
  for (int i = 0; i < count; ++i) {
    const auto f = common_face(geom, curve.path.points[i], curve.path.points[(i + 1) % n]);
    GEOTEXT_ASSERT(f.has_value(), "develop_curve: consecutive curve samples share no face");
    face[i] = *f;
    dir[i] = to_face(geom, *f, curve.positions[(i + 1) % n] - curve.positions[i]);
  }
  // Signed turning from segment a into segment b (which starts where a ends, or after
  // zero-length segments there), positive toward N, the direction carried across edges and
  // around vertices as straightest geodesics carry it (the rule of the curve's kappa_g).
  auto turning = [&](int a, int b) {
    Vec2 din = dir[a];
    const SurfacePoint& at = curve.path.points[(a + 1) % n];
    if (face[a] != face[b]) {
      if (!face_contains(geom, face[b], at)) return 0.0;
      din = direction_in_face(geom, point_in_face(geom, face[a], at), face[a], din, face[b]);
    }
    const Vec2 dout = dir[b];
    return std::atan2(din.x * dout.y - din.y * dout.x, glm::dot(din, dout));
  };
  auto nonzero = [&](int i) { return glm::length(dir[i]) > 0.0; };

  Vec2 p(0.0);
  double a = 0.0;
  int last = -1;  // the last segment with a length
  for (int i = 0; i < count; ++i) {
    if (nonzero(i)) {
      if (last >= 0) a += turning(last, i);
      last = i;
    }
    dev.start[i] = p;
    dev.angle[i] = a;
    p += unit(a) * (curve.arc[i + 1] - curve.arc[i]);
  }
  if (dev.closed) {
    int first = 0;
    while (first < count && !nonzero(first)) ++first;
    double end_angle = a;
    if (last >= 0 && first < count) end_angle += turning(last, first);
    dev.loop_end = p;
    dev.loop_turn = end_angle - dev.angle[0];
  }
  return dev;
}

Vec2 apply_loops(const CurveDevelopment& dev, Vec2 p, int loops) {
  if (!dev.closed) return p;
  for (; loops > 0; --loops) p = dev.loop_end + rotate(p - dev.start[0], dev.loop_turn);
  for (; loops < 0; ++loops) p = dev.start[0] + rotate(p - dev.loop_end, -dev.loop_turn);
  return p;
}

DevelopedFrame developed_frame(const CurveDevelopment& dev, double s) {
  if (dev.closed) {
    // The loop and the arc length within it, as eval_curve wraps s.
    double u = std::fmod(s, dev.length);
    if (u < 0) u += dev.length;
    const int loops = static_cast<int>(std::lround((s - u) / dev.length));
    DevelopedFrame f = frame_on_segment(dev, segment_at(dev, u), u);
    if (loops != 0) {
      f.position = apply_loops(dev, f.position, loops);
      f.T = rotate(f.T, loops * dev.loop_turn);
      f.N = Vec2(-f.T.y, f.T.x);
    }
    return f;
  }
  if (s < 0.0) {
    DevelopedFrame f = frame_on_segment(dev, segment_at(dev, 0.0), 0.0);
    f.position += f.T * s;
    return f;
  }
  if (s > dev.length) {
    DevelopedFrame f = frame_on_segment(dev, segment_at(dev, dev.length), dev.length);
    f.position += f.T * (s - dev.length);
    return f;
  }
  return frame_on_segment(dev, segment_at(dev, s), s);
}

CurveTurning curve_turning(const CurveDevelopment& dev) {
  CurveTurning t;
  t.length = dev.length;
  t.loop_turn = dev.loop_turn;
  t.closed = dev.closed;
  const int count = static_cast<int>(dev.angle.size());
  // The tangent angle at the midpoint of every segment with a length.
  for (int i = 0; i < count; ++i)
    if (dev.arc[i + 1] > dev.arc[i]) {
      t.s.push_back(0.5 * (dev.arc[i] + dev.arc[i + 1]));
      t.theta.push_back(dev.angle[i]);
    }
  if (t.s.empty()) {
    t.s.push_back(0.0);
    t.theta.push_back(count ? dev.angle[0] : 0.0);
  }
  if (dev.closed) {
    // One loop from s = 0 to s = length: the angle across the seam runs from the last
    // midpoint to the first one a loop later (loop_turn further on).
    const double first_s = t.s.front() + dev.length, first_theta = t.theta.front() + dev.loop_turn;
    const double last_s = t.s.back(), last_theta = t.theta.back();
    const double u = first_s > last_s ? (dev.length - last_s) / (first_s - last_s) : 0.0;
    const double seam_theta = last_theta + u * (first_theta - last_theta);
    t.s.insert(t.s.begin(), 0.0);
    t.theta.insert(t.theta.begin(), seam_theta - dev.loop_turn);
    t.s.push_back(dev.length);
    t.theta.push_back(seam_theta);
  }
  const double theta0 = t.theta.front();
  for (double& a : t.theta) a -= theta0;
  return t;
}

double turning_at(const CurveTurning& t, double s) {
  if (t.closed && t.length > 0.0) {
    const double loops = std::floor(s / t.length);
    return loops * t.loop_turn + turning_in_loop(t, s - loops * t.length);
  }
  return turning_in_loop(t, s);
}

double parallel_arc(const CurveParallel& p, double s) { return s - p.offset * turning_at(*p.turning, s); }

double parallel_inverse(const CurveParallel& p, double sigma) {
  const CurveTurning& t = *p.turning;
  auto sigma_at = [&](size_t k) { return t.s[k] - p.offset * t.theta[k]; };
  double loops = 0.0;
  const double loop_sigma = t.length - p.offset * t.loop_turn;
  if (t.closed && t.length > 0.0 && loop_sigma > 0.0) {
    loops = std::floor(sigma / loop_sigma);
    sigma -= loops * loop_sigma;
  }
  const size_t n = t.s.size();
  double s;
  if (sigma <= sigma_at(0)) {
    s = t.s[0] + (sigma - sigma_at(0));
  } else if (sigma >= sigma_at(n - 1)) {
    s = t.s[n - 1] + (sigma - sigma_at(n - 1));
  } else {
    // The first breakpoint past sigma. sigma increases along a parallel without cusps; past
    // a cusp this finds one of the places, and the layout's fold test judges the glyph there.
    size_t lo = 0, hi = n - 1;  // sigma_at(lo) < sigma < sigma_at(hi)
    while (hi - lo > 1) {
      const size_t mid = (lo + hi) / 2;
      (sigma_at(mid) > sigma ? hi : lo) = mid;
    }
    const double d = sigma_at(hi) - sigma_at(lo);
    const double u = d > 0.0 ? (sigma - sigma_at(lo)) / d : 0.0;
    s = t.s[lo] + u * (t.s[hi] - t.s[lo]);
  }
  return loops * t.length + s;
}

double along_parallel(const CurveParallel* p, double s, double x) {
  if (!p || p->offset == 0.0) return s + x;
  return parallel_inverse(*p, parallel_arc(*p, s) + x);
}

}  // namespace geotext
