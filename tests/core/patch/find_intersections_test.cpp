// The exact triangle-pair check: folds that share a vertex or an edge are found, and
// triangles that only touch along what they share are not. Each case has a known answer
// by construction (coordinates chosen so every predicate is exact in double).
#include "core/patch/find_intersections.h"

#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/mesh/make_shapes.h"
#include "core/patch/check_patch.h"

namespace geotext {
namespace {

using Pairs = std::vector<std::pair<int, int>>;
using Tris = std::vector<std::array<int, 3>>;

// A flat fan of six triangles around vertex 0 at the origin, in the plane z = 0, ring
// vertices 1..6 on the unit hexagon, oriented counter-clockwise seen from +z.
std::vector<Vec3> hexagon_fan(Tris& tris) {
  std::vector<Vec3> pos{{0, 0, 0}};
  for (int k = 0; k < 6; ++k) {
    const double a = k * M_PI / 3;
    pos.push_back({std::cos(a), std::sin(a), 0});
  }
  for (int k = 0; k < 6; ++k) tris.push_back({0, 1 + k, 1 + (k + 1) % 6});
  return pos;
}

TEST(FindIntersections, FlatFanTouchesOnlyAlongSharedEdgesAndVertex) {
  Tris tris;
  auto pos = hexagon_fan(tris);
  EXPECT_TRUE(find_intersections(pos, tris).empty());
}

// The fold seen around a single vertex on a CAD part: a patch face sharing the fan's centre
// (only that vertex) is folded back into the plane over a base face. Every pair shares the
// centre, which a test that skips shared-vertex pairs misses.
TEST(FindIntersections, FoldOverAFanSharingOnlyTheCentreIsFound) {
  Tris tris;
  auto pos = hexagon_fan(tris);
  const int first = static_cast<int>(tris.size());
  // New vertices 7, 8 inside the sector of base faces 0 and 1, in the plane.
  pos.push_back({0.5, 0.1, 0});
  pos.push_back({0.3, 0.5, 0});
  tris.push_back({0, 8, 7});  // reversed orientation: folded over, coplanar with the fan
  Pairs p = find_intersections(pos, tris, first);
  ASSERT_FALSE(p.empty());
  for (auto [a, b] : p) {
    EXPECT_LT(a, first);  // a base face ...
    EXPECT_EQ(b, first);  // ... against the folded patch face
  }
}

// The same fold lifted out of the plane: one new corner below, one above, so the opposite
// edge pierces a base face (non-coplanar, shared vertex).
TEST(FindIntersections, NonCoplanarFoldThroughASharedVertexIsFound) {
  Tris tris;
  auto pos = hexagon_fan(tris);
  const int first = static_cast<int>(tris.size());
  pos.push_back({0.5, 0.25, -0.25});
  pos.push_back({0.5, 0.25, 0.25});
  tris.push_back({0, 7, 8});
  Pairs p = find_intersections(pos, tris, first);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], std::make_pair(0, first));  // base face 0 holds the pierced point (0.5, 0.25)
}

// A patch face standing straight up on the fan's centre meets the fan only there: legal.
TEST(FindIntersections, FaceStandingOnTheSharedVertexIsNotReported) {
  Tris tris;
  auto pos = hexagon_fan(tris);
  const int first = static_cast<int>(tris.size());
  pos.push_back({0.5, 0.2, 1});
  pos.push_back({0.3, 0.5, 1});
  tris.push_back({0, 7, 8});
  EXPECT_TRUE(find_intersections(pos, tris, first).empty());
}

// Two triangles sharing an edge: folded flat onto each other they overlap; opened to any
// dihedral angle, or unfolded flat, they do not.
TEST(FindIntersections, SharedEdgeIntersectsOnlyWhenFoldedFlat) {
  std::vector<Vec3> pos{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.5, 0}, {0, -1, 0}, {0.5, 0, 1}};
  EXPECT_EQ(find_intersections(pos, Tris{{0, 1, 2}, {1, 0, 3}}), (Pairs{{0, 1}}));  // same side, flat
  EXPECT_TRUE(find_intersections(pos, Tris{{0, 1, 2}, {1, 0, 4}}).empty());      // opposite sides, flat
  EXPECT_TRUE(find_intersections(pos, Tris{{0, 1, 2}, {1, 0, 5}}).empty());      // a dihedral angle
}

