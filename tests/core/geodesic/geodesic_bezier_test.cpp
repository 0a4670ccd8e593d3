#include "core/geodesic/geodesic_bezier.h"

#include "tests/core/geodesic/geodesic_test_util.h"
#include "tests/support/exact_sphere.h"

namespace geotext {
namespace {

Vec3 euclid_bezier(const std::vector<Vec3>& c, double t) {
  std::vector<Vec3> p = c;
  while (p.size() > 1) {
    for (size_t i = 0; i + 1 < p.size(); ++i) p[i] = (1 - t) * p[i] + t * p[i + 1];
    p.pop_back();
  }
  return p[0];
}

TEST(GeodesicBezier, LeafPointsEqualTheEuclideanBezierOnAPlane) {
  const MeshGeometry g = make_mesh_geometry(make_plane({.size_x = 2, .size_y = 2, .res_x = 20, .res_y = 20, .jitter = 0.3}));
  const std::vector<Vec3> ctrl = {{-0.8, -0.6, 0}, {-0.3, 0.9, 0}, {0.4, -0.9, 0}, {0.8, 0.5, 0}};
  for (size_t deg : {2u, 3u, 4u}) {
    std::vector<Vec3> c(ctrl.begin(), ctrl.begin() + deg);
    if (deg == 2) c = {ctrl[0], ctrl[3]};
    if (deg == 3) c = {ctrl[0], ctrl[1], ctrl[3]};
    std::vector<SurfacePoint> sp;
    for (const Vec3& x : c) sp.push_back(test::locate(g, x));
    for (int samples : {2, 3, 4, 9}) {
      const BezierResult r = geodesic_bezier(g, sp, {.samples = samples});
      ASSERT_TRUE(r.ok);
      test::expect_valid_path(g, r.path);
      ASSERT_EQ(r.sample_indices.size(), deg == 2 ? 2u : static_cast<size_t>(samples + 1));
      for (size_t k = 0; k < r.sample_indices.size(); ++k) {
        const Vec3 x = position(g, r.path.points[r.sample_indices[k]]);
        EXPECT_LT(glm::length(x - euclid_bezier(c, r.sample_params[k])), 1e-9)
            << "degree " << deg - 1 << " samples " << samples << " k " << k;
      }
    }
    const BezierResult ad = geodesic_bezier(g, sp, {.sampling = BezierSampling::Adaptive});
    ASSERT_TRUE(ad.ok);
    test::expect_valid_path(g, ad.path);
    for (size_t k = 0; k < ad.sample_indices.size(); ++k) {
      const Vec3 x = position(g, ad.path.points[ad.sample_indices[k]]);
      EXPECT_LT(glm::length(x - euclid_bezier(c, ad.sample_params[k])), 1e-9);
    }
    if (deg == 4) {
      EXPECT_GT(ad.sample_indices.size(), 8u);  // the S-curve needs subdividing
    }
  }
}

TEST(GeodesicBezier, StaysOnACurvedSurfaceAndRejectsBadInput) {
  const MeshGeometry g = make_mesh_geometry(make_icosphere({.radius = 1, .subdivisions = 4}));
  std::vector<SurfacePoint> c = {test::locate(g, glm::normalize(Vec3(1, 0, 0.2))),
                                 test::locate(g, glm::normalize(Vec3(1, 0.5, 0.6))),
                                 test::locate(g, glm::normalize(Vec3(0.6, 0.8, 0.1)))};
  for (auto mode : {BezierSampling::Uniform, BezierSampling::Adaptive}) {
    const BezierResult r = geodesic_bezier(g, c, {.sampling = mode});
    ASSERT_TRUE(r.ok);
    test::expect_valid_path(g, r.path);
    EXPECT_LT(glm::length(position(g, r.path.points.front()) - position(g, c[0])), 1e-15);
    EXPECT_LT(glm::length(position(g, r.path.points.back()) - position(g, c[2])), 1e-15);
    for (size_t i = 1; i < r.sample_params.size(); ++i) EXPECT_GT(r.sample_params[i], r.sample_params[i - 1]);
  }
  // The midpoint is the spherical Bezier's (de Casteljau with great circles through the same
  // control points on the exact sphere) within this level's error; the sphere test in
  // geodesic_bezier_sphere_test.cpp checks how it converges.
  const GlerpResult mid = eval_geodesic_bezier(g, c, 0.5);
  EXPECT_FALSE(mid.path_failed);
  std::vector<Vec3> exact;
  for (const SurfacePoint& p : c) exact.push_back(test::onto_sphere(1.0, position(g, p)));
  const double err = glm::length(position(g, mid.point) - test::sphere_bezier(1.0, exact, 0.5));
  RecordProperty("midpoint_error", std::to_string(err));
  EXPECT_LT(err, 2e-3);
  std::vector<SurfacePoint> one = {c[0]};
  EXPECT_THROW(geodesic_bezier(g, one), InputError);
}

// Uniform samples read de Casteljau's first row off paths found once: each sample is still
// exactly the curve's own point at its t (eval_geodesic_bezier), for quadratic and cubic
// controls on a curved surface.
TEST(GeodesicBezier, UniformSamplesAreTheCurvesPointsAtTheirParameters) {
  const MeshGeometry g = make_mesh_geometry(make_icosphere({.radius = 1, .subdivisions = 4}));
  const std::vector<SurfacePoint> cubic = {test::locate(g, glm::normalize(Vec3(1, 0, 0.2))),
                                           test::locate(g, glm::normalize(Vec3(1, 0.5, 0.6))),
                                           test::locate(g, glm::normalize(Vec3(0.6, 0.8, -0.3))),
                                           test::locate(g, glm::normalize(Vec3(0.2, 1, 0.1)))};
  for (size_t n : {3u, 4u}) {
    const std::vector<SurfacePoint> c(cubic.begin(), cubic.begin() + n);
    for (int samples : {1, 3, 4, 7}) {
      const BezierResult r = geodesic_bezier(g, c, {.sampling = BezierSampling::Uniform, .samples = samples});
      ASSERT_TRUE(r.ok);
      ASSERT_EQ(r.sample_indices.size(), static_cast<size_t>(samples + 1));
      for (int k = 0; k <= samples; ++k) {
        const double t = static_cast<double>(k) / samples;
        EXPECT_EQ(r.sample_params[k], t);
        const Vec3 want = position(g, eval_geodesic_bezier(g, c, t).point);
        const Vec3 got = position(g, r.path.points[r.sample_indices[k]]);
        EXPECT_LT(glm::length(got - want), 1e-14) << n << " controls, sample " << k << " of " << samples;
      }
    }
  }
}

}  // namespace
}  // namespace geotext
