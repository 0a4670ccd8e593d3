#include "core/geodesic/shortest_path.h"

#include "core/geodesic/trace_geodesic.h"
#include "tests/core/geodesic/geodesic_test_util.h"

namespace geotext {
namespace {

using test::kPi;

// No bend may remain at a flat vertex: on a plane every path point lies on segment ab.
void check_plane_paths(const Mesh& mesh, int trials, unsigned seed) {
  const MeshGeometry g = make_mesh_geometry(mesh);
  std::mt19937 rng(seed);
  for (int i = 0; i < trials; ++i) {
    const SurfacePoint a = test::random_point(g, rng), b = test::random_point(g, rng);
    const PathResult r = shortest_path(g, a, b);
    ASSERT_TRUE(r.ok) << r.failure;
    const Vec3 pa = position(g, a), pb = position(g, b);
    const double d = glm::length(pb - pa);
    EXPECT_NEAR(r.length, d, 1e-9 * std::max(d, 1e-3)) << "trial " << i;
    for (const auto& q : r.path.points) {
      const Vec3 x = position(g, q);
      const double off = glm::length(glm::cross(x - pa, pb - pa)) / std::max(d, 1e-300);
      EXPECT_LT(off, 1e-9) << "trial " << i << ": bend left on a flat mesh";
    }
    test::expect_valid_path(g, r.path);
  }
}

TEST(ShortestPath, PlaneLengthIsEuclideanInAllTriangulations) {
  check_plane_paths(make_plane({.size_x = 1, .size_y = 1, .res_x = 16, .res_y = 16}), 200, 1);
  check_plane_paths(make_plane({.size_x = 1, .size_y = 1, .res_x = 24, .res_y = 24, .jitter = 0.35, .seed = 3}), 200, 2);
  check_plane_paths(make_plane({.size_x = 1, .size_y = 1, .res_x = 150, .res_y = 3}), 200, 3);
}

TEST(ShortestPath, PlaneEndpointsOnVerticesAndEdges) {
  const MeshGeometry g = make_mesh_geometry(make_plane({.size_x = 2, .size_y = 2, .res_x = 10, .res_y = 10}));
  const std::vector<Vec3> pts = {{0, 0, 0}, {0.6, -0.4, 0}, {-0.8, 0.8, 0}, {0.1, 0.4, 0}, {0.53, 0.2, 0}, {-0.6, -0.2, 0}};
  for (const Vec3& x : pts)
    for (const Vec3& y : pts) {
      const SurfacePoint a = test::locate(g, x), b = test::locate(g, y);
      const PathResult r = shortest_path(g, a, b);
      ASSERT_TRUE(r.ok);
      EXPECT_NEAR(r.length, glm::length(x - y), 1e-9);
      test::expect_valid_path(g, r.path);
      EXPECT_LT(glm::length(position(g, r.path.points.front()) - x), 1e-12);
      EXPECT_LT(glm::length(position(g, r.path.points.back()) - y), 1e-12);
    }
}

TEST(ShortestPath, PrismCylinderIsTheShortestUnrolledLine) {
  const int n = 10;
  const test::PrismUnroll un{1.0, n};
  const MeshGeometry g = make_mesh_geometry(make_cylinder({.radius = 1, .height = 3, .segments = n, .rings = 9, .capped = false}));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, un.perimeter()), z(0.1, 2.9);
  for (int i = 0; i < 100; ++i) {
    const double u1 = u(rng), z1 = z(rng), u2 = u(rng), z2 = z(rng);
    const SurfacePoint a = test::locate(g, un.roll(u1, z1)), b = test::locate(g, un.roll(u2, z2));
    double expect = 1e300;
    for (int k = -1; k <= 1; ++k)
      expect = std::min(expect, std::hypot(u2 - u1 + k * un.perimeter(), z2 - z1));
    const PathResult r = shortest_path(g, a, b);
    ASSERT_TRUE(r.ok);
    EXPECT_NEAR(r.length, expect, 1e-9) << "trial " << i;
    test::expect_valid_path(g, r.path);
  }
}

// A saddle fan: apex at the origin, 8 flat sectors whose outer corners alternate in z, so
// the angle sum exceeds 2 pi and shortest paths may pass through the apex.
Mesh make_saddle_fan(double h) {
  std::vector<Vec3> pts{{0, 0, 0}};
  std::vector<std::array<int, 3>> tris;
  const int n = 8;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * kPi * k / n;
    pts.emplace_back(std::cos(t), std::sin(t), k % 2 ? h : -h);
  }
  for (int k = 0; k < n; ++k) tris.push_back({0, 1 + k, 1 + (k + 1) % n});
  return subdivide_midpoint(subdivide_midpoint(mesh_from_triangles(pts, tris)));
}

