// Disjoint sets over the integers 0..n-1 (union by linking roots, path halving on find), for
// connected components: faces joined across edges, corners joined into vertex fans.
#pragma once

#include <cstddef>
#include <numeric>
#include <vector>

namespace geotext {

struct UnionFind {
  std::vector<int> parent;  // parent[x] == x at a root

  explicit UnionFind(std::size_t n = 0) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  // A new element in a set of its own; returns it.
  int make() {
    parent.push_back(static_cast<int>(parent.size()));
    return parent.back();
  }
  // The root of x's set.
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  // Joins a's set into b's: b's root becomes the root of both.
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

}  // namespace geotext