// Touching is intersecting when nothing is shared by index: a coincident vertex with its own
// index, a vertex lying on another triangle, a duplicated face.
TEST(FindIntersections, TouchingWithoutSharingIsReported) {
  std::vector<Vec3> pos{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {-1, 0, 0}, {0, -1, 0},
                        {0.25, 0.25, 0}, {0.25, 0.25, 1}, {1, 1, 1}};
  EXPECT_EQ(find_intersections(pos, Tris{{0, 1, 2}, {3, 4, 5}}), (Pairs{{0, 1}}));  // coincident corners
  EXPECT_EQ(find_intersections(pos, Tris{{0, 1, 2}, {6, 7, 8}}), (Pairs{{0, 1}}));  // corner on a face
  EXPECT_EQ(find_intersections(pos, Tris{{0, 1, 2}, {0, 2, 1}}), (Pairs{{0, 1}}));  // duplicate, flipped
}

TEST(FindIntersections, DegenerateTestedTriangleIsReportedAndContextOnesAreSkipped) {
  std::vector<Vec3> pos{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {5, 5, 5}, {6, 5, 5}, {5, 6, 5}};
  Tris tris{{0, 1, 2}, {4, 5, 6}, {0, 1, 2}};  // collinear context, a far triangle, collinear tested
  EXPECT_EQ(find_intersections(pos, tris, 1), (Pairs{{2, 2}}));
}

TEST(FindIntersections, ContextPairsAreNotTested) {
  std::vector<Vec3> pos{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, -1}, {0.2, 0.2, 1}, {1, 1, 0},
                        {5, 5, 5}, {6, 5, 5}, {5, 6, 5}};
  // Triangles 0 and 1 pierce each other but are both context; 2 is far from both.
  Tris tris{{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
  EXPECT_TRUE(find_intersections(pos, tris, 2).empty());
  EXPECT_EQ(find_intersections(pos, tris, 1), (Pairs{{0, 1}}));
}

// Across groups only: pairs within one group are each group's own check's, and a degenerate
// triangle is skipped.
TEST(FindIntersections, AcrossGroupsReportsOnlyPairsOfDifferentGroups) {
  std::vector<Vec3> pos{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, -1}, {0.2, 0.2, 1}, {1, 1, 0},
                        {0.6, 0.1, -1}, {0.6, 0.1, 1}, {0.1, 0.6, 0}, {2, 0, 0}};
  // 0 (in z = 0), 1 (in x = y) and 2 (in x + y = 0.7) pierce one another; 3 is collinear.
  Tris tris{{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {0, 1, 9}};
  EXPECT_EQ(find_intersections(pos, tris), (Pairs{{0, 1}, {0, 2}, {1, 2}, {3, 3}}));
  EXPECT_EQ(find_intersections_across(pos, tris, {0, 0, 1, 2}), (Pairs{{0, 2}, {1, 2}}));
  EXPECT_EQ(find_intersections_across(pos, tris, {0, 1, 1, 2}), (Pairs{{0, 1}, {0, 2}}));
  EXPECT_TRUE(find_intersections_across(pos, tris, {5, 5, 5, 2}).empty());
}

// The mesh-level entry point sees the same: two separate tetrahedra are clean, and moved
// into each other they are not (every face pair within one tetrahedron shares an edge).
TEST(FindIntersections, MeshEntryPointOnTwoTetrahedra) {
  Mesh m;
  std::vector<Mesh::VertexHandle> v;
  for (double x : {0.0, 5.0})
    for (Vec3 p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)})
      v.push_back(m.add_vertex(Mesh::Point(p.x + x, p.y, p.z)));
  for (int o : {0, 4}) {
    m.add_face(v[o + 0], v[o + 2], v[o + 1]);
    m.add_face(v[o + 0], v[o + 1], v[o + 3]);
    m.add_face(v[o + 0], v[o + 3], v[o + 2]);
    m.add_face(v[o + 1], v[o + 2], v[o + 3]);
  }
  EXPECT_TRUE(find_self_intersections(m).empty());
  for (int k = 4; k < 8; ++k) m.set_point(v[k], m.point(v[k]) - Mesh::Point(4.8, -0.1, -0.1));
  EXPECT_FALSE(find_self_intersections(m).empty());
}


