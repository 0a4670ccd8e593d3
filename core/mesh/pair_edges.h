// Which face sides share an edge, found once for a whole triangle list: the orientation pass
// of loading walks across them and the bulk halfedge build takes them as its opposites
// (docs/ARCHITECTURE.md, "Loading").
#pragma once

#include <array>
#include <vector>

namespace geotext {

// Side s of face f runs from corner s to corner s + 1 and is numbered 3 f + s.
struct EdgePairs {
  // opposite[3 f + s]: the other side on the same edge when the edge has exactly two sides
  // (whichever way they run), -1 when it has one or more than two.
  std::vector<int> opposite;
  // same_way[3 f + s]: the side and its opposite run their edge the same way, so their faces
  // disagree in orientation (0 for a side with no opposite).
  std::vector<char> same_way;
  int disagreeing = 0;     // pairs that run the same way
  int overused_edges = 0;  // edges with more than two sides (non-manifold)
};

// Triangles with three distinct corners in [0, vertex_count).
EdgePairs pair_edges(const std::vector<std::array<int, 3>>& triangles, int vertex_count);

// Keeps `pairs` true to `triangles` after the faces with swapped[f] had their corners 1 and 2
// swapped (side s of such a face is then side 2 - s, running the other way).
void swap_sides(EdgePairs& pairs, const std::vector<char>& swapped);

}  // namespace geotext
