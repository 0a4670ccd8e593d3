#include "core/geodesic/shortest_path.h"
#include "core/geodesic/trace_geodesic.h"
#include "tests/core/geodesic/geodesic_test_util.h"

namespace geotext {
namespace {

using test::kPi;

TEST(Glerp, IsLinearOnAPlaneAndExactAtTheEnds) {
  const MeshGeometry g = make_mesh_geometry(make_plane({.size_x = 1, .size_y = 1, .res_x = 12, .res_y = 12, .jitter = 0.3}));
  std::mt19937 rng(3);
  for (int i = 0; i < 50; ++i) {
    const SurfacePoint a = test::random_point(g, rng), b = test::random_point(g, rng);
    for (double t : {0.1, 0.25, 0.5, 0.9}) {
      const GlerpResult x = glerp(g, a, b, t);
      EXPECT_FALSE(x.path_failed);
      EXPECT_LT(glm::length(position(g, x.point) - ((1 - t) * position(g, a) + t * position(g, b))), 1e-9);
    }
    const SurfacePoint a0 = glerp(g, a, b, 0.0).point, b1 = glerp(g, a, b, 1.0).point,
                       aa = glerp(g, a, a, 0.3).point;
    EXPECT_EQ(a0.face, a.face);
    EXPECT_EQ(a0.bary, a.bary);
    EXPECT_EQ(b1.face, b.face);
    EXPECT_EQ(b1.bary, b.bary);
    EXPECT_EQ(aa.bary, a.bary);
  }
}

// exp(log(b)) = b on developable meshes: plane, prism cylinder, the flat sides of a cone.
void check_exp_log(const Mesh& mesh, int trials, double max_dist) {
  const MeshGeometry g = make_mesh_geometry(mesh);
  std::mt19937 rng(8);
  int done = 0;
  for (int i = 0; i < trials * 4 && done < trials; ++i) {
    const SurfacePoint a = test::random_point(g, rng), b = test::random_point(g, rng);
    if (glm::length(position(g, a) - position(g, b)) > max_dist) continue;
    ++done;
    const LogMap lm = log_map(g, a, b);
    ASSERT_TRUE(lm.ok);
    EXPECT_NEAR(glm::length(lm.direction), 1.0, 1e-12);
    const TraceResult t = trace_geodesic(g, a, lm.direction, lm.length);
    EXPECT_LT(glm::length(position(g, t.end) - position(g, b)), 1e-9) << "trial " << i;
    const TraceResult t2 = trace_geodesic(g, lm.start, lm.start_direction, lm.length);
    EXPECT_LT(glm::length(position(g, t2.end) - position(g, b)), 1e-9) << "trial " << i;
  }
  EXPECT_GE(done, trials / 2);
}

TEST(LogMap, TraceAlongLogLandsOnTheTargetOnDevelopableMeshes) {
  check_exp_log(make_plane({.size_x = 1, .size_y = 1, .res_x = 15, .res_y = 15, .jitter = 0.3}), 60, 2.0);
  check_exp_log(make_cylinder({.radius = 1, .height = 2, .segments = 16, .rings = 6, .capped = false}), 60, 1.2);
  // Cone sides are flat away from the apex; keep the pairs on nearby sectors.
  check_exp_log(make_cone({.radius = 1, .height = 1, .segments = 8, .rings = 4, .capped = false}), 40, 0.5);
}

TEST(LogMap, SamePointAndVertexStart) {
  const MeshGeometry g = make_mesh_geometry(make_plane({.size_x = 2, .size_y = 2, .res_x = 8, .res_y = 8}));
  const SurfacePoint a = test::locate(g, Vec3(0, 0, 0));
  ASSERT_EQ(a.kind, SurfacePointKind::Vertex);
  const LogMap same = log_map(g, a, a);
  EXPECT_TRUE(same.ok);
  EXPECT_EQ(same.length, 0.0);
  for (double ang = 0.1; ang < 2 * kPi; ang += 0.7) {
    const Vec3 target(0.6 * std::cos(ang), 0.6 * std::sin(ang), 0);
    const LogMap lm = log_map(g, a, test::locate(g, target));
    EXPECT_NEAR(lm.length, 0.6, 1e-12);
    // The face-frame direction maps back to the world direction (plane: one common frame).
    EXPECT_LT(glm::length(to_world(g, a.face, lm.direction) - target / 0.6), 1e-9) << ang;
  }
}

// Interior angle of the geodesic triangle at a: between the log-map directions to b, c.
double corner_angle_at(const MeshGeometry& g, const SurfacePoint& a, const SurfacePoint& b,
                       const SurfacePoint& c) {
  const Vec2 u = log_map(g, a, b).direction, v = log_map(g, a, c).direction;
  return std::atan2(std::abs(u.x * v.y - u.y * v.x), glm::dot(u, v));
}

TEST(LogMap, GeodesicTriangleAngleSumIsPiPlusEnclosedDefect) {
  const int n = 7;
  const MeshGeometry g = make_mesh_geometry(make_cone({.radius = 1, .height = 0.8, .segments = n, .rings = 3, .capped = false}));
  int apex = -1;
  for (int v = 0; v < g.num_vertices; ++v)
    if (g.positions[v] == Vec3(0, 0, 0.8)) apex = v;
  ASSERT_GE(apex, 0);
  const double defect = 2 * kPi - g.angle_sum[apex];
  auto side_point = [&](double t, double r) {
    const int k = static_cast<int>(t / (2 * kPi / n)) % n;
    const Vec3 a(std::cos(2 * kPi * k / n), std::sin(2 * kPi * k / n), 0),
        b(std::cos(2 * kPi * (k + 1) / n), std::sin(2 * kPi * (k + 1) / n), 0);
    const double s = std::fmod(t, 2 * kPi / n) / (2 * kPi / n);
    return test::locate(g, g.positions[apex] + r * (a + s * (b - a) - g.positions[apex]));
  };
  // Around the apex: three points a third of the way round each.
  const SurfacePoint a = side_point(0.2, 0.5), b = side_point(0.2 + 2 * kPi / 3, 0.55),
                     c = side_point(0.2 + 4 * kPi / 3, 0.45);
  const double sum = corner_angle_at(g, a, b, c) + corner_angle_at(g, b, c, a) + corner_angle_at(g, c, a, b);
  EXPECT_NEAR(sum, kPi + defect, 1e-9);
  // Away from the apex: a flat triangle.
  const SurfacePoint d = side_point(0.3, 0.7), e = side_point(0.9, 0.75), f = side_point(0.5, 0.9);
  const double flat = corner_angle_at(g, d, e, f) + corner_angle_at(g, e, f, d) + corner_angle_at(g, f, d, e);
  EXPECT_NEAR(flat, kPi, 1e-9);
}

void expect_same_path(const PathResult& x, const PathResult& y) {
  EXPECT_EQ(x.ok, y.ok);
  EXPECT_EQ(x.length, y.length);
  EXPECT_EQ(x.failure, y.failure);
  ASSERT_EQ(x.path.points.size(), y.path.points.size());
  for (size_t i = 0; i < x.path.points.size(); ++i) {
    EXPECT_EQ(x.path.points[i].face, y.path.points[i].face) << "point " << i;
    EXPECT_EQ(x.path.points[i].bary, y.path.points[i].bary) << "point " << i;
  }
}

void expect_same_log_map(const LogMap& x, const LogMap& y) {
  EXPECT_EQ(x.ok, y.ok);
  EXPECT_EQ(x.direction, y.direction);
  EXPECT_EQ(x.length, y.length);
  EXPECT_EQ(x.start.face, y.start.face);
  EXPECT_EQ(x.start.bary, y.start.bary);
  EXPECT_EQ(x.start_direction, y.start_direction);
}

// Both ways from one search give what two searches give, to the bit: on a curved surface
// with points in faces, on edges and on vertices, the same point, and two components.
TEST(LogMap, BothWaysFromOneSearchIsTwoSearches) {
  const MeshGeometry g = make_mesh_geometry(make_icosphere({.radius = 1, .subdivisions = 3}));
  std::mt19937 rng(11);
  std::vector<SurfacePoint> pts;
  for (int i = 0; i < 24; ++i) pts.push_back(test::random_point(g, rng));
  pts.push_back(vertex_point(g, 5, 0));
  pts.push_back(vertex_point(g, 9, 2));
  pts.push_back(edge_point(g, 17, 1, 0.3));
  pts.push_back(edge_point(g, 40, 0, 0.5));
  for (size_t i = 0; i < pts.size(); ++i)
    for (size_t j = i; j < pts.size(); j += 3) {
      const auto [ab, ba] = shortest_paths_both_ways(g, pts[i], pts[j]);
      expect_same_path(ab, shortest_path(g, pts[i], pts[j]));
      expect_same_path(ba, shortest_path(g, pts[j], pts[i]));
      const auto [lab, lba] = log_maps_both_ways(g, pts[i], pts[j]);
      expect_same_log_map(lab, log_map(g, pts[i], pts[j]));
      expect_same_log_map(lba, log_map(g, pts[j], pts[i]));
    }
  // No path: each way says so from its own start.
  const MeshGeometry two =
      make_mesh_geometry(test::two_copies(make_icosphere({.radius = 1, .subdivisions = 1}), Vec3(3, 0, 0)));
  const SurfacePoint a = test::face_point(two, 0, Vec3(1, 1, 1)), b = test::face_point(two, two.num_faces - 1, Vec3(1, 2, 1));
  const auto [ab, ba] = shortest_paths_both_ways(two, a, b);
  EXPECT_FALSE(ab.ok);
  expect_same_path(ab, shortest_path(two, a, b));
  expect_same_path(ba, shortest_path(two, b, a));
}

}  // namespace
}  // namespace geotext
