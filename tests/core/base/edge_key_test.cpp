#include "core/base/edge_key.h"

#include <gtest/gtest.h>

#include <set>

namespace geotext {
namespace {

TEST(EdgeKey, DirectedKeysTellTheDirectionsApartUndirectedOnesDoNot) {
  EXPECT_NE(directed_edge_key(3, 7), directed_edge_key(7, 3));
  EXPECT_EQ(undirected_edge_key(3, 7), undirected_edge_key(7, 3));
  EXPECT_EQ(undirected_edge_key(7, 3), directed_edge_key(3, 7));
  EXPECT_EQ(directed_edge_key(1, 2), (uint64_t{1} << 32) | 2u);
}

TEST(EdgeKey, DistinctEdgesGetDistinctKeys) {
  std::set<uint64_t> keys;
  const int big = 2000000000;  // indices near the top of int stay apart
  for (int a : {0, 1, 2, 65535, 65536, big})
    for (int b : {0, 1, 2, 65535, 65536, big}) keys.insert(directed_edge_key(a, b));
  EXPECT_EQ(keys.size(), 36u);
}

}  // namespace
}  // namespace geotext
