#include "core/base/union_find.h"

#include <gtest/gtest.h>

namespace geotext {
namespace {

TEST(UnionFind, JoinsSetsTransitivelyAndKeepsOthersApart) {
  UnionFind u(6);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(u.find(i), i);
  u.unite(0, 1);
  u.unite(2, 1);
  u.unite(4, 5);
  EXPECT_EQ(u.find(0), u.find(2));
  EXPECT_EQ(u.find(4), u.find(5));
  EXPECT_NE(u.find(0), u.find(4));
  EXPECT_EQ(u.find(3), 3);
  EXPECT_EQ(u.find(0), 1);  // unite(a, b) makes b's root the root of both
  int roots = 0;
  for (int i = 0; i < 6; ++i) roots += u.find(i) == i;
  EXPECT_EQ(roots, 3);
}

TEST(UnionFind, MakeAddsASingleton) {
  UnionFind u;
  const int a = u.make(), b = u.make(), c = u.make();
  EXPECT_EQ(a, 0);
  EXPECT_EQ(c, 2);
  u.unite(a, c);
  EXPECT_EQ(u.find(a), u.find(c));
  EXPECT_EQ(u.find(b), b);
}

}  // namespace
}  // namespace geotext
