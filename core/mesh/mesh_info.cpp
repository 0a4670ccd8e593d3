#include "core/mesh/mesh_info.h"

#include <algorithm>

#include "core/base/union_find.h"

namespace geotext {

MeshInfo compute_mesh_info(const Mesh& mesh, const LoadReport* report) {
  MeshInfo info;
  info.faces = static_cast<int>(mesh.n_faces());
  info.edges = static_cast<int>(mesh.n_edges());
  int used_vertices = 0;
  for (auto v : mesh.vertices()) {
    ++info.vertices;
    info.bbox.extend(to_glm(mesh.point(v)));
    if (mesh.is_isolated(v)) {
      ++info.isolated_vertices;
      continue;
    }
    ++used_vertices;
    if (!mesh.is_manifold(v)) ++info.non_manifold_vertices;
  }
  info.euler_characteristic = used_vertices - info.edges + info.faces;

  // Components over faces, joined across interior edges.
  UnionFind pieces(mesh.n_faces());
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    pieces.unite(mesh.face_handle(mesh.halfedge_handle(e, 0)).idx(),
                 mesh.face_handle(mesh.halfedge_handle(e, 1)).idx());
  }
  std::vector<int> comp_of(mesh.n_faces(), -1), comp_index(mesh.n_faces(), -1);
  for (auto f : mesh.faces()) {
    int r = pieces.find(f.idx());
    if (comp_index[r] < 0) comp_index[r] = info.components++;
    comp_of[f.idx()] = comp_index[r];
  }

  // Boundary loops: follow next() around each unvisited boundary halfedge.
  std::vector<char> seen(mesh.n_halfedges(), 0);
  int boundary_halfedges = 0;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h)) continue;
    ++boundary_halfedges;
    if (seen[h.idx()]) continue;
    ++info.boundary_loops;
    for (auto g = h; !seen[g.idx()]; g = mesh.next_halfedge_handle(g)) seen[g.idx()] = 1;
  }
  info.closed = info.faces > 0 && boundary_halfedges == 0;

  // Euler characteristic per component: V and E counted through the faces they touch.
  if (info.closed) {
    std::vector<long long> chi(info.components, 0);
    for (auto f : mesh.faces()) chi[comp_of[f.idx()]] += 1;
    for (auto e : mesh.edges()) chi[comp_of[mesh.face_handle(mesh.halfedge_handle(e, 0)).idx()]] -= 1;
    for (auto v : mesh.vertices()) {
      if (mesh.is_isolated(v)) continue;
      // A non-manifold vertex shared by two components counts once in each.
      std::vector<int> comps;
      for (auto f : mesh.vf_range(v)) {
        int c = comp_of[f.idx()];
        if (std::find(comps.begin(), comps.end(), c) == comps.end()) comps.push_back(c);
      }
      for (int c : comps) chi[c] += 1;
    }
    int genus = 0;
    for (long long c : chi) genus += static_cast<int>((2 - c) / 2);
    info.genus = genus;
  }

  double volume = 0, edge_sum = 0;
  const Vec3 centre = info.bbox.empty() ? Vec3(0) : (info.bbox.min + info.bbox.max) * 0.5;
  for (auto f : mesh.faces()) {
    auto c = face_corners(mesh, f);
    Vec3 a = point(mesh, c[0]), b = point(mesh, c[1]), d = point(mesh, c[2]);
    Vec3 n = glm::cross(b - a, d - a);
    double twice = glm::length(n);
    info.area += twice / 2;
    if (!(twice > 1e-12 * std::max({glm::dot(b - a, b - a), glm::dot(d - b, d - b),
                                      glm::dot(a - d, a - d)})))
      ++info.degenerate_faces;
    // Relative to the bbox centre, which keeps the sum well conditioned far from the origin.
    volume += glm::dot(a - centre, glm::cross(b - centre, d - centre));
  }
  for (auto e : mesh.edges()) edge_sum += mesh.calc_edge_length(e);
  if (info.edges > 0) info.mean_edge_length = edge_sum / info.edges;
  if (info.closed) info.volume = volume / 6;

  if (report) {
    info.welded_vertices = report->welded_vertices;
    info.dropped_faces = report->dropped_faces;
    info.triangulated_polygons = report->triangulated_polygons;
    info.flipped_faces = report->flipped_faces;
    info.reversed_inside_out = report->reversed_inside_out;
    info.non_manifold_edges = report->non_manifold_edges;
    info.warnings = report->warnings;
    // The loader skipped faces with repeated vertices; zero-area ones it kept are counted above.
    info.degenerate_faces = std::max(info.degenerate_faces, report->degenerate_faces);
  }
  return info;
}

}  // namespace geotext
