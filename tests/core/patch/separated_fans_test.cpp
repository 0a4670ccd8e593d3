// Fans shown apart around a vertex: flat and smooth fans are, fans that fold, stand edge-on or
// wind around more than once are not, and whatever a fan shows, the exact pair check finds
// what CGAL's own tests of every pair find (random fans on a small grid).
#include "core/patch/separated_fans.h"

#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <cmath>
#include <random>

#include "core/patch/find_intersections.h"

namespace geotext {
namespace {

using Tris = std::vector<std::array<int, 3>>;

// Triangles (0, i, i + 1) around vertex 0 at the origin, spokes 1..n at the given angles
// (degrees) and heights; closed: a last triangle (0, n, 1).
struct Fan {
  std::vector<Vec3> pos{{0, 0, 0}};
  Tris tris;
};
Fan fan(const std::vector<double>& degrees, const std::vector<double>& heights, bool closed) {
  Fan f;
  for (size_t i = 0; i < degrees.size(); ++i) {
    const double a = degrees[i] * M_PI / 180;
    f.pos.push_back({std::cos(a), std::sin(a), heights[i]});
  }
  const int n = static_cast<int>(degrees.size());
  for (int i = 1; i < n; ++i) f.tris.push_back({0, i, i + 1});
  if (closed) f.tris.push_back({0, n, 1});
  return f;
}

std::vector<uint8_t> separated(const Fan& f) {
  return separated_fans(f.pos, f.tris, std::vector<uint8_t>(f.tris.size(), 1));
}

TEST(SeparatedFans, AFlatHexagonIsApartAtItsCentreAndAtItsRim) {
  const Fan f = fan({0, 60, 120, 180, 240, 300}, std::vector<double>(6, 0.0), true);
  const auto s = separated(f);
  EXPECT_EQ(s[0], 1);
  for (int v = 1; v <= 6; ++v) EXPECT_EQ(s[v], 1) << "rim vertex " << v;  // two triangles each
  EXPECT_TRUE(find_intersections(f.pos, f.tris).empty());
}

TEST(SeparatedFans, AFanOnAConeIsApart) {
  std::vector<double> deg, h;
  for (int k = 0; k < 9; ++k) deg.push_back(40.0 * k), h.push_back(-0.7);
  EXPECT_EQ(separated(fan(deg, h, true))[0], 1);
}

// Five wedges of 144 degrees: every one turns the right way, but around twice, so the
// triangles overlap in the plane.
TEST(SeparatedFans, AFanWindingTwiceIsNotApartAndItsOverlapsAreFound) {
  const Fan f = fan({0, 144, 288, 72, 216}, std::vector<double>(5, 0.0), true);
  EXPECT_EQ(separated(f)[0], 0);
  EXPECT_FALSE(find_intersections(f.pos, f.tris).empty());
}

// A ramp going round one and a half times, rising: apart in space, but its projection
// overlaps itself, so the fan is left to the pair test, which finds nothing.
TEST(SeparatedFans, ARampOverlappingItselfInProjectionIsLeftToThePairTest) {
  std::vector<double> deg, h;
  for (int k = 0; k <= 9; ++k) deg.push_back(60.0 * k), h.push_back(0.5 * k);
  const Fan f = fan(deg, h, false);
  EXPECT_EQ(separated(f)[0], 0);
  EXPECT_TRUE(find_intersections(f.pos, f.tris).empty());
  // Less than a turn of it is apart.
  const Fan part = fan({0, 60, 120, 180, 240, 300}, {0, 0.5, 1, 1.5, 2, 2.5}, false);
  EXPECT_EQ(separated(part)[0], 1);
}

TEST(SeparatedFans, ATriangleTurnedOverOrEdgeOnIsNotApart) {
  Fan folded = fan({0, 60, 120, 180, 240, 300}, std::vector<double>(6, 0.0), true);
  std::swap(folded.tris[2][1], folded.tris[2][2]);  // one triangle reversed
  EXPECT_EQ(separated(folded)[0], 0);
  // Standing on the centre, edge-on to the projection: spokes 2 and 3 straight above 1.
  Fan standing;
  standing.pos = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 1, 0}};
  standing.tris = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_EQ(separated(standing)[0], 0);
}

