// SurfaceQuery: rays through known points of known faces come back with that face and its
// barycentrics (in face_corners() order); closest points of points off a sphere are the
// radial projections.
#include "core/geodesic/surface_query.h"

#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <array>
#include <filesystem>
#include <optional>
#include <random>
#include <thread>

#include "core/base/errors.h"
#include "core/mesh/make_shapes.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

Vec3 face_point(const Mesh& mesh, int face, Vec3 bary) {
  auto c = face_corners(mesh, OpenMesh::FaceHandle(face));
  return bary.x * point(mesh, c[0]) + bary.y * point(mesh, c[1]) + bary.z * point(mesh, c[2]);
}

Vec3 face_normal(const Mesh& mesh, int face) {
  auto c = face_corners(mesh, OpenMesh::FaceHandle(face));
  Vec3 a = point(mesh, c[0]), b = point(mesh, c[1]), d = point(mesh, c[2]);
  return glm::normalize(glm::cross(b - a, d - a));
}

// Nearest hit of the ray over all faces, by brute force in double (Moller-Trumbore).
using Triangles = std::vector<std::array<Vec3, 3>>;
Triangles triangles_of(const Mesh& mesh) {
  Triangles tris;
  for (auto f : mesh.faces()) {
    auto c = face_corners(mesh, f);
    tris.push_back({point(mesh, c[0]), point(mesh, c[1]), point(mesh, c[2])});
  }
  return tris;
}

std::optional<std::pair<int, double>> brute_force_pick(const Triangles& tris, Vec3 o, Vec3 d) {
  std::optional<std::pair<int, double>> best;
  for (size_t f = 0; f < tris.size(); ++f) {
    const Vec3& a = tris[f][0];
    Vec3 e1 = tris[f][1] - a, e2 = tris[f][2] - a;
    Vec3 pv = glm::cross(d, e2);
    double det = glm::dot(e1, pv);
    if (std::abs(det) < 1e-300) continue;
    Vec3 tv = o - a, qv = glm::cross(tv, e1);
    double u = glm::dot(tv, pv) / det, v = glm::dot(d, qv) / det, t = glm::dot(e2, qv) / det;
    if (u < 0 || v < 0 || u + v > 1 || t < 0) continue;
    if (!best || t < best->second) best = std::make_pair(static_cast<int>(f), t);
  }
  return best;
}

// For a sample of faces, shoot a ray at an interior point along the negated face normal
// from just outside the surface. The hit must be the nearest face a brute-force double
// ray cast finds; when that is the aimed-at face (always on the convex-ish generated
// shapes; on a scan a fold can lie closer than eps), its barycentrics must come back.
void check_rays_hit_their_face(const Mesh& mesh, int max_faces, double rel_eps,
                               double min_own_fraction) {
  SurfaceQuery q(mesh);
  Triangles tris = triangles_of(mesh);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(0.15, 1.0);
  int n = static_cast<int>(mesh.n_faces());
  int step = std::max(1, n / max_faces);
  BBox box;
  for (auto v : mesh.vertices()) box.extend(to_glm(mesh.point(v)));
  double eps = rel_eps * box.diagonal();
  int checked = 0, own = 0;
  for (int f = 0; f < n; f += step) {
    Vec3 b(uni(rng), uni(rng), uni(rng));
    b /= b.x + b.y + b.z;
    Vec3 target = face_point(mesh, f, b);
    Vec3 nrm = face_normal(mesh, f);
    Vec3 origin = target + eps * nrm;
    auto hit = q.pick(origin, -nrm);
    ASSERT_TRUE(hit.has_value()) << "face " << f;
    auto truth = brute_force_pick(tris, origin, -nrm);
    ASSERT_TRUE(truth.has_value());
    ++checked;
    if (truth->first != f) {
      EXPECT_NEAR(hit->distance, truth->second, 1e-6 * eps) << "face " << f;
      continue;
    }
    ++own;
    EXPECT_EQ(hit->point.face, f);
    EXPECT_NEAR(hit->point.bary.x, b.x, 1e-9) << "face " << f;
    EXPECT_NEAR(hit->point.bary.y, b.y, 1e-9) << "face " << f;
    EXPECT_NEAR(hit->point.bary.z, b.z, 1e-9) << "face " << f;
    EXPECT_NEAR(hit->distance, eps, 1e-9 * (1 + eps));
    EXPECT_LT(glm::length(hit->position - target), 1e-9);
  }
  EXPECT_GT(checked, 10);
  EXPECT_GE(own, min_own_fraction * checked);
}

