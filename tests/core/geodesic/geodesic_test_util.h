// Fixtures shared by the geodesic tests: locating world points on a mesh (brute force, tests
// only), analytic unrollings of the prism cylinder and pyramid cone, path invariants.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/base/errors.h"
#include "core/geodesic/mesh_geometry.h"
#include "core/mesh/make_shapes.h"

namespace geotext::test {

inline constexpr double kPi = std::numbers::pi;

// The surface point closest to p, by scanning every face (fine for test meshes).
inline SurfacePoint locate(const MeshGeometry& g, Vec3 p) {
  SurfacePoint best;
  double best_d = 1e300;
  for (int f = 0; f < g.num_faces; ++f) {
    const auto& c = g.corners[f];
    const Vec3 a = g.positions[c[0]], b = g.positions[c[1]], d = g.positions[c[2]];
    // Project onto the plane, then clamp barycentrics (adequate when p is on the mesh).
    const Vec2 q = to_face(g, f, p - a);
    Vec3 bary = bary_from_layout(g, f, q);
    if (bary.x < -1e-12 || bary.y < -1e-12 || bary.z < -1e-12) continue;
    const Vec3 on = bary.x * a + bary.y * b + bary.z * d;
    const double dist = glm::length(on - p);
    if (dist < best_d) {
      best_d = dist;
      best.face = f;
      best.bary = bary;
    }
  }
  EXPECT_GE(best.face, 0) << "point not on the mesh";
  return classify(g, best);
}

inline SurfacePoint face_point(const MeshGeometry& g, int face, Vec3 bary) {
  SurfacePoint p;
  p.face = face;
  p.bary = bary / (bary.x + bary.y + bary.z);
  return classify(g, p);
}

// Two copies of `shape`, the second moved by `shift`: a mesh of two components.
inline Mesh two_copies(const Mesh& shape, Vec3 shift) {
  std::vector<Vec3> pts;
  std::vector<std::array<int, 3>> tris;
  for (int copy = 0; copy < 2; ++copy) {
    const int base = static_cast<int>(pts.size());
    for (auto v : shape.vertices()) pts.push_back(to_glm(shape.point(v)) + shift * double(copy));
    for (auto f : shape.faces()) {
      const auto c = face_corners(shape, f);
      tris.push_back({base + c[0], base + c[1], base + c[2]});
    }
  }
  return mesh_from_triangles(pts, tris);
}

// A random interior point of a random face.
inline SurfacePoint random_point(const MeshGeometry& g, std::mt19937& rng) {
  std::uniform_int_distribution<int> face(0, g.num_faces - 1);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  return face_point(g, face(rng), Vec3(u(rng), u(rng), u(rng)));
}

// Every consecutive pair shares a face and segment i lies in points[i].face.
inline void expect_valid_path(const MeshGeometry& g, const SurfacePath& path) {
  for (size_t i = 0; i < path.points.size(); ++i) {
    const SurfacePoint& p = path.points[i];
    ASSERT_GE(p.face, 0);
    ASSERT_LT(p.face, g.num_faces);
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(std::isfinite(p.bary[k]));
      ASSERT_GE(p.bary[k], 0.0);
    }
    EXPECT_NEAR(p.bary.x + p.bary.y + p.bary.z, 1.0, 1e-12);
    if (i + 1 < path.points.size()) {
      EXPECT_TRUE(face_contains(g, p.face, path.points[i + 1]))
          << "segment " << i << " leaves face " << p.face;
    }
  }
}

// Prism cylinder (make_cylinder) unrolled: u along the n-gon perimeter from vertex angle 0,
// z up. Intrinsically flat, so geodesics are straight lines in (u, z).
struct PrismUnroll {
  double radius;
  int n;
  double side() const { return 2.0 * radius * std::sin(kPi / n); }
  double perimeter() const { return n * side(); }
  Vec3 corner(int k) const {
    const double t = 2.0 * kPi * (k % n) / n;
    return {radius * std::cos(t), radius * std::sin(t), 0.0};
  }
  Vec3 roll(double u, double z) const {
    const double P = perimeter();
    u = std::fmod(u, P);
    if (u < 0) u += P;
    int k = static_cast<int>(std::floor(u / side()));
    if (k >= n) k = n - 1;
    const double s = (u - k * side()) / side();
    const Vec3 p = corner(k) + s * (corner(k + 1) - corner(k));
    return {p.x, p.y, z};
  }
  Vec3 u_axis(double u) const {  // unit tangent of increasing u at u (z = 0 component)
    const double P = perimeter();
    u = std::fmod(u, P);
    if (u < 0) u += P;
    const int k = std::min(n - 1, static_cast<int>(std::floor(u / side())));
    return glm::normalize(corner(k + 1) - corner(k));
  }
};

}  // namespace geotext::test
