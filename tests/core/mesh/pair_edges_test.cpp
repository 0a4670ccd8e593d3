// Edge pairs of triangle lists against a plain map from each undirected edge to its sides.
#include "core/mesh/pair_edges.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "core/mesh/make_shapes.h"
#include "tests/support/mesh_triangles.h"

namespace geotext {
namespace {

using Tris = std::vector<std::array<int, 3>>;

using test::triangles_of;

int from(const Tris& t, int h) { return t[h / 3][h % 3]; }

// What pair_edges must find, from a map of every edge's sides.
void expect_pairs_of(const Tris& tris, int vertex_count) {
  std::map<std::pair<int, int>, std::vector<int>> sides;
  for (int h = 0; h < 3 * static_cast<int>(tris.size()); ++h) {
    const int a = from(tris, h), b = tris[h / 3][(h % 3 + 1) % 3];
    sides[{std::min(a, b), std::max(a, b)}].push_back(h);
  }
  std::vector<int> opposite(3 * tris.size(), -1);
  int overused = 0, disagreeing = 0;
  for (const auto& [edge, hs] : sides) {
    if (hs.size() > 2) ++overused;
    if (hs.size() != 2) continue;
    opposite[hs[0]] = hs[1];
    opposite[hs[1]] = hs[0];
    disagreeing += from(tris, hs[0]) == from(tris, hs[1]);
  }
  const EdgePairs got = pair_edges(tris, vertex_count);
  EXPECT_EQ(got.opposite, opposite);
  EXPECT_EQ(got.overused_edges, overused);
  EXPECT_EQ(got.disagreeing, disagreeing);
  ASSERT_EQ(got.same_way.size(), opposite.size());
  for (size_t h = 0; h < opposite.size(); ++h)
    EXPECT_EQ(got.same_way[h] != 0, opposite[h] >= 0 && from(tris, h) == from(tris, opposite[h]))
        << "side " << h;
}

TEST(PairEdges, ClosedAndBorderedShapes) {
  for (const Mesh& m : {make_icosphere({.radius = 1, .subdivisions = 2}), make_torus({}),
                        make_plane({.size_x = 2, .size_y = 1, .res_x = 5, .res_y = 3}),
                        make_cylinder({.capped = false})}) {
    const Tris tris = triangles_of(m);
    expect_pairs_of(tris, static_cast<int>(m.n_vertices()));
    const EdgePairs p = pair_edges(tris, static_cast<int>(m.n_vertices()));
    EXPECT_EQ(p.disagreeing, 0);  // shapes come consistently oriented
  }
}

TEST(PairEdges, FinsAndFacesRunningAnEdgeTheSameWay) {
  // Edge 0-1 with three faces; faces 3 and 4 both run 4 -> 5.
  const Tris tris = {{0, 1, 2}, {1, 0, 3}, {0, 1, 6}, {4, 5, 7}, {4, 5, 8}, {5, 4, 9}, {7, 5, 9}};
  expect_pairs_of(tris, 10);
  const EdgePairs p = pair_edges(tris, 10);
  EXPECT_EQ(p.overused_edges, 2);  // 0-1 and 4-5
  EXPECT_EQ(p.opposite[0], -1);
  EXPECT_EQ(p.disagreeing, 0);     // 5-7 / 7-5 agree; the overused edges pair nothing
  const Tris two = {{0, 1, 2}, {0, 1, 3}};
  expect_pairs_of(two, 4);
  EXPECT_EQ(pair_edges(two, 4).disagreeing, 1);
}

// After swapping corners 1 and 2 of some faces, swap_sides gives what pairing the swapped
// triangles gives.
TEST(PairEdges, SwapSidesMatchesPairingTheSwappedFaces) {
  const Mesh m = make_torus({});
  Tris tris = triangles_of(m);
  const int nv = static_cast<int>(m.n_vertices());
  std::mt19937 rng(3);
  std::vector<char> swapped(tris.size());
  for (char& s : swapped) s = static_cast<char>(rng() % 3 == 0);
  EdgePairs pairs = pair_edges(tris, nv);
  for (size_t f = 0; f < tris.size(); ++f)
    if (swapped[f]) std::swap(tris[f][1], tris[f][2]);
  swap_sides(pairs, swapped);
  const EdgePairs want = pair_edges(tris, nv);
  EXPECT_EQ(pairs.opposite, want.opposite);
  EXPECT_EQ(pairs.same_way, want.same_way);
  EXPECT_EQ(pairs.disagreeing, want.disagreeing);
  EXPECT_GT(want.disagreeing, 0);
  // Swapping them back restores the consistent pairing.
  for (size_t f = 0; f < tris.size(); ++f)
    if (swapped[f]) std::swap(tris[f][1], tris[f][2]);
  swap_sides(pairs, swapped);
  EXPECT_EQ(pairs.disagreeing, 0);
  EXPECT_EQ(pairs.opposite, pair_edges(tris, nv).opposite);
}

}  // namespace
}  // namespace geotext
