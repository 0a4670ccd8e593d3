#include "core/mesh/check_topology.h"

#include <algorithm>
#include <cstdint>

#include "core/base/union_find.h"

namespace geotext {
namespace {

struct EdgeUse {
  int lo, hi;       // vertex ids, lo < hi
  int face;
  bool forward;     // the face runs lo -> hi
};

}  // namespace

TopologyCheck check_topology(const std::vector<std::array<int, 3>>& triangles, int vertex_count) {
  TopologyCheck c;
  const int nf = static_cast<int>(triangles.size());
  std::vector<EdgeUse> uses;
  uses.reserve(3 * triangles.size());
  for (int f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      int a = triangles[f][i], b = triangles[f][(i + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), f, a < b});
    }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.face < y.face;
  });

  // Corner (f, i) is 3f + i. Corners of one vertex in two faces across a manifold edge
  // belong to the same fan.
  auto corner = [&](int f, int v) {
    for (int i = 0; i < 3; ++i)
      if (triangles[f][i] == v) return 3 * f + i;
    return -1;
  };
  UnionFind fans(3 * triangles.size()), pieces(triangles.size());
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    const size_t n = j - i;
    if (n == 1) ++c.boundary_edges;
    if (n > 2) ++c.non_manifold_edges;
    int forward = 0;
    for (size_t k = i; k < j; ++k) forward += uses[k].forward;
    if (n == 2 && forward != 1) ++c.misoriented_edges;
    for (size_t k = i + 1; k < j; ++k) pieces.unite(uses[i].face, uses[k].face);
    if (n == 2) {
      for (int v : {uses[i].lo, uses[i].hi})
        fans.unite(corner(uses[i].face, v), corner(uses[i + 1].face, v));
    }
    i = j;
  }
  // Count the fans at each vertex.
  std::vector<int> first_root(vertex_count, -1);
  std::vector<uint8_t> counted(vertex_count, 0);
  for (int f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      int v = triangles[f][i];
      int root = fans.find(3 * f + i);
      if (first_root[v] < 0) first_root[v] = root;
      else if (first_root[v] != root && !counted[v]) counted[v] = 1, ++c.non_manifold_vertices;
    }
  for (int f = 0; f < nf; ++f) c.components += pieces.find(f) == f;
  c.closed = nf > 0 && c.boundary_edges == 0 && c.non_manifold_edges == 0;
  c.manifold = c.non_manifold_edges == 0 && c.non_manifold_vertices == 0;
  c.oriented = c.misoriented_edges == 0;
  return c;
}

TopologyCheck check_topology(const Mesh& mesh) {
  // A halfedge mesh holds no edge with three faces and no two neighbours that disagree in
  // orientation, so those counts stay 0. A vertex with several fans has a boundary gap
  // between each two of them: one outgoing boundary halfedge per gap.
  TopologyCheck c;
  UnionFind pieces(mesh.n_faces());
  std::vector<uint8_t> gaps(mesh.n_vertices(), 0);
  for (auto e : mesh.edges()) {
    const auto f0 = mesh.face_handle(e.h0()), f1 = mesh.face_handle(e.h1());
    if (f0.is_valid() && f1.is_valid()) {
      pieces.unite(f0.idx(), f1.idx());
      continue;
    }
    if (!f0.is_valid() && !f1.is_valid()) continue;  // a dangling edge: no face, like the list
    ++c.boundary_edges;
    const int start = mesh.from_vertex_handle(f0.is_valid() ? e.h1() : e.h0()).idx();
    if (gaps[start] < 2) ++gaps[start];
  }
  for (uint8_t g : gaps) c.non_manifold_vertices += g > 1;
  for (auto f : mesh.faces()) c.components += pieces.find(f.idx()) == f.idx();
  const bool has_faces = mesh.n_faces() > 0;
  c.closed = has_faces && c.boundary_edges == 0;
  c.manifold = c.non_manifold_vertices == 0;
  c.oriented = true;
  return c;
}

}  // namespace geotext
