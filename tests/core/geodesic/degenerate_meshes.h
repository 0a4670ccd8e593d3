// Flat grids with degenerate faces at a known place, for the geodesic and cut tests. Each is
// the unit grid on [-n, n]^2 in the plane z = 0 (every cell split along its rising diagonal)
// with one defect at the origin A = (0, 0), between A, B = (0, 1) and C = (1, 1):
// - Collinear: the edge A-B is split at M = (0, 0.5) on its right side only, and the zero-area
//   face (B, A, M) closes the T-junction (three collinear corners).
// - Coincident: A is split into A and a coincident twin M; the faces right of the line x = 0
//   use M, and two zero-area faces (B, A, M), (A, D, M) with D = (0, -1) join the two fans, as
//   in a scan whose vertex was duplicated along a seam.
// - Needle: the face (A, C, B) is split around M = A + eps * (0.3, 0.6), giving two needles
//   (A, C, M) and (B, A, M) whose short edge A-M is about 0.67 eps long.
// - Triple: A is split into three coincident vertices, one per sector between the rays to
//   (1, 0), (0, 1) and (-1, -1); three zero-area slivers join the sectors and a face whose
//   three corners coincide closes the hole between the slivers.
// The grid is then turned into the plane spanned by `u` and `v` (normal (1, 2, 2) / 3), so a
// default normal such as +z is wrong there. The surface stays intrinsically flat: geodesics
// are straight lines of that plane.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "core/mesh/mesh.h"

namespace geotext::test {

enum class Defect { Collinear, Coincident, Needle, Triple };

struct DegenerateGrid {
  Mesh mesh;
  int a = -1, m = -1;                // vertex ids of A and M (Triple: the second of A's twins)
  int point_face = -1;               // Triple: the face whose corners coincide
  std::vector<int> defect_faces;     // the faces of (nearly) zero area the defect made
  Vec3 u{2.0 / 3.0, 1.0 / 3.0, -2.0 / 3.0};  // unit: where the grid's x axis went
  Vec3 v{-2.0 / 3.0, 2.0 / 3.0, -1.0 / 3.0};  // unit: where its y axis went
  Vec3 normal() const { return glm::cross(u, v); }
  Vec3 at(double x, double y) const { return x * u + y * v; }  // grid point (x, y) in space
  Vec3 dir(double angle) const { return std::cos(angle) * u + std::sin(angle) * v; }
};

inline DegenerateGrid make_degenerate_grid(Defect defect, int n = 3, double eps = 1e-9) {
  const int side = 2 * n + 1;
  std::vector<Vec3> pts;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) pts.push_back({static_cast<double>(i), static_cast<double>(j), 0.0});
  auto id = [&](int i, int j) { return (i + n) * side + (j + n); };
  std::vector<std::array<int, 3>> tris;
  for (int i = -n; i < n; ++i)
    for (int j = -n; j < n; ++j) {
      tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  const int A = id(0, 0), B = id(0, 1), C = id(1, 1), D = id(0, -1);
  const int M = static_cast<int>(pts.size());
  DegenerateGrid out;
  out.a = A;
  out.m = M;
  std::vector<std::array<int, 3>> extra;
  auto replace = [&](std::array<int, 3> face, const std::vector<std::array<int, 3>>& by) {
    for (auto& t : tris)
      if (t == face) {
        t = by[0];
        extra.insert(extra.end(), by.begin() + 1, by.end());
        return;
      }
    ADD_FAILURE() << "make_degenerate_grid: face not found";
  };
  switch (defect) {
    case Defect::Collinear:
      pts.push_back({0.0, 0.5, 0.0});
      replace({A, C, B}, {{A, C, M}, {M, C, B}, {B, A, M}});
      break;
    case Defect::Coincident:
      pts.push_back({0.0, 0.0, 0.0});
      for (auto& t : tris) {
        const bool right = pts[t[0]].x + pts[t[1]].x + pts[t[2]].x > 0.0;
        for (int& v : t)
          if (v == A && right) v = M;
      }
      extra = {{B, A, M}, {A, D, M}};
      break;
    case Defect::Needle:
      pts.push_back({0.3 * eps, 0.6 * eps, 0.0});
      replace({A, C, B}, {{A, C, M}, {C, B, M}, {B, A, M}});
      break;
    case Defect::Triple: {
      pts.push_back({0.0, 0.0, 0.0});
      pts.push_back({0.0, 0.0, 0.0});
      const int A2 = M, A3 = M + 1, R = id(1, 0), Q = id(-1, -1);
      for (auto& t : tris) {
        const Vec3 c = pts[t[0]] + pts[t[1]] + pts[t[2]];
        double ang = std::atan2(c.y, c.x);
        if (ang < 0) ang += 2 * std::acos(-1.0);
        const double deg = ang * 180.0 / std::acos(-1.0);
        for (int& w : t)
          if (w == A) w = deg < 90.0 ? A : deg < 225.0 ? A2 : A3;
      }
      extra = {{A, B, A2}, {A2, Q, A3}, {A3, R, A}, {A, A2, A3}};
      break;
    }
  }
  for (auto& p : pts) p = p.x * out.u + p.y * out.v;
  for (const auto& p : pts) out.mesh.add_vertex(to_om(p));
  tris.insert(tris.end(), extra.begin(), extra.end());
  for (size_t k = 0; k < tris.size(); ++k) {
    const auto& t = tris[k];
    const auto f = out.mesh.add_face(OpenMesh::VertexHandle(t[0]), OpenMesh::VertexHandle(t[1]),
                                     OpenMesh::VertexHandle(t[2]));
    EXPECT_TRUE(f.is_valid()) << "make_degenerate_grid: face " << k << " refused";
  }
  // The defect's faces: those of (nearly) zero area; every grid face has area 1/2.
  for (int f = 0; f < static_cast<int>(tris.size()); ++f) {
    const auto& t = tris[f];
    if (glm::length(glm::cross(pts[t[1]] - pts[t[0]], pts[t[2]] - pts[t[0]])) < 1e-6)
      out.defect_faces.push_back(f);
    if (pts[t[0]] == pts[t[1]] && pts[t[1]] == pts[t[2]]) out.point_face = f;
  }
  return out;
}

}  // namespace geotext::test
