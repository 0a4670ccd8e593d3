// Per-face triangulation: the path without crossings against CGAL's constraint hierarchy on
// random outline polylines through a face, and the cases that must take the general path.
#include "core/cut/triangulate_face_cdt.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <tuple>

namespace geotext {
namespace {

// A face chart: corners (0, 0), (1, 0), (0.3, 0.8), with edge points at parameters `s` on
// each edge, as embed_contours lays the outline out.
struct Face {
  FaceTriangulationInput in;
  int on_edge(int edge, double s) {
    const Vec2 q[3] = {{0, 0}, {1, 0}, {0.3, 0.8}};
    in.points.push_back(q[edge] + s * (q[(edge + 1) % 3] - q[edge]));
    return static_cast<int>(in.points.size()) - 1;
  }
  int inside(Vec2 p) {
    in.points.push_back(p);
    return static_cast<int>(in.points.size()) - 1;
  }
};

double signed_area(const FaceTriangulation& t, const std::array<int, 3>& f) {
  const Vec2 a = t.points[f[0]], b = t.points[f[1]], c = t.points[f[2]];
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
}

std::set<std::array<int, 3>> triangle_set(const FaceTriangulation& t) {
  std::set<std::array<int, 3>> out;
  for (std::array<int, 3> f : t.triangles) {
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    out.insert(f);
  }
  return out;
}

std::multiset<std::tuple<int, int, int>> subsegment_set(const FaceTriangulation& t) {
  std::multiset<std::tuple<int, int, int>> out;
  for (const FaceSubsegment& s : t.subsegments)
    for (int k : s.constraints) out.insert(k >= 0 ? std::tuple{s.a, s.b, k} : std::tuple{s.b, s.a, -1 - k});
  return out;
}

// One face crossed by one or two polylines, each from a point on one edge to a point on
// another through up to four points inside; the outline is the corners and edge points, CCW.
Face random_face(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Face f;
  std::vector<std::pair<double, int>> edge_points[3];  // per edge: (parameter, point)
  std::vector<std::vector<int>> lines;
  const int count = 1 + static_cast<int>(u(rng) * 2);
  for (int l = 0; l < count; ++l) {
    const int e0 = static_cast<int>(u(rng) * 3) % 3, e1 = (e0 + 1 + static_cast<int>(u(rng) * 2)) % 3;
    const double s0 = 0.1 + 0.8 * u(rng), s1 = 0.1 + 0.8 * u(rng);
    const int a = f.on_edge(e0, s0), b = f.on_edge(e1, s1);
    edge_points[e0].push_back({s0, a});
    edge_points[e1].push_back({s1, b});
    const Vec2 pa = f.in.points[a], pb = f.in.points[b];
    const Vec2 side = Vec2(-(pb - pa).y, (pb - pa).x);
    std::vector<int> line{a};
    const int inner = static_cast<int>(u(rng) * 5);
    for (int i = 1; i <= inner; ++i) {
      const double t = double(i) / (inner + 1);
      line.push_back(f.inside(pa + t * (pb - pa) + 0.15 * (u(rng) - 0.5) * t * (1 - t) * side));
    }
    line.push_back(b);
    lines.push_back(line);
  }
  for (int e = 0; e < 3; ++e) {
    f.in.boundary.push_back(f.on_edge(e, 0.0));
    std::sort(edge_points[e].begin(), edge_points[e].end());
    for (const auto& [s, p] : edge_points[e]) f.in.boundary.push_back(p);
  }
  for (const auto& line : lines)
    for (size_t i = 0; i + 1 < line.size(); ++i) f.in.constraints.push_back({line[i], line[i + 1]});
  return f;
}

TEST(TriangulateFaceCdt, WithoutCrossingsMatchesTheConstraintHierarchy) {
  std::mt19937 rng(20261224);
  int compared = 0, refused = 0;
  for (int n = 0; n < 400; ++n) {
    const Face f = random_face(rng);
    const FaceTriangulation general = triangulate_face_with_crossings(f.in);
    const std::optional<FaceTriangulation> simple = triangulate_face_without_crossings(f.in);
    if (!simple) {
      // Refused only where the chords do cross: the general path then adds points.
      ++refused;
      EXPECT_GT(general.points.size(), f.in.points.size()) << "face " << n;
      continue;
    }
    ++compared;
    EXPECT_EQ(general.points.size(), f.in.points.size()) << "face " << n;
    EXPECT_EQ(triangle_set(*simple), triangle_set(general)) << "face " << n;
    EXPECT_EQ(subsegment_set(*simple), subsegment_set(general)) << "face " << n;
    double area = 0;
    for (const auto& t : simple->triangles) {
      EXPECT_GT(signed_area(*simple, t), 0.0) << "face " << n;
      area += signed_area(*simple, t);
    }
    EXPECT_NEAR(area, 0.4, 1e-12) << "face " << n;  // the chart triangle's area
  }
  EXPECT_GT(compared, 250);  // 295 with this seed
  EXPECT_GT(refused, 0);  // two polylines do cross now and then
}

TEST(TriangulateFaceCdt, CrossingChordsTakeTheGeneralPath) {
  Face f;
  const int a = f.on_edge(0, 0.5), b = f.on_edge(1, 0.5), c = f.on_edge(1, 0.2), d = f.on_edge(2, 0.5);
  f.in.boundary = {f.on_edge(0, 0.0), a, f.on_edge(1, 0.0), c, b, f.on_edge(2, 0.0), d};
  f.in.constraints = {{a, b}, {c, d}};  // (0.5, 0) -> (0.65, 0.4) and (0.86, 0.16) -> (0.15, 0.4)
  EXPECT_FALSE(triangulate_face_without_crossings(f.in).has_value());
  const FaceTriangulation t = triangulate_face_cdt(f.in);
  ASSERT_EQ(t.points.size(), f.in.points.size() + 1);  // the crossing
  EXPECT_EQ(t.subsegments.size(), 4u);
}

TEST(TriangulateFaceCdt, AChordThroughAnotherPointTakesTheGeneralPath) {
  Face f;
  f.in.boundary = {f.on_edge(0, 0.0), f.on_edge(1, 0.0), f.on_edge(2, 0.0)};
  const int a = f.inside({0.25, 0.25}), b = f.inside({0.75, 0.25});
  const int mid = f.inside({0.5, 0.25});  // on chord a -> b, exactly
  f.in.constraints = {{a, b}};
  EXPECT_FALSE(triangulate_face_without_crossings(f.in).has_value());
  const FaceTriangulation t = triangulate_face_cdt(f.in);
  EXPECT_EQ(t.points.size(), f.in.points.size());
  std::set<int> ends;
  for (const FaceSubsegment& s : t.subsegments) ends.insert(s.a), ends.insert(s.b);
  EXPECT_EQ(t.subsegments.size(), 2u);  // split at the point it runs through
  EXPECT_TRUE(ends.count(mid));
}

}  // namespace
}  // namespace geotext
