// Paper Fig. 16: imprinting and embossing keep the sphere's curvature. Gaussian curvature of
// the text's interior vertices by a quadric fit over each vertex's 2-ring (angle defect alone
// reads 0 at vertices inserted inside flat faces): 1/r^2 imprinted, 1/(r + d)^2 on top of a
// vertex-normal emboss.
#include <gtest/gtest.h>

#include <set>

#include "core/patch/apply_patch.h"
#include "core/patch/build_text.h"
#include "core/mesh/make_shapes.h"
#include "core/mesh/mesh_info.h"
#include "tests/core/cut/contour_fixture.h"

namespace geotext {
namespace {

using OpenMesh::VertexHandle;

// Solves the 5x5 normal equations of z = a x^2 + b xy + c y^2 + d x + e y; returns K.
double quadric_gaussian_curvature(const Mesh& m, VertexHandle v, const Vec3& normal) {
  std::set<int> ring;
  for (auto w : m.vv_range(v))
    for (auto u : m.vv_range(w)) ring.insert(u.idx());
  ring.erase(v.idx());
  Vec3 p = to_glm(m.point(v));
  Vec3 n = glm::normalize(normal);
  Vec3 e1 = glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
  Vec3 e2 = glm::cross(n, e1);
  double A[5][6] = {};
  for (int q : ring) {
    Vec3 r = point(m, q) - p;
    double x = glm::dot(r, e1), y = glm::dot(r, e2), z = glm::dot(r, n);
    double row[5] = {x * x, x * y, y * y, x, y};
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) A[i][j] += row[i] * row[j];
      A[i][5] += row[i] * z;
    }
  }
  for (int c = 0; c < 5; ++c) {
    int piv = c;
    for (int r = c + 1; r < 5; ++r)
      if (std::abs(A[r][c]) > std::abs(A[piv][c])) piv = r;
    for (int k = 0; k < 6; ++k) std::swap(A[c][k], A[piv][k]);
    for (int r = 0; r < 5; ++r) {
      if (r == c) continue;
      double f = A[r][c] / A[c][c];
      for (int k = c; k < 6; ++k) A[r][k] -= f * A[c][k];
    }
  }
  double a = A[0][5] / A[0][0], b = A[1][5] / A[1][1], c = A[2][5] / A[2][2];
  double d = A[3][5] / A[3][3], e = A[4][5] / A[4][4];
  double g = 1 + d * d + e * e;
  return (4 * a * c - b * b) / (g * g);
}

// Mean quadric curvature over text vertices whose whole 2-ring lies on text faces that face
// outward (the top, not the walls).
double mean_text_curvature(const Mesh& out, const std::vector<bool>& text, int* count) {
  auto good_face = [&](OpenMesh::FaceHandle f) {
    if (!text[f.idx()]) return false;
    auto c = face_corners(out, f);
    Vec3 n = glm::normalize(glm::cross(point(out, c[1]) - point(out, c[0]), point(out, c[2]) - point(out, c[0])));
    return glm::dot(n, glm::normalize(point(out, c[0]))) > 0.9;
  };
  auto good_vertex = [&](VertexHandle w) {
    for (auto f : out.vf_range(w))
      if (!good_face(f)) return false;
    return true;
  };
  double sum = 0;
  *count = 0;
  for (auto v : out.vertices()) {
    bool ok = good_vertex(v);
    for (auto w : out.vv_range(v)) ok = ok && good_vertex(w);
    if (!ok) continue;
    sum += quadric_gaussian_curvature(out, v, to_glm(out.point(v)));
    ++*count;
  }
  return *count ? sum / *count : 0;
}

TEST(SphereCurvature, ImprintAndEmbossKeepTheCurvature) {
  const double r = 5;
  Mesh sphere = make_icosphere({r, 5});
  test::ContourFixture fx(sphere);
  fx.polygon({{-1.6, -1.4, r}, {1.5, -1.6, r}, {1.6, 1.5, r}, {-1.5, 1.6, r}});
  for (double d : {0.0, 0.4}) {
    BuildOptions opt;
    opt.offset = d;
    BuildReport rep;
    TextPatch patch = build_text(sphere, fx.geom, fx.all(), opt, &rep);
    EXPECT_TRUE(rep.seamless && rep.manifold);
    EXPECT_EQ(rep.self_intersections, 0);
    std::vector<bool> text;
    Mesh out = apply_patch(sphere, patch, &text);
    EXPECT_TRUE(compute_mesh_info(out).closed);
    int n = 0;
    double k = mean_text_curvature(out, text, &n);
    ASSERT_GT(n, 50) << "d = " << d;
    double expected = 1 / ((r + d) * (r + d));
    EXPECT_NEAR(k, expected, 0.02 * expected) << "d = " << d << " over " << n << " vertices";
    // The emboss adds a spherical shell piece: more than area x d, by about (1 + d / r).
    if (d > 0) {
      EXPECT_NEAR(rep.volume_change, rep.text_area * d * (1 + d / r), 0.02 * rep.text_area * d);
    }
  }
}

}  // namespace
}  // namespace geotext