// Pairs sharing one corner, on a small integer grid so that many are exactly coplanar, touch
// along a side or fold over one another: each answer is compared with CGAL's own exact
// do_intersect of one triangle with the other's side opposite the shared corner (how
// CGAL::Polygon_mesh_processing judges shared-vertex pairs), whatever shortcut the check takes.
TEST(FindIntersections, SharedCornerPairsAgreeWithCgalOnAGrid) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> c(-2, 2);
  int checked = 0, coplanar = 0, hits = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const bool flat = trial % 2 == 0;  // every point in z = 0
    std::vector<Vec3> pos(5);
    for (auto& p : pos) p = Vec3(c(rng), c(rng), flat ? 0 : c(rng));
    pos[0] = Vec3(0, 0, 0);
    auto pt = [&](int i) { return K::Point_3(pos[i].x, pos[i].y, pos[i].z); };
    if (CGAL::collinear(pt(0), pt(1), pt(2)) || CGAL::collinear(pt(0), pt(3), pt(4))) continue;
    bool distinct = true;
    for (int i = 1; i < 5; ++i)
      for (int j = i + 1; j < 5; ++j) distinct = distinct && pos[i] != pos[j];
    if (!distinct) continue;  // a second shared position would be a touch by coordinates
    const K::Triangle_3 A(pt(0), pt(1), pt(2)), B(pt(0), pt(3), pt(4));
    const bool expected = CGAL::do_intersect(A, K::Segment_3(pt(3), pt(4))) ||
                          CGAL::do_intersect(B, K::Segment_3(pt(1), pt(2)));
    const bool found = !find_intersections(pos, Tris{{0, 1, 2}, {0, 3, 4}}).empty();
    ASSERT_EQ(found, expected) << "trial " << trial;
    ++checked;
    coplanar += flat;
    hits += expected;
  }
  EXPECT_GT(checked, 10000);
  EXPECT_GT(coplanar, 5000);
  EXPECT_GT(hits, 1000);
  EXPECT_LT(hits, checked - 1000);
}

// The same for pairs sharing an edge p-q, against CGAL's rule for them (they overlap beyond
// the edge exactly when coplanar with the free corners on the same side).
TEST(FindIntersections, SharedEdgePairsAgreeWithCgalOnAGrid) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> c(-2, 2);
  int checked = 0, hits = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const bool flat = trial % 2 == 0;
    std::vector<Vec3> pos(4);
    for (auto& p : pos) p = Vec3(c(rng), c(rng), flat ? 0 : c(rng));
    auto pt = [&](int i) { return K::Point_3(pos[i].x, pos[i].y, pos[i].z); };
    if (CGAL::collinear(pt(0), pt(1), pt(2)) || CGAL::collinear(pt(0), pt(1), pt(3)) || pos[2] == pos[3])
      continue;
    const bool expected = CGAL::coplanar(pt(0), pt(1), pt(2), pt(3)) &&
                          CGAL::coplanar_orientation(pt(0), pt(1), pt(2), pt(3)) == CGAL::POSITIVE;
    const bool found = !find_intersections(pos, Tris{{0, 1, 2}, {1, 0, 3}}).empty();
    ASSERT_EQ(found, expected) << "trial " << trial;
    ++checked;
    hits += expected;
  }
  EXPECT_GT(checked, 10000);
  EXPECT_GT(hits, 1000);
  EXPECT_LT(hits, checked - 1000);
}

