#include "core/geodesic/trace_geodesic.h"

#include "tests/core/geodesic/geodesic_test_util.h"

namespace geotext {
namespace {

using test::kPi;

Vec2 dir_angle(double a) { return {std::cos(a), std::sin(a)}; }

// Straight lines on a plane in three triangulations; the face frames of the plane all
// have n = +z, so a world direction (dx, dy, 0) converts with to_face.
void check_plane_traces(const Mesh& mesh, int trials, unsigned seed) {
  const MeshGeometry g = make_mesh_geometry(mesh);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ang(0.0, 2 * kPi), pos(-0.3, 0.3), len(0.0, 0.5);
  for (int i = 0; i < trials; ++i) {
    const Vec3 p0(pos(rng), pos(rng), 0.0);
    const SurfacePoint start = test::locate(g, p0);
    const Vec3 d3(std::cos(ang(rng)), 0.0, 0.0);
    const double a = ang(rng);
    const Vec3 dir(std::cos(a), std::sin(a), 0.0);
    (void)d3;
    const double L = len(rng) * 0.4;
    const TraceResult r = trace_geodesic(g, start, to_face(g, start.face, dir), L);
    const Vec3 expect = position(g, start) + L * dir;
    EXPECT_FALSE(r.hit_boundary);
    EXPECT_LT(glm::length(position(g, r.end) - expect), 1e-9 * std::max(L, 1e-3)) << "trial " << i;
    EXPECT_NEAR(r.length_traced, L, 1e-12);
    EXPECT_LT(glm::length(r.end_direction_world - dir), 1e-9);
    test::expect_valid_path(g, r.path);
  }
}

TEST(TraceGeodesic, PlaneRegularRandomAndSliverTriangulations) {
  check_plane_traces(make_plane({.size_x = 1, .size_y = 1, .res_x = 16, .res_y = 16}), 300, 1);
  check_plane_traces(make_plane({.size_x = 1, .size_y = 1, .res_x = 20, .res_y = 20, .jitter = 0.35, .seed = 7}), 300, 2);
  // Slivers: 200 x 2 cells of a unit square are 1:100 triangles.
  check_plane_traces(make_plane({.size_x = 1, .size_y = 1, .res_x = 200, .res_y = 2}), 300, 3);
}

TEST(TraceGeodesic, PlaneAlongEdgesAndThroughVertices) {
  const MeshGeometry g = make_mesh_geometry(make_plane({.size_x = 2, .size_y = 2, .res_x = 10, .res_y = 10}));
  // From a vertex along the grid lines and the quad diagonals: every step hits vertices.
  const SurfacePoint v = test::locate(g, Vec3(0.0, 0.0, 0.0));
  ASSERT_EQ(v.kind, SurfacePointKind::Vertex);
  for (double a : {0.0, kPi / 4, kPi / 2, kPi, 5 * kPi / 4, 3 * kPi / 2, -kPi / 2}) {
    const Vec3 dir(std::cos(a), std::sin(a), 0.0);
    const double L = 0.9;
    const TraceResult r = trace_geodesic(g, v, to_face(g, v.face, dir), L);
    EXPECT_LT(glm::length(position(g, r.end) - L * dir), 1e-9)
        << "angle " << a;
    test::expect_valid_path(g, r.path);
  }
  // From an interior point straight through a row of vertices (y = 0.2 is a grid line).
  const SurfacePoint p = test::locate(g, Vec3(-0.95, 0.2, 0.0));
  ASSERT_EQ(p.kind, SurfacePointKind::Edge);
  const TraceResult r = trace_geodesic(g, p, to_face(g, p.face, Vec3(1, 0, 0)), 1.7);
  EXPECT_LT(glm::length(position(g, r.end) - Vec3(0.75, 0.2, 0.0)), 1e-9);
  int vertices = 0;
  for (const auto& q : r.path.points) vertices += q.kind == SurfacePointKind::Vertex;
  EXPECT_GE(vertices, 8);
  // Through a vertex at an oblique angle.
  const SurfacePoint q = test::locate(g, Vec3(-0.5, -0.5, 0.0) - 0.3 * Vec3(std::cos(0.3), std::sin(0.3), 0));
  const TraceResult r2 = trace_geodesic(g, q, to_face(g, q.face, Vec3(std::cos(0.3), std::sin(0.3), 0)), 0.9);
  EXPECT_LT(glm::length(position(g, r2.end) - (Vec3(-0.5, -0.5, 0) + 0.6 * Vec3(std::cos(0.3), std::sin(0.3), 0))), 1e-9);
}

TEST(TraceGeodesic, StopsAtBoundaryWithRemainingLength) {
  const MeshGeometry g = make_mesh_geometry(make_plane({.size_x = 1, .size_y = 1, .res_x = 7, .res_y = 5, .jitter = 0.3}));
  const SurfacePoint p = test::locate(g, Vec3(0.1, 0.05, 0.0));
  const Vec3 dir = glm::normalize(Vec3(1.0, 0.4, 0.0));
  const TraceResult r = trace_geodesic(g, p, to_face(g, p.face, dir), 2.0);
  EXPECT_TRUE(r.hit_boundary);
  const double to_edge = 0.4 / dir.x;  // reaches x = 0.5
  EXPECT_NEAR(r.length_traced, to_edge, 1e-12);
  EXPECT_NEAR(r.remaining_length, 2.0 - to_edge, 1e-12);
  EXPECT_NEAR(position(g, r.end).x, 0.5, 1e-12);
  EXPECT_NE(r.end.kind, SurfacePointKind::Face);
  test::expect_valid_path(g, r.path);
  // A trace starting on the boundary pointing out stops at once.
  const SurfacePoint e = r.end;
  const TraceResult out = trace_geodesic(g, e, to_face(g, e.face, Vec3(1, 0, 0)), 1.0);
  EXPECT_TRUE(out.hit_boundary);
  EXPECT_EQ(out.length_traced, 0.0);
}

TEST(TraceGeodesic, PrismCylinderIsAStraightLineInTheUnrolledStrip) {
  const int n = 12;
  const test::PrismUnroll un{1.0, n};
  const MeshGeometry g = make_mesh_geometry(make_cylinder({.radius = 1, .height = 2, .segments = n, .rings = 6, .capped = false}));
  for (double slope : {0.05, 0.1, -0.07}) {
    const double u0 = 0.37, z0 = slope > 0 ? 0.2 : 1.8;
    const SurfacePoint p = test::locate(g, un.roll(u0, z0));
    const Vec3 dir = std::sqrt(1 - slope * slope) * un.u_axis(u0) + slope * Vec3(0, 0, 1);
    const double L = 2.5 * un.perimeter();  // wraps: a discrete helix
    const TraceResult r = trace_geodesic(g, p, to_face(g, p.face, dir), L);
    ASSERT_FALSE(r.hit_boundary);
    const Vec3 expect = un.roll(u0 + L * std::sqrt(1 - slope * slope), z0 + L * slope);
    EXPECT_LT(glm::length(position(g, r.end) - expect), 1e-9 * L) << "slope " << slope;
    test::expect_valid_path(g, r.path);
  }
}

// Intrinsic polar angle of a point on the side of a pyramid cone around its apex:
// sectors k (between base corners k, k+1) are flat triangles.
double cone_polar_angle(const MeshGeometry& g, int apex, int n, Vec3 p) {
  const Vec3 a = g.positions[apex];
  const double sector = g.angle_sum[apex] / n;
  double t = std::atan2(p.y, p.x);
  if (t < 0) t += 2 * kPi;
  const int k = std::min(n - 1, static_cast<int>(t / (2 * kPi / n)));
  const Vec3 ck(std::cos(2 * kPi * k / n), std::sin(2 * kPi * k / n), 0.0);
  const Vec3 u = glm::normalize(ck - a), w = p - a;
  return k * sector + std::atan2(glm::length(glm::cross(u, w)), glm::dot(u, w));
}

TEST(TraceGeodesic, RayAimedAtConeApexLeavesAtHalfTheAngleSum) {
  const int n = 6;
  const MeshGeometry g = make_mesh_geometry(make_cone({.radius = 1, .height = 1.5, .segments = n, .rings = 3, .capped = false}));
  int apex = -1;
  for (int v = 0; v < g.num_vertices; ++v)
    if (g.positions[v] == Vec3(0, 0, 1.5)) apex = v;
  ASSERT_GE(apex, 0);
  const double theta = g.angle_sum[apex];
  EXPECT_LT(theta, 2 * kPi);
  for (double t0 : {0.3, 1.1, 2.9}) {
    // A point on the side, then aim straight at the apex.
    const Vec3 base(std::cos(t0), std::sin(t0), 0.0);
    const SurfacePoint p = test::locate(g, g.positions[apex] + 0.8 * (0.97 * base + 0.0 * base - g.positions[apex]));
    const Vec3 pp = position(g, p);
    const Vec3 to_apex = g.positions[apex] - pp;
    const double extra = 0.4;
    const TraceResult r = trace_geodesic(g, p, to_face(g, p.face, to_apex), glm::length(to_apex) + extra);
    ASSERT_FALSE(r.hit_boundary);
    const Vec3 e = position(g, r.end);
    EXPECT_NEAR(glm::length(e - g.positions[apex]), extra, 1e-9);
    double diff = cone_polar_angle(g, apex, n, e) - cone_polar_angle(g, apex, n, pp);
    diff = std::fmod(diff + 2 * theta, theta);
    EXPECT_NEAR(diff, 0.5 * theta, 1e-9) << "start angle " << t0;
  }
}

TEST(TraceGeodesic, RayThroughCubeCornerSplitsThreeHalvesPi) {
  const MeshGeometry g = make_mesh_geometry(make_box({.size = {1, 1, 1}, .subdivisions = 3}));
  const Vec3 c(0.5, 0.5, 0.5);
  for (double beta : {0.2, 0.5, 0.7853981633974483}) {
    // Back ray at angle beta from the edge along -x (edge A), in the top face z = 0.5.
    const Vec3 uA(-1, 0, 0), uB(0, -1, 0), down(0, 0, -1);
    const Vec3 back = std::cos(beta) * uA + std::sin(beta) * uB;
    const SurfacePoint p = test::locate(g, c + 0.4 * back);
    const double extra = 0.3;
    const TraceResult r = trace_geodesic(g, p, to_face(g, p.face, -back), 0.4 + extra);
    // Theta = 3 pi / 2: leaves at 3 pi / 4 from the back ray on both sides, i.e. at
    // pi / 4 + beta past edge B, inside the side face y = 0.5... measured toward down.
    const double alpha = kPi / 4 + beta;
    const Vec3 expect = c + extra * (std::cos(alpha) * uB + std::sin(alpha) * down);
    const Vec3 e = position(g, r.end);
    // The side through A (x = 0.5 face) mirrors it; which one depends on beta < pi/4.
    const Vec3 mirror = c + extra * (std::cos(kPi / 4 + (kPi / 2 - beta)) * uA +
                                     std::sin(kPi / 4 + (kPi / 2 - beta)) * down);
    (void)mirror;
    EXPECT_LT(glm::length(e - expect), 1e-9) << "beta " << beta << " end " << e.x << "," << e.y << "," << e.z;
  }
}

TEST(TraceGeodesic, ZeroLengthAndStepLimit) {
  const MeshGeometry g = make_mesh_geometry(make_plane({.res_x = 4, .res_y = 4}));
  const SurfacePoint p = test::face_point(g, 5, Vec3(0.2, 0.3, 0.5));
  const TraceResult z = trace_geodesic(g, p, {1, 0}, 0.0);
  EXPECT_EQ(z.end.face, p.face);
  EXPECT_EQ(z.end.bary, p.bary);
  EXPECT_EQ(z.length_traced, 0.0);
  const TraceResult capped = trace_geodesic(g, p, dir_angle(0.3), 0.4, {.max_steps = 1});
  EXPECT_TRUE(capped.hit_step_limit);
  EXPECT_GT(capped.remaining_length, 0.0);
  EXPECT_THROW(trace_geodesic(g, p, {0, 0}, 1.0), AssertionError);
}

// Straightest geodesics on the icosphere converge to great circles faster than first order.
// Not quadratically: each row of vertices a trace passes turns it by a defect of order h^2
// whose sign depends on the side it passes, and these add up over the L/h rows like a random
// walk; measured, the mean error falls 3.0x to 3.6x per level (order 1.6 to 1.8). A first-
// order error (a direction or vertex rule off by O(h)) falls 2x per level and fails here.
TEST(TraceGeodesic, IcosphereEndPointsConvergeFasterThanFirstOrder) {
  // Great circle from a point in the direction d: p cos(L) + d sin(L) on the unit sphere.
  std::vector<double> err;
  for (int level = 2; level <= 6; ++level) {
    const MeshGeometry g = make_mesh_geometry(make_icosphere({.radius = 1, .subdivisions = level}));
    const Vec3 p0 = glm::normalize(Vec3(0.3, 0.2, 0.93));
    const SurfacePoint p = test::locate(g, p0);
    const Vec3 ps = glm::normalize(position(g, p));
    const Vec3 d0 = glm::normalize(glm::cross(ps, Vec3(1, -2, 0.5)));
    const Vec3 d1 = glm::cross(ps, d0);
    const double L = 1.3;
    double sum = 0.0;
    const int dirs = 16;
    for (int k = 0; k < dirs; ++k) {
      const double a = 2 * kPi * (k + 0.5) / dirs;
      const Vec3 d = std::cos(a) * d0 + std::sin(a) * d1;
      const TraceResult r = trace_geodesic(g, p, to_face(g, p.face, d), L);
      const Vec3 expect = ps * std::cos(L) + d * std::sin(L);
      sum += glm::length(glm::normalize(position(g, r.end)) - expect);
    }
    err.push_back(sum / dirs);
  }
  for (size_t i = 1; i < err.size(); ++i)
    EXPECT_GT(err[i - 1] / err[i], 2.8) << "level " << i + 2 << ": " << err[i - 1] << " -> " << err[i];
  // Order at least 1.6 over the four halvings: 2^(1.6 * 4) = 84 (measured 115).
  EXPECT_GT(err.front() / err.back(), 84.0) << err.front() << " -> " << err.back();
}

}  // namespace
}  // namespace geotext