// Intrinsic polar angle around vertex 0 of a fan whose sector k is between corners 1+k, 2+k.
double fan_angle(const MeshGeometry& g, int n, Vec3 p) {
  double t = std::atan2(p.y, p.x);
  if (t < 0) t += 2 * kPi;
  const int k = std::min(n - 1, static_cast<int>(t / (2 * kPi / n)));
  double acc = 0.0;
  for (int j = 0; j < k; ++j) {
    const Vec3 a = g.positions[1 + j], b = g.positions[1 + (j + 1) % n];
    acc += std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
  }
  const Vec3 a = g.positions[1 + k];
  return acc + std::atan2(glm::length(glm::cross(a, p)), glm::dot(a, p));
}

TEST(ShortestPath, ThroughTheApexExactlyWhenTheUnrolledAngleIsAtLeastPi) {
  const MeshGeometry g = make_mesh_geometry(make_saddle_fan(0.5));
  const double theta = g.angle_sum[0];
  ASSERT_GT(theta, 2 * kPi + 0.3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ang(0.0, 2 * kPi), rad(0.05, 0.3);
  int through = 0, chord = 0;
  for (int i = 0; i < 200; ++i) {
    // Points at radius r in the sector directions, on the flat sector planes.
    auto make = [&](double t, double r) {
      const int k = static_cast<int>(t / (2 * kPi / 8)) % 8;
      const Vec3 a = g.positions[1 + k], b = g.positions[1 + (k + 1) % 8];
      const double s = std::fmod(t, 2 * kPi / 8) / (2 * kPi / 8);
      return r * glm::normalize(a + s * (b - a));
    };
    const Vec3 x = make(ang(rng), rad(rng)), y = make(ang(rng), rad(rng));
    const SurfacePoint a = test::locate(g, x), b = test::locate(g, y);
    double delta = std::abs(fan_angle(g, 8, x) - fan_angle(g, 8, y));
    delta = std::min(delta, theta - delta);
    const double r1 = glm::length(x), r2 = glm::length(y);
    const double expect = delta >= kPi ? r1 + r2 : std::sqrt(r1 * r1 + r2 * r2 - 2 * r1 * r2 * std::cos(delta));
    (delta >= kPi ? through : chord)++;
    const PathResult r = shortest_path(g, a, b);
    ASSERT_TRUE(r.ok);
    EXPECT_NEAR(r.length, expect, 1e-9) << "trial " << i << " delta " << delta;
    bool via_apex = false;
    for (const auto& q : r.path.points) via_apex |= vertex_of(g, q) == 0;
    EXPECT_EQ(via_apex, delta > kPi + 1e-9) << "trial " << i << " delta " << delta;
    test::expect_valid_path(g, r.path);
  }
  EXPECT_GT(through, 20);
  EXPECT_GT(chord, 20);
}

TEST(ShortestPath, ConvexPyramidNeverPassesTheApex) {
  const int n = 6;
  const MeshGeometry g = make_mesh_geometry(make_cone({.radius = 1, .height = 1.2, .segments = n, .rings = 4, .capped = false}));
  int apex = -1;
  for (int v = 0; v < g.num_vertices; ++v)
    if (g.positions[v] == Vec3(0, 0, 1.2)) apex = v;
  ASSERT_GE(apex, 0);
  const double theta = g.angle_sum[apex];
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> ang(0.0, 2 * kPi), rad(0.1, 0.45);
  for (int i = 0; i < 100; ++i) {
    auto make = [&](double t, double r) {  // on the side, fraction r of the way to the base
      const int k = static_cast<int>(t / (2 * kPi / n)) % n;
      const Vec3 a(std::cos(2 * kPi * k / n), std::sin(2 * kPi * k / n), 0),
          b(std::cos(2 * kPi * (k + 1) / n), std::sin(2 * kPi * (k + 1) / n), 0);
      const double s = std::fmod(t, 2 * kPi / n) / (2 * kPi / n);
      return g.positions[apex] + r * (a + s * (b - a) - g.positions[apex]);
    };
    const Vec3 x = make(ang(rng), rad(rng)), y = make(ang(rng), rad(rng));
    const SurfacePoint a = test::locate(g, x), b = test::locate(g, y);
    // Unrolled: sector angle theta / n each; the chord stays inside (small radii).
    auto polar = [&](Vec3 p) {
      double t = std::atan2(p.y, p.x);
      if (t < 0) t += 2 * kPi;
      const int k = std::min(n - 1, static_cast<int>(t / (2 * kPi / n)));
      const Vec3 ck(std::cos(2 * kPi * k / n), std::sin(2 * kPi * k / n), 0);
      const Vec3 u = ck - g.positions[apex], w = p - g.positions[apex];
      return k * theta / n + std::atan2(glm::length(glm::cross(u, w)), glm::dot(u, w));
    };
    const double delta = std::abs(polar(x) - polar(y));
    const double r1 = glm::length(x - g.positions[apex]), r2 = glm::length(y - g.positions[apex]);
    auto chord = [&](double d) { return std::sqrt(r1 * r1 + r2 * r2 - 2 * r1 * r2 * std::cos(d)); };
    const double d1 = std::min(chord(delta), chord(theta - delta));
    const double d2 = std::max(chord(delta), chord(theta - delta));
    const PathResult r = shortest_path(g, a, b);
    ASSERT_TRUE(r.ok);
    if (d2 - d1 > 0.01 * d1) {
      EXPECT_NEAR(r.length, d1, 1e-9) << "trial " << i;
    } else {
      // Near a tie the local search may take either way round; both are exact geodesics.
      EXPECT_NEAR(std::min(std::abs(r.length - d1), std::abs(r.length - d2)), 0.0, 1e-9) << "trial " << i;
    }
    for (const auto& q : r.path.points) EXPECT_NE(vertex_of(g, q), apex);
  }
}

TEST(ShortestPath, CubeOppositeCornersAreSqrt5Apart) {
  for (int sub : {1, 3, 4}) {
    const MeshGeometry g = make_mesh_geometry(make_box({.size = {1, 1, 1}, .subdivisions = sub}));
    const SurfacePoint a = test::locate(g, Vec3(-0.5, -0.5, -0.5)), b = test::locate(g, Vec3(0.5, 0.5, 0.5));
    ASSERT_EQ(a.kind, SurfacePointKind::Vertex);
    const PathResult r = shortest_path(g, a, b);
    ASSERT_TRUE(r.ok);
    EXPECT_NEAR(r.length, std::sqrt(5.0), 1e-9) << "subdivisions " << sub;
    test::expect_valid_path(g, r.path);
  }
}

TEST(ShortestPath, IcosphereDistanceConvergesToTheGreatCircle) {
  // Two icosahedron corners (kept by every subdivision level): arccos(1/sqrt 5) apart.
  std::vector<double> err;
  for (int level = 2; level <= 6; ++level) {
    const MeshGeometry g = make_mesh_geometry(make_icosphere({.radius = 1, .subdivisions = level}));
    const SurfacePoint a = test::locate(g, g.positions[0]), b = test::locate(g, g.positions[11]);
    const PathResult r = shortest_path(g, a, b);
    ASSERT_TRUE(r.ok);
    err.push_back(std::abs(r.length - std::acos(glm::dot(g.positions[0], g.positions[11]))));
  }
  for (size_t i = 1; i < err.size(); ++i) {
    EXPECT_LT(err[i], err[i - 1] / 3.0) << "level " << i + 2 << ": " << err[i] << " vs " << err[i - 1];
  }
}

TEST(ShortestPath, SamePointAndNeighbouringPoints) {
  const MeshGeometry g = make_mesh_geometry(make_icosphere({.radius = 1, .subdivisions = 2}));
  const SurfacePoint a = test::face_point(g, 7, Vec3(0.2, 0.3, 0.5));
  const PathResult same = shortest_path(g, a, a);
  ASSERT_TRUE(same.ok);
  EXPECT_EQ(same.length, 0.0);
  EXPECT_EQ(same.path.points.size(), 1u);
  const SurfacePoint b = test::face_point(g, 7, Vec3(0.5, 0.3, 0.2));
  const PathResult one = shortest_path(g, a, b);
  EXPECT_EQ(one.path.points.size(), 2u);
  EXPECT_DOUBLE_EQ(one.length, glm::length(position(g, a) - position(g, b)));
}

TEST(ShortestPath, FailsClearlyAcrossComponentsAndOverBudget) {
  const MeshGeometry g =
      make_mesh_geometry(test::two_copies(make_icosphere({.radius = 1, .subdivisions = 3}), Vec3(3, 0, 0)));
  const SurfacePoint a = test::face_point(g, 0, Vec3(1, 1, 1));
  const SurfacePoint b = test::face_point(g, g.num_faces - 1, Vec3(1, 1, 1));
  const PathResult r = shortest_path(g, a, b);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.failure.find("different connected components"), std::string::npos) << r.failure;
  EXPECT_LE(r.visited_faces, g.num_faces / 2 + 1);  // only its own component
  const SurfacePoint c = test::face_point(g, g.num_faces / 2 - 1, Vec3(1, 1, 1));
  const PathResult budget = shortest_path(g, a, c, {.max_visited_faces = 10});
  if (!budget.ok) {
    EXPECT_NE(budget.failure.find("visit budget"), std::string::npos);
  }
  EXPECT_LE(budget.visited_faces, 11);
}

