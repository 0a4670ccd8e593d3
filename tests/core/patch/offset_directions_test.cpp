// The smoothed offset direction field read through its kernel (core/patch/offset_directions.h):
// exact on a plane, close to the radial direction on a sphere (closer than the flat face
// under the point), the same whichever face holding a point it is read from, and, read at
// many points at once, the kernel's weighted sum over every face within it.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/geodesic/mesh_geometry.h"
#include "core/geodesic/surface_query.h"
#include "core/mesh/make_shapes.h"
#include "core/patch/offset_directions.h"

namespace geotext {
namespace {

// Face normals of every face diffused over `radius`.
SmoothedNormals smoothed_everywhere(const MeshGeometry& geom, double radius) {
  std::vector<int> faces(geom.num_faces);
  std::iota(faces.begin(), faces.end(), 0);
  SmoothNormalsOptions so;
  so.radius = radius;
  return smooth_face_normals(geom, faces, so);
}

Vec3 point_in(const MeshGeometry& geom, int f, double u, double v) {
  const auto& c = geom.corners[f];
  return (1 - u - v) * geom.positions[c[0]] + u * geom.positions[c[1]] + v * geom.positions[c[2]];
}

double degrees(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180 / M_PI;
}

TEST(SmoothedNormalAt, IsTheNormalOfAJitteredPlane) {
  PlaneOptions po;
  po.res_x = po.res_y = 12;
  po.jitter = 0.4;
  const MeshGeometry geom = make_mesh_geometry(make_plane(po));
  const SmoothedNormals field = smoothed_everywhere(geom, 0.3);
  for (int f = 0; f < geom.num_faces; f += 7) {
    const Vec3 n = smoothed_normal_at(geom, field, f, point_in(geom, f, 0.2, 0.3), 0.15);
    EXPECT_NEAR(n.x, 0.0, 1e-12);
    EXPECT_NEAR(n.y, 0.0, 1e-12);
    EXPECT_NEAR(n.z, 1.0, 1e-12);
  }
}

TEST(SmoothedNormalAt, IsNearlyRadialOnASphereAndNearerThanTheFace) {
  IcosphereOptions io;
  io.subdivisions = 3;  // edges about 0.15
  const MeshGeometry geom = make_mesh_geometry(make_icosphere(io));
  const SmoothedNormals field = smoothed_everywhere(geom, 0.2);
  double worst_field = 0, worst_face = 0;
  for (int f = 0; f < geom.num_faces; f += 3) {
    for (auto [u, v] : {std::pair{0.0, 0.0}, {0.5, 0.0}, {0.2, 0.3}, {0.1, 0.8}}) {
      const Vec3 x = point_in(geom, f, u, v);
      worst_field = std::max(worst_field, degrees(smoothed_normal_at(geom, field, f, x, 0.1), x));
      worst_face = std::max(worst_face, degrees(geom.frames[f].n, x));
    }
  }
  EXPECT_LT(worst_field, 3.0);
  EXPECT_LT(worst_field, 0.5 * worst_face) << "face normals are " << worst_face << " degrees off";
}

// A point on an edge or a vertex belongs to every face around it; the field there must not
// depend on which one it is read from (it is continuous across edges).
TEST(SmoothedNormalAt, IsTheSameFromEitherFaceOfAnEdge) {
  IcosphereOptions io;
  io.subdivisions = 2;
  const MeshGeometry geom = make_mesh_geometry(make_icosphere(io));
  const SmoothedNormals field = smoothed_everywhere(geom, 0.4);
  for (int f = 0; f < geom.num_faces; f += 5) {
    for (int k = 0; k < 3; ++k) {
      const int g = geom.neighbor[f][k];
      ASSERT_GE(g, 0);
      const Vec3 a = geom.positions[geom.corners[f][k]];
      const Vec3 b = geom.positions[geom.corners[f][(k + 1) % 3]];
      for (double t : {0.0, 0.3, 0.5}) {
        const Vec3 x = a + t * (b - a);
        const Vec3 from_f = smoothed_normal_at(geom, field, f, x, 0.2);
        const Vec3 from_g = smoothed_normal_at(geom, field, g, x, 0.2);
        EXPECT_LT(glm::length(from_f - from_g), 1e-12) << "face " << f << " edge " << k << " t " << t;
      }
    }
  }
}

// On a sphere the faces within a small kernel of a point are connected, so the walk around the
// point reaches exactly those a scan of every face finds. The field covers the upper half
// only: points in the lower half read faces it never reached (their own normals), points
// near its edge both kinds.
TEST(SmoothedNormalsAt, AreTheKernelSumOverEveryFaceWithinIt) {
  IcosphereOptions io;
  io.subdivisions = 3;
  const MeshGeometry geom = make_mesh_geometry(make_icosphere(io));
  std::vector<int> upper;
  for (int f = 0; f < geom.num_faces; ++f)
    if (point_in(geom, f, 1.0 / 3, 1.0 / 3).z > 0) upper.push_back(f);
  SmoothNormalsOptions so;
  so.radius = 0.1;
  const SmoothedNormals field = smooth_face_normals(geom, upper, so);
  ASSERT_LT(field.local.size(), static_cast<size_t>(geom.num_faces));
  const double kernel = 0.15;
  std::vector<int> faces;
  std::vector<Vec3> points;
  for (int f = 0; f < geom.num_faces; f += 2) {
    faces.push_back(f);
    points.push_back(point_in(geom, f, 0.2, 0.3));
  }
  const std::vector<Vec3> read = smoothed_normals_at(geom, field, faces, points, kernel);
  ASSERT_EQ(read.size(), points.size());
  int outside = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    Vec3 sum(0.0);
    for (int g = 0; g < geom.num_faces; ++g) {
      const auto& c = geom.corners[g];
      const Vec3 a = geom.positions[c[0]], b = geom.positions[c[1]], e = geom.positions[c[2]];
      const Vec3 bary = closest_point_on_triangle(points[i], a, b, e);
      const Vec3 q = bary.x * a + bary.y * b + bary.z * e;
      const double r2 = glm::dot(q - points[i], q - points[i]);
      if (r2 >= kernel * kernel) continue;
      const int at = field.local.find(g);
      if (at < 0) ++outside;
      const Vec3 n = glm::normalize(at < 0 ? geom.frames[g].n : field.normal[at]);
      const double w = 1.0 - r2 / (kernel * kernel);
      sum += geom.face_area[g] * w * w * n;
    }
    EXPECT_LT(glm::length(read[i] - glm::normalize(sum)), 1e-12) << "point " << i;
    EXPECT_LT(glm::length(read[i] - smoothed_normal_at(geom, field, faces[i], points[i], kernel)), 1e-15);
  }
  EXPECT_GT(outside, 0);
}


// The diffusion reaches about 2 x radius around the text, however long the longest face of
// the mesh: a fine plane, alone and with one huge triangle of its own far away, reaches the
// same few faces around its centre.
TEST(SmoothFaceNormals, ReachFollowsTheTextNotTheMeshsLongestEdge) {
  PlaneOptions po;
  po.res_x = po.res_y = 40;  // cells of 0.025
  const Mesh plane = make_plane(po);
  Mesh with_far_face = plane;
  const auto a = with_far_face.add_vertex({0, 0, 10}), b = with_far_face.add_vertex({50, 0, 10}),
             c = with_far_face.add_vertex({0, 50, 10});
  ASSERT_TRUE(with_far_face.add_face(a, b, c).is_valid());
  const MeshGeometry alone = make_mesh_geometry(plane), far = make_mesh_geometry(with_far_face);
  ASSERT_GT(far.max_edge_length, 1000 * alone.max_edge_length);
  std::vector<int> centre;
  for (int f = 0; f < alone.num_faces; ++f)
    if (glm::length(point_in(alone, f, 1.0 / 3, 1.0 / 3)) < 0.03) centre.push_back(f);
  ASSERT_FALSE(centre.empty());
  SmoothNormalsOptions so;
  so.radius = 0.05;
  const size_t reached = smooth_face_normals(alone, centre, so).local.size();
  EXPECT_LT(reached, static_cast<size_t>(alone.num_faces) / 10);
  EXPECT_EQ(smooth_face_normals(far, centre, so).local.size(), reached);
}

}  // namespace
}  // namespace geotext