TEST(SurfaceQuery, RayHitsKnownFaceOnGeneratedShapes) {
  check_rays_hit_their_face(make_icosphere({.radius = 1.5, .subdivisions = 3}), 100, 1e-4, 1.0);
  check_rays_hit_their_face(make_torus({}), 100, 1e-4, 1.0);
  check_rays_hit_their_face(make_box({}), 100, 1e-4, 1.0);
  check_rays_hit_their_face(make_plane({.jitter = 0.3}), 100, 1e-4, 1.0);
  check_rays_hit_their_face(make_cone({}), 100, 1e-4, 1.0);
}

TEST(SurfaceQuery, RayHitsKnownFaceOnBunny) {
  auto path = test::assets_dir() / "bunny.ply";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  Mesh mesh;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(mesh, path.string()));
  check_rays_hit_their_face(mesh, 150, 1e-5, 0.9);
}

TEST(SurfaceQuery, RayHitsKnownFaceOnSharedScan) {
  auto dir = test::test_meshes_dir();
  if (dir.empty() || !std::filesystem::exists(dir / "dragon_10k.ply"))
    GTEST_SKIP() << "no dragon_10k.ply in " << test::test_meshes_location();
  Mesh mesh;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(mesh, (dir / "dragon_10k.ply").string()));
  check_rays_hit_their_face(mesh, 150, 1e-5, 0.9);
}

TEST(SurfaceQuery, DistanceIsInUnitsOfDirAndMissesReturnNothing) {
  Mesh plane = make_plane({.size_x = 2, .size_y = 2});
  SurfaceQuery q(plane);
  auto hit = q.pick({0.3, -0.2, 5}, {0, 0, -2});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 2.5, 1e-12);
  EXPECT_NEAR(hit->position.x, 0.3, 1e-12);
  EXPECT_NEAR(hit->position.y, -0.2, 1e-12);
  EXPECT_FALSE(q.pick({0.3, -0.2, 5}, {0, 0, 1}));      // pointing away
  EXPECT_FALSE(q.pick({5, 5, 1}, {0, 0, -1}));          // beside the plane
  EXPECT_FALSE(q.pick({0.3, -0.2, 5}, {0, 0, -1}, 4));  // stops short
  EXPECT_FALSE(q.pick({0, 0, 1}, {0, 0, 0}));           // no direction
  // Hit from below: both sides count.
  EXPECT_TRUE(q.pick({0.1, 0.1, -1}, {0, 0, 1}));
}

TEST(SurfaceQuery, ClosestPointOfPointsOffASphereIsRadial) {
  const double r = 2.0;
  Mesh sphere = make_icosphere({.radius = r, .subdivisions = 5});
  SurfaceQuery q(sphere);
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> scale(0.3, 3.0);
  // A subdivision-5 icosphere's faces lie within ~r * 1e-3 of the true sphere.
  const double chord_sag = 2e-3 * r;
  for (int i = 0; i < 200; ++i) {
    Vec3 dir = glm::normalize(Vec3(g(rng), g(rng), g(rng)));
    Vec3 p = dir * (r * scale(rng));
    SnapResult s = q.closest_point(p);
    ASSERT_GE(s.point.face, 0);
    EXPECT_LT(glm::length(s.position - dir * r), 0.02 * r) << "point " << i;
    EXPECT_NEAR(s.distance, std::abs(glm::length(p) - r), chord_sag) << "point " << i;
    EXPECT_NEAR(s.distance, glm::length(s.position - p), 1e-12);
    EXPECT_LT(glm::length(face_point(sphere, s.point.face, s.point.bary) - s.position), 1e-12);
  }
}

TEST(SurfaceQuery, ClosestPointMatchesBruteForce) {
  Mesh torus = make_torus({.major_segments = 24, .minor_segments = 12});
  SurfaceQuery q(torus);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 100; ++i) {
    Vec3 p(u(rng), u(rng), u(rng) * 0.5);
    double best = 1e300;
    for (auto f : torus.faces()) {
      auto c = face_corners(torus, f);
      Vec3 a = point(torus, c[0]), b = point(torus, c[1]), d = point(torus, c[2]);
      Vec3 w = closest_point_on_triangle(p, a, b, d);
      best = std::min(best, glm::length(w.x * a + w.y * b + w.z * d - p));
    }
    EXPECT_NEAR(q.closest_point(p).distance, best, 1e-12) << "point " << i;
  }
}

