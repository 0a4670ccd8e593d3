// The open-addressing index map against std::map on keys that collide and grow the table.
#include "core/base/index_map.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace geotext {
namespace {

TEST(IndexMap, EmplaceKeepsTheFirstValueAndFindAnswersMinusOneWhenAbsent) {
  IndexMap m;
  EXPECT_EQ(m.find(5), -1);
  auto [v, fresh] = m.emplace(5, 10);
  EXPECT_TRUE(fresh);
  EXPECT_EQ(*v, 10);
  auto [w, again] = m.emplace(5, 99);
  EXPECT_FALSE(again);
  EXPECT_EQ(*w, 10);
  *w = 11;
  EXPECT_EQ(m.find(5), 11);
  EXPECT_TRUE(m.contains(5));
  EXPECT_FALSE(m.contains(6));
  m.emplace(0, 0);
  EXPECT_TRUE(m.contains(0));  // a zero value is an entry
  EXPECT_EQ(m.size(), 2u);
  EXPECT_THROW(m.emplace(-1, 0), AssertionError);  // -1 would read as an empty slot
  EXPECT_THROW(m.find(-3), AssertionError);
}

TEST(IndexMap, AgreesWithAMapThroughManyGrowths) {
  std::mt19937 rng(11);
  // Keys spread over a large mesh and runs of neighbouring ones, as the searches meet them.
  std::uniform_int_distribution<int> far(0, 2000000), run(0, 63);
  IndexMap m;
  std::map<int, int> ref;
  for (int i = 0; i < 20000; ++i) {
    const int key = i % 3 ? far(rng) : 1000 + 64 * (i / 300) + run(rng);
    const auto [v, fresh] = m.emplace(key, i);
    const auto [it, ref_fresh] = ref.emplace(key, i);
    ASSERT_EQ(fresh, ref_fresh) << key;
    ASSERT_EQ(*v, it->second) << key;
  }
  EXPECT_EQ(m.size(), ref.size());
  for (const auto& [k, v] : ref) EXPECT_EQ(m.find(k), v);
  for (int k = 0; k < 5000; ++k) EXPECT_EQ(m.find(k), ref.count(k) ? ref[k] : -1);
  size_t visited = 0;
  m.for_each([&](int k, int v) {
    ++visited;
    EXPECT_EQ(ref.at(k), v);
  });
  EXPECT_EQ(visited, ref.size());
}

}  // namespace
}  // namespace geotext