// A whole mesh (the base check's case: every box against every box, the segment tree splitting
// at its large cutoff) finds exactly the pairs a search of the faces near the crossing alone
// finds. A big sphere (81,920 faces) with a small one through its surface at (1, 0, 0).
TEST(FindIntersections, WholeMeshSearchFindsWhatASearchOfTheCrossingFinds) {
  const Mesh big = make_icosphere({.radius = 1, .subdivisions = 6});
  const Mesh small = make_icosphere({.radius = 0.1, .subdivisions = 2});
  std::vector<Vec3> pos;
  Tris tris;
  for (const Mesh* m : {&big, &small}) {
    const int first = static_cast<int>(pos.size());
    const Vec3 shift = m == &small ? Vec3(1, 0, 0) : Vec3(0);
    for (auto v : m->vertices()) pos.push_back(to_glm(m->point(v)) + shift);
    for (auto f : m->faces()) {
      const auto c = face_corners(*m, f);
      tris.push_back({c[0] + first, c[1] + first, c[2] + first});
    }
  }
  const Pairs all = find_intersections(pos, tris);
  ASSERT_FALSE(all.empty());
  // The faces within 0.2 of the crossing, searched alone.
  Tris near;
  std::vector<int> index;
  for (int f = 0; f < static_cast<int>(tris.size()); ++f) {
    const Vec3 c = (pos[tris[f][0]] + pos[tris[f][1]] + pos[tris[f][2]]) / 3.0;
    if (glm::length(c - Vec3(1, 0, 0)) < 0.2) {
      near.push_back(tris[f]);
      index.push_back(f);
    }
  }
  ASSERT_LT(near.size(), 5000u);
  Pairs want;
  for (auto [a, b] : find_intersections(pos, near)) want.push_back({index[a], index[b]});
  std::sort(want.begin(), want.end());
  EXPECT_EQ(all, want);
}

// A large search is cut at the median of the boxes' x centres, the halves searched side by
// side and the pairs across the cut among the boxes reaching over it. Small spheres through a
// big one's surface all around its equator and at its pole: the cuts (x = 0 first, then the
// halves' medians) run through several crossings. One piece (an arena of one thread: no cut)
// and three levels of cuts (an arena of four) find the same pairs, and those are the pairs
// each crossing's faces give searched alone.
TEST(FindIntersections, ACutSearchFindsThePairsOfOneSearch) {
  const Mesh big = make_icosphere({.radius = 1, .subdivisions = 6});
  const Mesh small = make_icosphere({.radius = 0.1, .subdivisions = 2});
  std::vector<Vec3> pos;
  Tris tris;
  std::vector<Vec3> centres;
  for (int k = 0; k < 8; ++k) centres.push_back({std::cos(k * M_PI / 4), std::sin(k * M_PI / 4), 0});
  centres.push_back({0, 0, 1});
  auto add = [&](const Mesh& m, Vec3 shift) {
    const int first = static_cast<int>(pos.size());
    for (auto v : m.vertices()) pos.push_back(to_glm(m.point(v)) + shift);
    for (auto f : m.faces()) {
      const auto c = face_corners(m, f);
      tris.push_back({c[0] + first, c[1] + first, c[2] + first});
    }
  };
  add(big, Vec3(0));
  const int big_faces = static_cast<int>(tris.size());
  for (const Vec3& c : centres) add(small, c);

  Pairs one_piece, cut;
  tbb::task_arena(1).execute([&] { one_piece = find_intersections(pos, tris); });
  tbb::task_arena(4).execute([&] { cut = find_intersections(pos, tris); });
  ASSERT_FALSE(one_piece.empty());
  EXPECT_EQ(cut, one_piece);

  Pairs want;
  for (const Vec3& centre : centres) {
    Tris near;
    std::vector<int> index;
    for (int f = 0; f < static_cast<int>(tris.size()); ++f) {
      const Vec3 c = (pos[tris[f][0]] + pos[tris[f][1]] + pos[tris[f][2]]) / 3.0;
      if (glm::length(c - centre) < 0.2) {
        near.push_back(tris[f]);
        index.push_back(f);
      }
    }
    const Pairs found = find_intersections(pos, near);
    EXPECT_FALSE(found.empty()) << "the sphere at " << centre.x << ", " << centre.y;
    for (auto [a, b] : found) want.push_back({index[a], index[b]});
  }
  std::sort(want.begin(), want.end());
  EXPECT_EQ(cut, want);
  for (auto [a, b] : cut) EXPECT_TRUE(a < big_faces && b >= big_faces) << a << " " << b;
}

