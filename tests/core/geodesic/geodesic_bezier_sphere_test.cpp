// Geodesic Beziers on the icosphere converge to the spherical Bezier: de Casteljau with
// great-circle interpolation on the exact sphere through the same control points.
#include "core/geodesic/geodesic_bezier.h"
#include "core/geodesic/surface_query.h"

#include "tests/core/geodesic/geodesic_test_util.h"
#include "tests/support/exact_sphere.h"

namespace geotext {
namespace {

TEST(GeodesicBezier, ConvergesToTheSphericalBezierOnTheSphere) {
  const double R = 2;
  const std::vector<Vec3> dirs = {{1, 0, 0.2}, {1, 0.5, 0.6}, {0.6, 0.8, 0.1}, {0.2, 1, -0.3}};
  for (size_t count : {3u, 4u}) {
    std::vector<double> errors;
    for (int level : {3, 4, 5, 6}) {
      const Mesh mesh = make_icosphere({.radius = R, .subdivisions = level});
      const MeshGeometry g = make_mesh_geometry(mesh);
      const SurfaceQuery query(mesh);
      std::vector<SurfacePoint> c;
      std::vector<Vec3> exact;
      for (size_t i = 0; i < count; ++i) {
        c.push_back(classify(g, query.closest_point(glm::normalize(dirs[i]) * R).point));
        exact.push_back(test::onto_sphere(R, position(g, c.back())));
      }
      const BezierResult r = geodesic_bezier(g, c, {.samples = 8});
      ASSERT_TRUE(r.ok);
      double worst = 0;
      for (size_t k = 0; k < r.sample_indices.size(); ++k) {
        const Vec3 x = position(g, r.path.points[r.sample_indices[k]]);
        worst = std::max(worst, glm::length(x - test::sphere_bezier(R, exact, r.sample_params[k])));
      }
      errors.push_back(worst);
    }
    // Each level halves the edge length: the error falls at every level, by more than 15x
    // over three (measured: 60x for the quadratic, 22x for the cubic).
    for (size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], 0.9 * errors[i - 1]) << "degree " << count - 1 << " level " << i + 3;
    EXPECT_LT(errors.back(), errors.front() / 15) << "degree " << count - 1;
    EXPECT_LT(errors.back(), 5e-4 * R) << "degree " << count - 1;
    RecordProperty("errors_degree_" + std::to_string(count - 1),
                   std::to_string(errors[0]) + " " + std::to_string(errors[1]) + " " + std::to_string(errors[2]) + " " +
                       std::to_string(errors[3]));
  }
}

}  // namespace
}  // namespace geotext
