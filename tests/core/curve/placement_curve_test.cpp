// Placement curve: analytic answers on the plane and the prism cylinder, C1 joints and
// frames on the sphere, input errors.
#include "core/curve/placement_curve.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <numbers>

#include "core/base/errors.h"
#include "core/mesh/make_shapes.h"
#include "tests/core/curve/curve_test_util.h"
#include "tests/support/exact_sphere.h"

namespace geotext {
namespace {

using test::surface_points;

// The planar centripetal Catmull-Rom the geodesic one must reduce to: the same knots,
// tangents and Bézier control points, sampled uniformly per span.
std::vector<Vec2> planar_catmull_rom(const std::vector<Vec2>& P, bool closed, int N, double alpha) {
  const int m = static_cast<int>(P.size());
  const int spans = closed ? m : m - 1;
  std::vector<double> delta(spans);
  for (int i = 0; i < spans; ++i) delta[i] = std::pow(glm::length(P[(i + 1) % m] - P[i]), alpha);
  std::vector<Vec2> tan(m);
  for (int i = 0; i < m; ++i) {
    const bool prev = closed || i > 0, next = closed || i < m - 1;
    const Vec2 f = P[(i + 1) % m] - P[i], b = P[(i - 1 + m) % m] - P[i];
    if (prev && next) {
      const double d0 = delta[(i - 1 + spans) % spans], d1 = delta[i % spans];
      tan[i] = f * (d0 / (d1 * (d0 + d1))) - b * (d1 / (d0 * (d0 + d1)));
    } else if (next) {
      tan[i] = f / delta[i];
    } else {
      tan[i] = -b / delta[i - 1];
    }
  }
  std::vector<Vec2> out;
  for (int i = 0; i < spans; ++i) {
    const int j = (i + 1) % m;
    const Vec2 c[4] = {P[i], P[i] + tan[i] * (delta[i] / 3), P[j] - tan[j] * (delta[i] / 3), P[j]};
    for (int k = (i == 0 ? 0 : 1); k <= N; ++k) {
      const double t = static_cast<double>(k) / N, u = 1 - t;
      out.push_back(c[0] * (u * u * u) + c[1] * (3 * u * u * t) + c[2] * (3 * u * t * t) + c[3] * (t * t * t));
    }
  }
  if (closed) out.pop_back();
  return out;
}

TEST(PlacementCurve, PlaneCatmullRomEqualsPlanar) {
  for (double jitter : {0.0, 0.3}) {
    const Mesh mesh = make_plane({.size_x = 4, .size_y = 3, .res_x = 24, .res_y = 18, .jitter = jitter, .seed = 7});
    const MeshGeometry g = make_mesh_geometry(mesh);
    const std::vector<Vec2> P = {{-1.6, -1.0}, {-0.55, 0.83}, {0.61, -0.37}, {1.52, 1.04}};
    for (bool closed : {false, true}) {
      std::vector<Vec3> P3;
      for (auto p : P) P3.emplace_back(p.x, p.y, 0.0);
      CurveOptions opt;
      opt.closed = closed;
      opt.samples_per_span = 8;
      const PlacementCurve c = make_placement_curve(g, surface_points(g, P3), opt);
      const std::vector<Vec2> ref = planar_catmull_rom(P, closed, 8, 0.5);
      ASSERT_EQ(c.leaves.size(), ref.size());
      for (size_t k = 0; k < ref.size(); ++k) {
        const Vec3 q = c.positions[c.leaves[k]];
        EXPECT_NEAR(q.x, ref[k].x, 1e-9 * 4) << "leaf " << k << " jitter " << jitter << " closed " << closed;
        EXPECT_NEAR(q.y, ref[k].y, 1e-9 * 4) << "leaf " << k;
        EXPECT_NEAR(q.z, 0.0, 1e-12);
      }
      double len = 0;
      for (size_t k = 0; k + 1 < ref.size(); ++k) len += glm::length(ref[k + 1] - ref[k]);
      if (closed) len += glm::length(ref.front() - ref.back());
      EXPECT_NEAR(c.length, len, 1e-9 * len);
      test::expect_connected(g, c.path);
    }
  }
}

TEST(PlacementCurve, TwoPointsGiveTheGeodesicSegment) {
  const Mesh mesh = make_plane({.size_x = 2, .size_y = 2, .res_x = 9, .res_y = 7, .jitter = 0.25, .seed = 3});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const PlacementCurve c = make_placement_curve(g, surface_points(g, {{-0.8, -0.3, 0}, {0.7, 0.6, 0}}));
  EXPECT_NEAR(c.length, std::hypot(1.5, 0.9), 1e-12);
  for (double s : {0.0, 0.3, 1.0, c.length}) {
    const CurveFrame f = eval_curve(g, c, s);
    EXPECT_NEAR(f.T.x, 1.5 / c.length, 1e-12);
    EXPECT_NEAR(f.T.y, 0.9 / c.length, 1e-12);
    EXPECT_NEAR(f.kappa_g, 0.0, 1e-12);
    const Vec3 expect = Vec3(-0.8, -0.3, 0) + f.T * std::min(s, c.length);
    EXPECT_NEAR(glm::length(f.position - expect), 0.0, 1e-12);
  }
}

// The prism cylinder is intrinsically flat: a loop through points of one horizontal ring is
// that ring, and its length the perimeter of the n-gon, exactly.
TEST(PlacementCurve, PrismCylinderRingIsTheUnrolledLine) {
  const int n = 32;
  const Mesh mesh = make_cylinder({.radius = 1.5, .height = 2, .segments = n, .rings = 8, .capped = true});
  const MeshGeometry g = make_mesh_geometry(mesh);
  auto corner = [&](int k) {
    const double t = 2 * std::numbers::pi * k / n;
    return Vec3(1.5 * std::cos(t), 1.5 * std::sin(t), 0.9);
  };
  std::vector<Vec3> pts;
  for (int k : {0, 8, 16, 24}) pts.push_back(corner(k) * 0.7 + corner(k + 1) * 0.3);  // all at z = 0.9
  CurveOptions opt;
  opt.closed = true;
  const PlacementCurve c = make_placement_curve(g, surface_points(g, pts), opt);
  const double perimeter = n * 2 * 1.5 * std::sin(std::numbers::pi / n);
  EXPECT_NEAR(c.length, perimeter, 1e-9 * perimeter);
  for (const Vec3& q : c.positions) EXPECT_NEAR(q.z, 0.9, 1e-9);
  for (int i = 0; i < 50; ++i) {
    const CurveFrame f = eval_curve(g, c, c.length * i / 50.0);
    EXPECT_NEAR(f.kappa_g, 0.0, 1e-6);
    EXPECT_NEAR(f.T.z, 0.0, 1e-9);
    EXPECT_NEAR(f.N.z, 1.0, 1e-9);  // outward normal x horizontal tangent (CCW) = up
  }
  test::expect_connected(g, c.path);
}

TEST(PlacementCurve, FramesOrthonormalAndC1OnSphere) {
  const Mesh mesh = make_icosphere({.radius = 5, .subdivisions = 4});
  const MeshGeometry g = make_mesh_geometry(mesh);
  std::vector<Vec3> dirs = {{1, 0.2, 0.1}, {0.7, 0.7, 0.3}, {0.1, 1, -0.2}, {-0.6, 0.8, 0.2}, {-1, 0.1, 0.4}};
  std::vector<Vec3> pts;
  for (auto d : dirs) pts.push_back(glm::normalize(d) * 5.0);
  CurveOptions opt;
  opt.samples_per_span = 16;
  const PlacementCurve c = make_placement_curve(g, surface_points(g, pts), opt);
  test::expect_connected(g, c.path);
  for (int i = 0; i <= 200; ++i) {
    const CurveFrame f = eval_curve(g, c, c.length * i / 200.0);
    EXPECT_NEAR(glm::length(f.T), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(f.N), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(f.T, f.N), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(f.T, f.n), 0.0, 1e-9);
    EXPECT_NEAR(glm::length(glm::cross(f.T, f.N) - f.n), 0.0, 1e-9);
    EXPECT_TRUE(face_contains(g, f.point.face, f.point));
  }
  // C1: the turning at a joint is of the order of the turning at the leaves around it; a
  // tangent jump would concentrate a finite angle at one leaf (kappa ~ angle / leaf spacing).
  double kmax = 0;
  for (double k : c.leaf_kappa) kmax = std::max(kmax, std::abs(k));
  for (size_t j = 1; j + 1 < c.knots.size(); ++j) {
    const auto it = std::find(c.leaves.begin(), c.leaves.end(), c.knots[j]);
    ASSERT_NE(it, c.leaves.end());
    const size_t l = it - c.leaves.begin();
    const double around = std::max(std::abs(c.leaf_kappa[l - 1]), std::abs(c.leaf_kappa[l + 1]));
    EXPECT_LE(std::abs(c.leaf_kappa[l]), 1.5 * around + 0.02) << "joint " << j;
  }
  EXPECT_LT(kmax, 2.0);  // a smooth curve on a sphere of radius 5: no spikes anywhere
}

// The same centripetal Catmull-Rom on the exact sphere: tangents from the exact log maps
// to the neighbours, inner control points by the exact exponential map, de Casteljau with
// great-circle interpolation. Leaves in the order make_placement_curve makes them.
std::vector<Vec3> spherical_catmull_rom(double R, const std::vector<Vec3>& P, int N, double alpha) {
  using test::sphere_exp;
  using test::sphere_log;
  const int m = static_cast<int>(P.size());
  std::vector<double> delta(m - 1);
  for (int i = 0; i + 1 < m; ++i) delta[i] = std::pow(glm::length(sphere_log(R, P[i], P[i + 1])), alpha);
  std::vector<Vec3> tan(m);
  for (int i = 0; i < m; ++i) {
    if (i > 0 && i + 1 < m) {
      const double d0 = delta[i - 1], d1 = delta[i];
      tan[i] = sphere_log(R, P[i], P[i + 1]) * (d0 / (d1 * (d0 + d1))) - sphere_log(R, P[i], P[i - 1]) * (d1 / (d0 * (d0 + d1)));
    } else if (i == 0) {
      tan[i] = sphere_log(R, P[0], P[1]) / delta[0];
    } else {
      tan[i] = -sphere_log(R, P[i], P[i - 1]) / delta[i - 1];
    }
  }
  std::vector<Vec3> out;
  for (int i = 0; i + 1 < m; ++i) {
    const std::vector<Vec3> c = {P[i], sphere_exp(R, P[i], tan[i] * (delta[i] / 3)),
                                 sphere_exp(R, P[i + 1], -tan[i + 1] * (delta[i] / 3)), P[i + 1]};
    for (int k = (i == 0 ? 0 : 1); k <= N; ++k) out.push_back(test::sphere_bezier(R, c, static_cast<double>(k) / N));
  }
  return out;
}

TEST(PlacementCurve, SphereSplineConvergesToTheExactSphericalSpline) {
  const double R = 5;
  const std::vector<Vec3> dirs = {{1, 0.2, 0.1}, {0.7, 0.7, 0.3}, {0.1, 1, -0.2}, {-0.6, 0.8, 0.2}, {-1, 0.1, 0.4}};
  std::vector<double> errors;
  for (int level : {3, 4, 5, 6}) {
    const MeshGeometry g = make_mesh_geometry(make_icosphere({.radius = R, .subdivisions = level}));
    std::vector<Vec3> pts;
    for (auto d : dirs) pts.push_back(glm::normalize(d) * R);
    const std::vector<SurfacePoint> sp = surface_points(g, pts);
    CurveOptions opt;
    opt.samples_per_span = 8;
    const PlacementCurve c = make_placement_curve(g, sp, opt);
    std::vector<Vec3> knots;
    for (const auto& p : sp) knots.push_back(test::onto_sphere(R, position(g, p)));
    const std::vector<Vec3> ref = spherical_catmull_rom(R, knots, 8, 0.5);
    ASSERT_EQ(c.leaves.size(), ref.size());
    double worst = 0;
    for (size_t k = 0; k < ref.size(); ++k) worst = std::max(worst, glm::length(c.positions[c.leaves[k]] - ref[k]));
    errors.push_back(worst);
  }
  RecordProperty("errors", std::to_string(errors[0]) + " " + std::to_string(errors[1]) + " " + std::to_string(errors[2]) +
                               " " + std::to_string(errors[3]));
  for (size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], 0.5 * errors[i - 1]) << "level " << i + 3;
  EXPECT_LT(errors.back(), 2e-4 * R);
}

// A Bézier control point whose exponential map would leave the mesh stops at the boundary:
// the curve still joins its points, and says so instead of bending quietly.
// The spans and their samples are found on all cores, each in its own slot: the curve is
// the same, point for point, on one thread.
TEST(PlacementCurve, TheSameCurveOnOneThreadAsOnAll) {
  const Mesh mesh = make_icosphere({.radius = 5, .subdivisions = 4});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const auto pts = surface_points(g, {{5, 0, 0}, {3.5, 3.5, 0.5}, {0, 5, 1}, {-3, 3.5, 2.2}});
  CurveOptions opt;
  const PlacementCurve all = make_placement_curve(g, pts, opt);
  PlacementCurve one;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = make_placement_curve(g, pts, opt);
  }
  ASSERT_EQ(all.path.points.size(), one.path.points.size());
  for (size_t i = 0; i < all.path.points.size(); ++i) {
    EXPECT_EQ(all.path.points[i].face, one.path.points[i].face) << i;
    EXPECT_EQ(all.path.points[i].bary, one.path.points[i].bary) << i;
  }
  EXPECT_EQ(all.knots, one.knots);
  EXPECT_EQ(all.leaves, one.leaves);
  EXPECT_EQ(all.arc, one.arc);
}