// A patch and its context searched in halves side by side (`cut`, as for a text built in one
// piece) give the pairs of one search: small spheres (the patch) through the faces of a big
// one near them (the context), with some faces of the context far from any crossing.
TEST(FindIntersections, ACutPatchSearchFindsThePairsOfOneSearch) {
  const Mesh big = make_icosphere({.radius = 1, .subdivisions = 5});
  const Mesh small = make_icosphere({.radius = 0.1, .subdivisions = 2});
  std::vector<Vec3> pos;
  Tris tris;
  for (auto v : big.vertices()) pos.push_back(to_glm(big.point(v)));
  for (auto f : big.faces()) {
    const auto c = face_corners(big, f);
    const Vec3 centre = (pos[c[0]] + pos[c[1]] + pos[c[2]]) / 3.0;
    if (centre.z > 0.6) tris.push_back(c);  // the context: a cap around the pole
  }
  const int first = static_cast<int>(tris.size());
  for (const Vec3& at : {Vec3(0, 0, 1), Vec3(0.3, 0, 0.954), Vec3(0, -0.3, 0.954)}) {
    const int base = static_cast<int>(pos.size());
    for (auto v : small.vertices()) pos.push_back(to_glm(small.point(v)) + at);
    for (auto f : small.faces()) {
      const auto c = face_corners(small, f);
      tris.push_back({c[0] + base, c[1] + base, c[2] + base});
    }
  }
  ASSERT_GT(tris.size(), 1500u);
  Pairs whole, cut;
  tbb::task_arena(4).execute([&] {
    whole = find_intersections(pos, tris, first);
    cut = find_intersections(pos, tris, first, nullptr, true);
  });
  ASSERT_FALSE(whole.empty());
  EXPECT_EQ(cut, whole);
  for (auto [a, b] : whole) EXPECT_GE(b, first);  // no pair of two context faces
}

// The sorted sweep compares the boxes across its axis in floats. Two triangles that cross
// where their boxes overlap by less than a float's resolution there (a billionth below z = 1,
// the sweep running along x) are still found, and the same two a billionth apart are not.
// A: in the plane y = 0, below x / 4 + z = 1; B: flat at height h, reaching x = 0.5 at y = 0,
// so B crosses A where h < 1 (for x up to 4 (1 - h)) and misses it where h > 1.
TEST(FindIntersections, BoxesOverlappingBelowFloatResolutionAreCompared) {
  auto soup = [](double h) {
    return std::vector<Vec3>{{0, 0, 0}, {4, 0, 0}, {0, 0, 1}, {-1, -1, h}, {-1, 1, h}, {0.5, 0, h}};
  };
  const Tris tris{{0, 1, 2}, {3, 4, 5}};
  EXPECT_EQ(find_intersections(soup(1 - 1e-9), tris), (Pairs{{0, 1}}));
  EXPECT_TRUE(find_intersections(soup(1 + 1e-9), tris).empty());
}


