// The developed placement curve: on a plane it is the curve itself (a rigid motion of it);
// on the prism cylinder a ring develops into a straight segment of the n-gon's perimeter;
// round a closed loop the development turns by 2π minus the angle defects the loop
// encloses (discrete Gauss-Bonnet), which on a pyramid cone is the apex's angle sum.
#include "core/layout/develop_curve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

#include "core/mesh/make_shapes.h"
#include "tests/core/curve/curve_test_util.h"

namespace geotext {
namespace {

using test::surface_points;
constexpr double kPi = std::numbers::pi;

// The rigid motion taking developed frame a to world frame (origin, T) in the plane z = 0.
Vec2 to_plane(const DevelopedFrame& a, Vec2 origin, Vec2 T, Vec2 p) {
  const Vec2 d = p - a.position;
  const double x = glm::dot(d, a.T), y = glm::dot(d, a.N);
  return origin + T * x + Vec2(-T.y, T.x) * y;
}

TEST(DevelopCurve, PlaneCurveDevelopsIntoItself) {
  const Mesh mesh = make_plane({.size_x = 6, .size_y = 6, .res_x = 30, .res_y = 30, .jitter = 0.3, .seed = 4});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const PlacementCurve c =
      make_placement_curve(g, surface_points(g, {{-2, -1, 0}, {-0.5, 1.2, 0}, {0.8, -0.6, 0}, {2.1, 1.4, 0}}));
  const CurveDevelopment dev = develop_curve(g, c);
  const CurveFrame f0 = eval_curve(g, c, 0.0);
  const DevelopedFrame d0 = developed_frame(dev, 0.0);
  const Vec2 o(f0.position.x, f0.position.y), T(f0.T.x, f0.T.y);
  for (int i = 0; i <= 400; ++i) {
    const double s = c.length * i / 400.0;
    const CurveFrame f = eval_curve(g, c, s);
    const DevelopedFrame d = developed_frame(dev, s);
    EXPECT_LT(glm::length(to_plane(d0, o, T, d.position) - Vec2(f.position.x, f.position.y)), 1e-12) << "s " << s;
    EXPECT_LT(glm::length(to_plane(d0, o, T, d.position + d.T) - to_plane(d0, o, T, d.position) - Vec2(f.T.x, f.T.y)),
              1e-12);
    EXPECT_NEAR(glm::length(d.T), 1.0, 1e-15);
    EXPECT_NEAR(glm::dot(d.T, d.N), 0.0, 1e-15);
    EXPECT_NEAR(d.T.x * d.N.y - d.T.y * d.N.x, 1.0, 1e-15);  // N is T turned +90°
  }
  // Beyond the ends an open curve goes on straight along its end tangents.
  const DevelopedFrame e = developed_frame(dev, c.length), past = developed_frame(dev, c.length + 0.7);
  EXPECT_LT(glm::length(past.position - (e.position + e.T * 0.7)), 1e-12);
  EXPECT_LT(glm::length(past.T - e.T), 1e-15);
  const DevelopedFrame before = developed_frame(dev, -0.4);
  EXPECT_LT(glm::length(before.position - (d0.position - d0.T * 0.4)), 1e-12);
}

TEST(DevelopCurve, PrismRingDevelopsIntoTheUnrolledPerimeter) {
  const int n = 40;
  const double R = 0.3;
  const Mesh mesh = make_cylinder({.radius = R, .height = 2, .segments = n, .rings = 9, .capped = false});
  const MeshGeometry g = make_mesh_geometry(mesh);
  auto corner = [&](int k) {
    const double t = 2 * kPi * k / n;
    return Vec3(R * std::cos(t), R * std::sin(t), 0.0);
  };
  std::vector<Vec3> pts;
  for (int k : {0, 10, 20, 30}) pts.push_back(corner(k) * 0.6 + corner(k + 1) * 0.4 + Vec3(0, 0, 1.07));
  CurveOptions co;
  co.closed = true;
  const PlacementCurve c = make_placement_curve(g, surface_points(g, pts), co);
  const double perimeter = n * 2 * R * std::sin(kPi / n);
  ASSERT_NEAR(c.length, perimeter, 1e-12);
  const CurveDevelopment dev = develop_curve(g, c);
  const DevelopedFrame d0 = developed_frame(dev, 0.0);
  for (int i = -200; i <= 600; ++i) {  // two loops ahead and one behind
    const double s = c.length * i / 200.0;
    const DevelopedFrame d = developed_frame(dev, s);
    EXPECT_LT(glm::length(d.position - (d0.position + d0.T * s)), 1e-12) << "s " << s;
    EXPECT_LT(glm::length(d.T - d0.T), 1e-12);
  }
  EXPECT_NEAR(dev.loop_turn, 0.0, 1e-13);
  EXPECT_NEAR(glm::length(dev.loop_end - dev.start[0]), perimeter, 1e-12);
}

// Angle defects 2π - Θv of the vertices on the N side of a closed curve (the side `inside`
// picks), which must not pass through a vertex.
double enclosed_defect(const MeshGeometry& g, const std::function<bool(Vec3)>& inside) {
  double k = 0;
  for (int v = 0; v < g.num_vertices; ++v)
    if (inside(g.positions[v]) && !g.vertex_on_boundary[v]) k += 2 * kPi - g.angle_sum[v];
  return k;
}

TEST(DevelopCurve, LoopTurnIsGaussBonnetOnTheSphereAndTheCone) {
  {
    const Mesh mesh = make_icosphere({.radius = 2, .subdivisions = 4});
    const MeshGeometry g = make_mesh_geometry(mesh);
    // Counter-clockwise seen from +z at height h: N points up, so the cap above is
    // enclosed. The first height whose curve passes no vertex (none in its band of z).
    std::optional<PlacementCurve> found;
    double zhi = 0;
    for (double h = 1.1; h < 1.3 && !found; h += 0.01) {
      std::vector<Vec3> pts;
      for (int k = 0; k < 7; ++k) {
        const double a = 2 * kPi * (k + 0.3) / 7, r = std::sqrt(4 - h * h);
        pts.push_back(Vec3(r * std::cos(a), r * std::sin(a), h));
      }
      CurveOptions co;
      co.closed = true;
      PlacementCurve c = make_placement_curve(g, surface_points(g, pts), co);
      double zlo = 1e9;
      zhi = -1e9;
      for (const Vec3& p : c.positions) zlo = std::min(zlo, p.z), zhi = std::max(zhi, p.z);
      bool clear = true;
      for (const Vec3& p : g.positions) clear = clear && !(p.z >= zlo - 1e-6 && p.z <= zhi + 1e-6);
      if (clear) found = std::move(c);
    }
    ASSERT_TRUE(found) << "no height between 1.1 and 1.3 whose curve misses every vertex";
    const PlacementCurve& c = *found;
    const CurveDevelopment dev = develop_curve(g, c);
    const double defect = enclosed_defect(g, [&](Vec3 p) { return p.z > zhi; });
    EXPECT_GT(defect, 0.5);  // the cap has real curvature to enclose
    EXPECT_NEAR(dev.loop_turn, 2 * kPi - defect, 1e-9);
  }
  {
    const int n = 9;
    const Mesh mesh = make_cone({.radius = 1, .height = 1.5, .segments = n, .rings = 6, .capped = true});
    const MeshGeometry g = make_mesh_geometry(mesh);
    std::vector<Vec3> pts;
    for (int k = 0; k < 5; ++k) {
      const double a = 2 * kPi * (k + 0.2) / 5, r = 1.0 - 0.6 / 1.5;  // at z = 0.6 on the side
      pts.push_back(Vec3(r * std::cos(a) * 0.95, r * std::sin(a) * 0.95, 0.6));
    }
    CurveOptions co;
    co.closed = true;
    const PlacementCurve c = make_placement_curve(g, surface_points(g, pts), co);
    const CurveDevelopment dev = develop_curve(g, c);
    // Only the apex is curved above the curve; each side face is an isosceles triangle of
    // apex angle 2 atan(half side / slant height).
    const double half_side = std::sin(kPi / n), apothem = std::cos(kPi / n);
    const double apex_sum = n * 2 * std::atan(half_side / std::hypot(apothem, 1.5));
    EXPECT_NEAR(enclosed_defect(g, [](Vec3 p) { return p.z > 1.2; }), 2 * kPi - apex_sum, 1e-9);
    EXPECT_NEAR(dev.loop_turn, apex_sum, 1e-9);
    // A frame one loop on is the loop motion of the frame here.
    for (double s : {0.1, 1.0, 2.3}) {
      const DevelopedFrame a = developed_frame(dev, s), b = developed_frame(dev, s + c.length);
      EXPECT_LT(glm::length(apply_loops(dev, a.position, 1) - b.position), 1e-12);
      EXPECT_LT(glm::length(apply_loops(dev, b.position, -1) - a.position), 1e-12);
      EXPECT_NEAR(std::atan2(a.T.x * b.T.y - a.T.y * b.T.x, glm::dot(a.T, b.T)),
                  std::remainder(apex_sum, 2 * kPi), 1e-9);
    }
  }
}

}  // namespace
}  // namespace geotext