TEST(PlacementCurve, ControlPointPastTheBoundaryIsReported) {
  const Mesh mesh = make_plane({.size_x = 4, .size_y = 3, .res_x = 24, .res_y = 18});
  const MeshGeometry g = make_mesh_geometry(mesh);
  for (double dy : {0.0, -0.9}) {
    const std::vector<Vec2> P = {{-1.6, -0.5 + dy}, {0.0, 1.4 + dy}, {1.6, 1.45 + dy}};
    // The planar centripetal spline's first inner control point of span 1 to 2.
    const double d0 = std::sqrt(glm::length(P[1] - P[0])), d1 = std::sqrt(glm::length(P[2] - P[1]));
    const Vec2 tan = (P[2] - P[1]) * (d0 / (d1 * (d0 + d1))) - (P[0] - P[1]) * (d1 / (d0 * (d0 + d1)));
    const Vec2 ctrl = P[1] + tan * (d1 / 3);
    const bool outside = ctrl.y > 1.5;
    ASSERT_EQ(outside, dy == 0.0) << "fixture: control point at y = " << ctrl.y;
    std::vector<Vec3> P3;
    for (auto p : P) P3.emplace_back(p.x, p.y, 0.0);
    const PlacementCurve c = make_placement_curve(g, surface_points(g, P3));
    test::expect_connected(g, c.path);
    if (!outside) {
      EXPECT_TRUE(c.warnings.empty()) << c.warnings.front();
      continue;
    }
    ASSERT_EQ(c.warnings.size(), 1u);
    EXPECT_NE(c.warnings[0].find("point 1"), std::string::npos) << c.warnings[0];
    EXPECT_NE(c.warnings[0].find("boundary"), std::string::npos) << c.warnings[0];
    for (const Vec3& q : c.positions) EXPECT_LE(q.y, 1.5 + 1e-12);
  }
}

TEST(PlacementCurve, InputErrors) {
  const Mesh mesh = make_plane({.size_x = 2, .size_y = 2, .res_x = 4, .res_y = 4});
  const MeshGeometry g = make_mesh_geometry(mesh);
  EXPECT_THROW(make_placement_curve(g, surface_points(g, {{0, 0, 0}})), InputError);
  try {
    make_placement_curve(g, surface_points(g, {{0, 0, 0}, {0.5, 0.1, 0}, {0.5, 0.1, 0}, {0.7, 0.4, 0}}));
    FAIL() << "coincident points accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("points 1 and 2"), std::string::npos) << e.what();
  }
  CurveOptions closed;
  closed.closed = true;
  EXPECT_THROW(make_placement_curve(g, surface_points(g, {{0, 0, 0}, {0.5, 0, 0}}), closed), InputError);
}

}  // namespace
}  // namespace geotext