// Triangles with no shared corner meet exactly when CGAL's triangle test says so, closed
// boxes that only touch included: every pair of a soup on an integer grid (many boxes and
// triangles touching exactly), against a test of all pairs. Small triangles (a few dozen
// boxes overlap each along any axis: the sorted sweep) and long ones through one small
// region (each box meets nearly all: the segment tree) alike.
TEST(FindIntersections, EveryPairOfASoupThatMeetsIsFound) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  for (const auto& [spread, reach] : {std::pair{12, 2}, std::pair{4, 40}}) {
    std::mt19937 rng(7 + reach);
    std::uniform_int_distribution<int> at(0, spread), step(-reach, reach);
    std::vector<Vec3> pos;
    Tris tris;
    std::vector<K::Triangle_3> cgal;
    while (tris.size() < 700) {
      const Vec3 c(at(rng), at(rng), at(rng));
      const Vec3 a = c + Vec3(step(rng), step(rng), step(rng)), b = c + Vec3(step(rng), step(rng), step(rng));
      const K::Triangle_3 t({c.x, c.y, c.z}, {a.x, a.y, a.z}, {b.x, b.y, b.z});
      if (t.is_degenerate()) continue;
      const int first = static_cast<int>(pos.size());
      pos.insert(pos.end(), {c, a, b});
      tris.push_back({first, first + 1, first + 2});
      cgal.push_back(t);
    }
    Pairs want;
    for (int i = 0; i < static_cast<int>(cgal.size()); ++i)
      for (int j = i + 1; j < static_cast<int>(cgal.size()); ++j)
        if (CGAL::do_intersect(cgal[i], cgal[j])) want.push_back({i, j});
    ASSERT_GT(want.size(), 200u) << "reach " << reach;
    EXPECT_EQ(find_intersections(pos, tris), want) << "reach " << reach;
    // A context of the first half: only pairs with a triangle of the second.
    const int first_tested = static_cast<int>(tris.size() / 2);
    Pairs tested;
    for (auto [a, b] : want)
      if (b >= first_tested) tested.push_back({a, b});
    EXPECT_EQ(find_intersections(pos, tris, first_tested), tested) << "reach " << reach;
  }
}


// Triangles that share no corner, all within a few units in the last place of one tilted
// plane and crossing each other in it: whether a pair meets turns on the last bits of the
// coordinates, which plain double arithmetic gets wrong. Every pair against CGAL's exact
// triangle test.
TEST(FindIntersections, NearlyCoplanarPairsAreDecidedExactly) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> at(0.0, 1.0), hair(-3e-16, 3e-16);
  std::vector<Vec3> pos;
  Tris tris;
  std::vector<K::Triangle_3> cgal;
  while (tris.size() < 300) {
    const Vec3 c(at(rng), at(rng), 0.0);
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = c + 0.2 * Vec3(at(rng) - 0.5, at(rng) - 0.5, 0.0);
      p[k].z = 0.5 + 0.3 * p[k].x + 0.2 * p[k].y + hair(rng);  // a tilted plane: rounding everywhere
    }
    const K::Triangle_3 t({p[0].x, p[0].y, p[0].z}, {p[1].x, p[1].y, p[1].z}, {p[2].x, p[2].y, p[2].z});
    if (t.is_degenerate()) continue;
    const int first = static_cast<int>(pos.size());
    pos.insert(pos.end(), {p[0], p[1], p[2]});
    tris.push_back({first, first + 1, first + 2});
    cgal.push_back(t);
  }
  Pairs want;
  int apart = 0;
  for (int i = 0; i < static_cast<int>(cgal.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(cgal.size()); ++j) {
      if (CGAL::do_intersect(cgal[i], cgal[j])) {
        want.push_back({i, j});
      } else if (CGAL::do_overlap(cgal[i].bbox(), cgal[j].bbox())) {
        ++apart;
      }
    }
  ASSERT_GT(want.size(), 100u);
  ASSERT_GT(apart, 100);  // pairs whose boxes meet but which do not: some just miss
  EXPECT_EQ(find_intersections(pos, tris), want);
}

}  // namespace
}  // namespace geotext
