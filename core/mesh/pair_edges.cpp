#include "core/mesh/pair_edges.h"

#include <algorithm>

namespace geotext {

EdgePairs pair_edges(const std::vector<std::array<int, 3>>& triangles, int vertex_count) {
  const int nh = 3 * static_cast<int>(triangles.size());
  auto lower = [&](int h) {
    const auto& t = triangles[h / 3];
    return std::min(t[h % 3], t[(h % 3 + 1) % 3]);
  };
  auto upper = [&](int h) {
    const auto& t = triangles[h / 3];
    return std::max(t[h % 3], t[(h % 3 + 1) % 3]);
  };
  // Sides grouped by their lower vertex (a counting sort: linear, no comparisons); each
  // vertex's few sides are then matched among themselves. The upper vertex sits beside the
  // side's number so the matching reads one array.
  std::vector<int> start(vertex_count + 1, 0);
  for (int h = 0; h < nh; ++h) ++start[lower(h) + 1];
  for (int v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  struct Side {
    int upper;
    int side_way;  // 2 h, + 1 when h runs from the lower vertex to the upper one
  };
  std::vector<Side> sides(nh);
  for (int h = 0; h < nh; ++h) {
    const int a = lower(h);
    sides[start[a]++] = {upper(h), 2 * h + (triangles[h / 3][h % 3] == a)};
  }
  // start[v] is now where vertex v + 1's sides begin.
  EdgePairs out;
  out.opposite.assign(nh, -1);
  out.same_way.assign(nh, 0);
  int begin = 0;
  for (int v = 0; v < vertex_count; ++v) {
    const int end = start[v];
    for (int k = begin; k < end; ++k) {
      if (sides[k].upper < 0) continue;  // already matched
      int uses = 1, other = -1;
      bool same = false;
      for (int j = k + 1; j < end; ++j)
        if (sides[j].upper == sides[k].upper) {
          ++uses;
          other = sides[j].side_way >> 1;
          same = (sides[j].side_way & 1) == (sides[k].side_way & 1);
          sides[j].upper = -1;
        }
      if (uses == 2) {
        const int side = sides[k].side_way >> 1;
        out.opposite[side] = other;
        out.opposite[other] = side;
        out.same_way[side] = out.same_way[other] = same;
        out.disagreeing += same;
      } else if (uses > 2) {
        ++out.overused_edges;
      }
    }
    begin = end;
  }
  return out;
}

void swap_sides(EdgePairs& pairs, const std::vector<char>& swapped) {
  auto moved = [&](int h) { return h < 0 || !swapped[h / 3] ? h : h - h % 3 + 2 - h % 3; };
  std::vector<int> opposite(pairs.opposite.size());
  std::vector<char> same_way(pairs.same_way.size());
  int disagreeing = 0;
  for (size_t h = 0; h < opposite.size(); ++h) {
    const int o = pairs.opposite[h];
    const int at = moved(static_cast<int>(h));
    opposite[at] = moved(o);
    // A pair changes from agreeing to disagreeing, or back, when one of its faces turned.
    same_way[at] = o >= 0 && (pairs.same_way[h] != (swapped[h / 3] != swapped[o / 3]));
    disagreeing += same_way[at];
  }
  pairs.opposite = std::move(opposite);
  pairs.same_way = std::move(same_way);
  pairs.disagreeing = disagreeing / 2;
}

}  // namespace geotext