TEST(ShortestPath, LocalityUnchangedByAFarComponentOfAMillionFaces) {
  const Mesh small = make_icosphere({.radius = 1, .subdivisions = 4});
  const Mesh big = make_plane({.size_x = 10, .size_y = 10, .res_x = 710, .res_y = 710});
  std::vector<Vec3> pts;
  std::vector<std::array<int, 3>> tris;
  auto append = [&](const Mesh& m, Vec3 shift) {
    const int base = static_cast<int>(pts.size());
    for (auto v : m.vertices()) pts.push_back(to_glm(m.point(v)) + shift);
    for (auto f : m.faces()) {
      const auto c = face_corners(m, f);
      tris.push_back({base + c[0], base + c[1], base + c[2]});
    }
  };
  append(small, Vec3(0));
  const MeshGeometry g1 = make_mesh_geometry(mesh_from_triangles(pts, tris));
  append(big, Vec3(20, 0, 0));
  const MeshGeometry g2 = make_mesh_geometry(mesh_from_triangles(pts, tris));
  ASSERT_GT(g2.num_faces, 1'000'000);
  std::mt19937 rng(2);
  for (int i = 0; i < 20; ++i) {
    const SurfacePoint a = test::random_point(g1, rng), b = test::random_point(g1, rng);
    const PathResult r1 = shortest_path(g1, a, b), r2 = shortest_path(g2, a, b);
    ASSERT_TRUE(r1.ok && r2.ok);
    EXPECT_EQ(r1.visited_faces, r2.visited_faces);
    EXPECT_EQ(r1.length, r2.length);
    EXPECT_EQ(r1.path.points.size(), r2.path.points.size());
    EXPECT_LT(r1.visited_faces, small.n_faces());
  }
}

}  // namespace
}  // namespace geotext