TEST(SeparatedFans, TwoChainsOrUnusableTrianglesAreNotTakenAsOneFan) {
  // Two separate wedges at the centre (a bow-tie): not one chain.
  Fan bow;
  bow.pos = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  bow.tris = {{0, 1, 2}, {0, 3, 4}};
  EXPECT_EQ(separated(bow)[0], 0);
  // The hexagon with one triangle unusable is an open fan of five: still apart.
  const Fan f = fan({0, 60, 120, 180, 240, 300}, std::vector<double>(6, 0.0), true);
  std::vector<uint8_t> usable(f.tris.size(), 1);
  usable[3] = 0;
  EXPECT_EQ(separated_fans(f.pos, f.tris, usable)[0], 1);
  // The same triangle twice: not apart (they overlap).
  Fan twice = f;
  twice.tris.push_back(twice.tris[0]);
  EXPECT_EQ(separated(twice)[0], 0);
}

// Random fans around the origin on a small integer grid (many coplanar, folded, touching or
// wound-over spokes): the pairs find_intersections reports are those CGAL's exact tests of
// every pair give by the rules of CGAL::Polygon_mesh_processing::self_intersections, and a
// fan shown apart has none.
TEST(SeparatedFans, RandomFansAgreeWithCgalPairByPair) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> c(-3, 3), count(3, 8), coin(0, 1);
  int apart = 0, overlapping = 0, trials = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const int n = count(rng);
    const bool flat = coin(rng), closed = coin(rng), regular = trial % 3 != 0;
    Fan f;
    // Spokes roughly around the circle (so that many fans are apart), jittered on the grid,
    // or anywhere on it (most of those fold or wind over).
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      if (regular)
        f.pos.push_back({std::round(3 * std::cos(a)) + (coin(rng) ? c(rng) / 3 : 0),
                         std::round(3 * std::sin(a)) + (coin(rng) ? c(rng) / 3 : 0), flat ? 0 : c(rng) / 2});
      else
        f.pos.push_back({c(rng), c(rng), flat ? 0 : c(rng)});
    }
    for (int i = 1; i < n; ++i) f.tris.push_back({0, i, i + 1});
    if (closed) f.tris.push_back({0, n, 1});
    auto pt = [&](int i) { return K::Point_3(f.pos[i].x, f.pos[i].y, f.pos[i].z); };
    bool ok = true;
    for (const auto& t : f.tris) ok = ok && !CGAL::collinear(pt(t[0]), pt(t[1]), pt(t[2]));
    for (int i = 1; i <= n && ok; ++i)
      for (int j = i + 1; j <= n; ++j) ok = ok && f.pos[i] != f.pos[j];
    if (!ok) continue;
    ++trials;
    std::vector<std::pair<int, int>> want;
    const int T = static_cast<int>(f.tris.size());
    for (int a = 0; a < T; ++a)
      for (int b = a + 1; b < T; ++b) {
        const auto &ta = f.tris[a], &tb = f.tris[b];
        const K::Triangle_3 A(pt(ta[0]), pt(ta[1]), pt(ta[2])), B(pt(tb[0]), pt(tb[1]), pt(tb[2]));
        int shared_b = -1;  // the corner of b that a shares besides the centre
        for (int k = 1; k < 3; ++k)
          if (tb[k] == ta[1] || tb[k] == ta[2]) shared_b = k;
        bool meet;
        if (shared_b >= 0) {  // an edge from the centre: folded flat onto each other
          const int s = tb[shared_b];
          const int r = ta[1] == s ? ta[2] : ta[1], q = tb[3 - shared_b];
          meet = CGAL::coplanar(pt(0), pt(s), pt(r), pt(q)) &&
                 CGAL::coplanar_orientation(pt(0), pt(s), pt(r), pt(q)) == CGAL::POSITIVE;
        } else {  // the centre alone: the side opposite it in one meets the other
          meet = CGAL::do_intersect(A, K::Segment_3(pt(tb[1]), pt(tb[2]))) ||
                 CGAL::do_intersect(B, K::Segment_3(pt(ta[1]), pt(ta[2])));
        }
        if (meet) want.push_back({a, b});
      }
    const bool shown_apart = separated(f)[0];
    if (shown_apart) {
      EXPECT_TRUE(want.empty()) << "trial " << trial << ": a fan shown apart overlaps";
    }
    ASSERT_EQ(find_intersections(f.pos, f.tris), want) << "trial " << trial;
    apart += shown_apart;
    overlapping += !want.empty();
  }
  RecordProperty("trials", trials);
  RecordProperty("apart", apart);
  RecordProperty("overlapping", overlapping);
  EXPECT_GT(trials, 3000);
  EXPECT_GT(apart, 500);
  EXPECT_GT(overlapping, 500);
}

}  // namespace
}  // namespace geotext
