#include "core/geodesic/crease_normals.h"

#include <algorithm>
#include <cmath>

#include "core/base/union_find.h"

namespace geotext {

CreaseNormals crease_normals(const MeshGeometry& geom, double crease_degrees) {
  CreaseNormals out;
  out.crease_degrees = crease_degrees;
  const int F = static_cast<int>(geom.corners.size());
  const int V = static_cast<int>(geom.positions.size());
  // Faces meeting at a smaller dihedral angle than this (normals closer than it) are smooth.
  const double min_dot = crease_degrees >= 180 ? -2.0 : std::cos(crease_degrees * M_PI / 180.0);
  UnionFind classes(3 * F);
  auto slot_of = [&](int f, int v) {
    const auto& c = geom.corners[f];
    return c[0] == v ? 0 : c[1] == v ? 1 : 2;
  };
  for (int f = 0; f < F; ++f)
    for (int i = 0; i < 3; ++i) {
      const int g = geom.neighbor[f][i];
      if (g < f) continue;  // each interior edge once (and no boundary)
      const bool smooth = geom.face_degenerate[f] || geom.face_degenerate[g] ||
                          glm::dot(geom.frames[f].n, geom.frames[g].n) >= min_dot;
      if (!smooth) continue;
      for (int v : {geom.corners[f][i], geom.corners[f][(i + 1) % 3]})
        classes.unite(3 * f + slot_of(f, v), 3 * g + slot_of(g, v));
    }
  out.corner_class.assign(3 * F, -1);
  std::vector<int> class_of_root(3 * F, -1);
  for (int c = 0; c < 3 * F; ++c) {
    const int root = classes.find(c);
    if (class_of_root[root] < 0) {
      class_of_root[root] = static_cast<int>(out.class_vertex.size());
      out.class_vertex.push_back(geom.corners[c / 3][c % 3]);
      out.class_normal.push_back(Vec3(0.0));
    }
    const int k = class_of_root[root];
    out.corner_class[c] = k;
    const int f = c / 3;
    if (!geom.face_degenerate[f]) out.class_normal[k] += geom.corner_angle[f][c % 3] * geom.frames[f].n;
  }
  for (size_t k = 0; k < out.class_normal.size(); ++k) {
    const double len = glm::length(out.class_normal[k]);
    out.class_normal[k] = len > 0 ? out.class_normal[k] / len : geom.vertex_normals[out.class_vertex[k]];
  }
  // Classes by vertex (CSR).
  out.vertex_first.assign(V + 1, 0);
  for (int v : out.class_vertex) ++out.vertex_first[v + 1];
  for (int v = 0; v < V; ++v) out.vertex_first[v + 1] += out.vertex_first[v];
  out.class_of_vertex.resize(out.class_vertex.size());
  std::vector<int> fill(out.vertex_first.begin(), out.vertex_first.end() - 1);
  for (size_t k = 0; k < out.class_vertex.size(); ++k)
    out.class_of_vertex[fill[out.class_vertex[k]]++] = static_cast<int>(k);
  return out;
}

}  // namespace geotext
