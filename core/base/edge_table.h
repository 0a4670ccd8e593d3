// Values on directed edges between vertices 0..n-1, stored in rows by the edge's first
// vertex (a counting sort): three arrays instead of a hash node per edge. A lookup scans one
// row, a vertex's valence, which is cheaper than hashing where every edge of a few thousand
// triangles is asked about (cutting, labelling and offsetting a patch).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace geotext {

struct EdgeValue {
  int a, b;   // the directed edge a -> b
  int value;  // any non-negative value
};

class EdgeTable {
 public:
  EdgeTable() = default;
  // Entries with the same edge keep their order: `find` answers the last one, as a map
  // assigned in that order would.
  EdgeTable(int vertex_count, const std::vector<EdgeValue>& entries) : start_(vertex_count + 1, 0) {
    for (const EdgeValue& e : entries) ++start_[e.a + 1];
    for (int v = 0; v < vertex_count; ++v) start_[v + 1] += start_[v];
    to_.resize(entries.size());
    value_.resize(entries.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (const EdgeValue& e : entries) {
      const int at = fill[e.a]++;
      to_[at] = e.b;
      value_[at] = e.value;
    }
  }
  // Directed edge -> the triangle holding it, over every edge of `triangles`.
  static EdgeTable of_triangles(int vertex_count, const std::vector<std::array<int, 3>>& triangles) {
    std::vector<EdgeValue> entries;
    entries.reserve(3 * triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) entries.push_back({triangles[i][k], triangles[i][(k + 1) % 3], static_cast<int>(i)});
    return EdgeTable(vertex_count, entries);
  }

  // The value of the last entry a -> b, or -1 when there is none.
  // Also -1 for a vertex beyond the table's vertices.
  int find(int a, int b) const {
    if (a < 0 || a + 1 >= static_cast<int>(start_.size())) return -1;
    for (int i = start_[a + 1] - 1; i >= start_[a]; --i)  // from the row's end: the last entry first
      if (to_[i] == b) return value_[i];
    return -1;
  }
  // How many entries a -> b there are.
  int count(int a, int b) const {
    int out = 0;
    if (a < 0 || a + 1 >= static_cast<int>(start_.size())) return out;
    for (int i = start_[a]; i < start_[a + 1]; ++i) out += to_[i] == b ? 1 : 0;
    return out;
  }

 private:
  std::vector<int> start_, to_, value_;
};

}  // namespace geotext
