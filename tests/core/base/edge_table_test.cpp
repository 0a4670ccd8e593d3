// Edge tables against the map semantics they replace: the last value wins, counts add up,
// missing edges and vertices beyond the table answer -1.
#include "core/base/edge_table.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace geotext {
namespace {

TEST(EdgeTable, FindsTheLastValueOfAnEdgeAndCountsItsEntries) {
  const EdgeTable t(4, {{0, 1, 7}, {1, 0, 8}, {0, 1, 9}, {2, 3, 0}, {0, 2, 5}});
  EXPECT_EQ(t.find(0, 1), 9);
  EXPECT_EQ(t.find(1, 0), 8);
  EXPECT_EQ(t.find(2, 3), 0);
  EXPECT_EQ(t.find(3, 2), -1);
  EXPECT_EQ(t.find(0, 3), -1);
  EXPECT_EQ(t.count(0, 1), 2);
  EXPECT_EQ(t.count(1, 0), 1);
  EXPECT_EQ(t.count(3, 2), 0);
  EXPECT_EQ(t.find(4, 0), -1);  // beyond the table's vertices
  EXPECT_EQ(t.count(-1, 0), 0);
  EXPECT_EQ(EdgeTable().find(0, 0), -1);
}

TEST(EdgeTable, AgreesWithAMapOnRandomEdges) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> vertex(0, 39), value(0, 1000);
  std::vector<EdgeValue> entries;
  std::map<std::pair<int, int>, int> last, count;
  for (int i = 0; i < 500; ++i) {
    const EdgeValue e{vertex(rng), vertex(rng), value(rng)};
    entries.push_back(e);
    last[{e.a, e.b}] = e.value;
    ++count[{e.a, e.b}];
  }
  const EdgeTable t(40, entries);
  for (int a = 0; a < 40; ++a)
    for (int b = 0; b < 40; ++b) {
      auto it = last.find({a, b});
      EXPECT_EQ(t.find(a, b), it == last.end() ? -1 : it->second) << a << " -> " << b;
      auto c = count.find({a, b});
      EXPECT_EQ(t.count(a, b), c == count.end() ? 0 : c->second) << a << " -> " << b;
    }
}

TEST(EdgeTable, OfTrianglesFindsEachTrianglesNeighbourAcrossEveryEdge) {
  // A tetrahedron, outward: each edge's reverse is held by the face across it.
  const std::vector<std::array<int, 3>> tet = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  const EdgeTable t = EdgeTable::of_triangles(4, tet);
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) {
      const int a = tet[i][k], b = tet[i][(k + 1) % 3];
      EXPECT_EQ(t.find(a, b), i);
      const int across = t.find(b, a);
      ASSERT_GE(across, 0);
      EXPECT_NE(across, i);
    }
}

}  // namespace
}  // namespace geotext