TEST(SurfaceQuery, PointsOnVerticesAndEdgesAreClassified) {
  Mesh plane = make_plane({.size_x = 1, .size_y = 1, .res_x = 1, .res_y = 1});
  SurfaceQuery q(plane);
  SnapResult corner = q.closest_point({0.5, 0.5, 0.3});
  EXPECT_EQ(corner.point.kind, SurfacePointKind::Vertex);
  EXPECT_EQ(corner.point.bary[corner.point.element], 1.0);
  SnapResult edge = q.closest_point({0.0, 0.5, 0.1});
  EXPECT_EQ(edge.point.kind, SurfacePointKind::Edge);
  EXPECT_EQ(edge.point.bary[(edge.point.element + 2) % 3], 0.0);
}

// A point equally near several triangles (on a shared vertex or edge) snaps to the
// lowest-numbered of them, whatever order the tree visits them in: the same face for the
// same point on the same mesh with its faces numbered the other way round.
TEST(SurfaceQuery, EquallyNearTrianglesGiveTheLowestNumbered) {
  const Mesh sphere = make_icosphere({.radius = 1, .subdivisions = 2});
  std::vector<std::array<int, 3>> tris;
  for (auto f : sphere.faces()) tris.push_back(face_corners(sphere, f));
  Mesh reversed;
  for (auto v : sphere.vertices()) reversed.add_vertex(sphere.point(v));
  for (auto it = tris.rbegin(); it != tris.rend(); ++it)
    reversed.add_face(OpenMesh::VertexHandle((*it)[0]), OpenMesh::VertexHandle((*it)[1]),
                      OpenMesh::VertexHandle((*it)[2]));
  const SurfaceQuery forward(sphere), backward(reversed);
  const int nf = static_cast<int>(tris.size());
  for (int v = 0; v < static_cast<int>(sphere.n_vertices()); v += 7) {
    const Vec3 p = 1.5 * point(sphere, v);  // outside, straight above the vertex
    int lowest = nf, highest = -1;
    for (auto f : sphere.vf_range(OpenMesh::VertexHandle(v))) {
      lowest = std::min(lowest, f.idx());
      highest = std::max(highest, f.idx());
    }
    EXPECT_EQ(forward.closest_point(p).point.face, lowest) << "vertex " << v;
    EXPECT_EQ(backward.closest_point(p).point.face, nf - 1 - highest) << "vertex " << v;
  }
}

TEST(SurfaceQuery, DegenerateTriangleClosestPoint) {
  Vec3 a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);  // collinear
  Vec3 w = closest_point_on_triangle({1.5, 1, 0}, a, b, c);
  Vec3 q = w.x * a + w.y * b + w.z * c;
  EXPECT_NEAR(q.x, 1.5, 1e-12);
  EXPECT_NEAR(q.y, 0.0, 1e-12);
}

TEST(SurfaceQuery, EmptyMeshIsRefused) {
  Mesh empty;
  EXPECT_THROW(SurfaceQuery{empty}, InputError);
}

TEST(SurfaceQuery, UsableFromAnotherThread) {
  Mesh sphere = make_icosphere({.subdivisions = 2});
  std::optional<SurfaceQuery> q;
  std::thread t([&] { q.emplace(sphere); });
  t.join();
  auto hit = q->pick({0, 0, 5}, {0, 0, -1});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(glm::length(hit->position), 1.0, 0.05);
}

}  // namespace
}  // namespace geotext

namespace geotext {
namespace {

TEST(SurfaceQuery, FacesInBoxMatchBruteForce) {
  Mesh mesh = make_icosphere({.radius = 2.0, .subdivisions = 4});
  SurfaceQuery q(mesh);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.5, 2.5), w(0.01, 1.5);
  for (int trial = 0; trial < 40; ++trial) {
    Vec3 c(u(rng), u(rng), u(rng));
    Vec3 half(w(rng), w(rng), w(rng));
    BBox box;
    box.extend(c - half);
    box.extend(c + half);
    std::vector<int> expected;
    for (auto f : mesh.faces()) {
      BBox b;
      for (int v : face_corners(mesh, f)) b.extend(point(mesh, v));
      if (glm::all(glm::lessThanEqual(b.min, box.max)) && glm::all(glm::lessThanEqual(box.min, b.max)))
        expected.push_back(f.idx());
    }
    std::vector<int> got = {-7};  // appended after what is there, in increasing order
    q.faces_in_box(box, got);
    expected.insert(expected.begin(), -7);
    EXPECT_EQ(got, expected) << "trial " << trial;
  }
  std::vector<int> none;
  q.faces_in_box(BBox{}, none);
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace geotext
