#include "core/mesh/build_connectivity.h"

namespace geotext {

// Face halfedge h = 3 f + s runs from corner s of face f to corner s + 1; its OpenMesh handle
// is 2 e or 2 e + 1 of the edge e it belongs to.
bool build_connectivity(Mesh& mesh, const std::vector<std::array<int, 3>>& triangles) {
  const int nv = static_cast<int>(mesh.n_vertices());
  const int nf = static_cast<int>(triangles.size());
  const int nh = 3 * nf;
  if (mesh.n_edges() != 0 || mesh.n_faces() != 0) return false;
  auto from = [&](int h) { return triangles[h / 3][h % 3]; };
  auto to = [&](int h) { return triangles[h / 3][(h % 3 + 1) % 3]; };
  auto next = [](int h) { return h - h % 3 + (h % 3 + 1) % 3; };
  auto prev = [](int h) { return h - h % 3 + (h % 3 + 2) % 3; };

  // Outgoing face halfedges per vertex and where each goes (counting sort: one pass, no
  // comparisons; the searches below then read one vertex's short list, contiguous).
  std::vector<int> first(nv + 1, 0);
  for (int h = 0; h < nh; ++h) ++first[from(h) + 1];
  for (int v = 0; v < nv; ++v) first[v + 1] += first[v];
  std::vector<int> outgoing(nh), out_to(nh);
  {
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (int h = 0; h < nh; ++h) {
      const int k = fill[from(h)]++;
      outgoing[k] = h;
      out_to[k] = to(h);
    }
  }

  // Opposites: h = a -> b pairs with the one halfedge b -> a; a second a -> b, or a second
  // b -> a, is an edge add_face would refuse. Each pair is looked up once, from a < b.
  std::vector<int> twin(nh, -1);
  for (int a = 0; a < nv; ++a)
    for (int k = first[a]; k < first[a + 1]; ++k) {
      const int b = out_to[k];
      for (int j = k + 1; j < first[a + 1]; ++j)
        if (out_to[j] == b) return false;
      if (b < a) continue;
      const int h = outgoing[k];
      for (int j = first[b]; j < first[b + 1]; ++j)
        if (out_to[j] == a) {
          if (twin[h] >= 0) return false;
          twin[h] = outgoing[j];
          twin[outgoing[j]] = h;
        }
    }

  // One fan per vertex: turning around it from face to face across paired edges reaches all
  // of its faces. A fan with a border starts at the one halfedge out of the vertex that has
  // no opposite and ends at the one into it; a second of either is a second fan.
  std::vector<int> open_in(nv, -1), open_out(nv, -1);
  for (int h = 0; h < nh; ++h)
    if (twin[h] < 0) {
      if (open_in[to(h)] >= 0 || open_out[from(h)] >= 0) return false;
      open_in[to(h)] = h;
      open_out[from(h)] = h;
    }
  for (int v = 0; v < nv; ++v) {
    const int degree = first[v + 1] - first[v];
    if (degree == 0) continue;
    if ((open_in[v] >= 0) != (open_out[v] >= 0)) return false;
    const int start = open_out[v] >= 0 ? open_out[v] : outgoing[first[v]];
    int h = start, seen = 1;
    // twin[prev(h)]: the halfedge out of v in the face across h's face's edge into v.
    for (int around = twin[prev(h)]; around >= 0 && around != start && seen <= degree;
         around = twin[prev(h)]) {
      h = around;
      ++seen;
    }
    if (seen != degree) return false;
  }

  // Edges numbered by first use, as add_face creates them.
  std::vector<int> handle(nh, -1);
  int ne = 0;
  for (int h = 0; h < nh; ++h) {
    if (handle[h] >= 0) continue;
    handle[h] = 2 * ne;
    if (twin[h] >= 0) handle[twin[h]] = 2 * ne + 1;
    ++ne;
  }

  using HH = OpenMesh::HalfedgeHandle;
  mesh.resize(nv, ne, nf);
  for (int h = 0; h < nh; ++h) {
    const HH om(handle[h]);
    mesh.set_vertex_handle(om, OpenMesh::VertexHandle(to(h)));
    mesh.set_face_handle(om, OpenMesh::FaceHandle(h / 3));
    mesh.set_next_halfedge_handle(om, HH(handle[next(h)]));
    if (twin[h] < 0) {
      // Its border partner runs b -> a and goes on along the border from a, out of the
      // face that has the open halfedge into a.
      const HH border(handle[h] ^ 1);
      mesh.set_vertex_handle(border, OpenMesh::VertexHandle(from(h)));
      mesh.set_next_halfedge_handle(border, HH(handle[open_in[from(h)]] ^ 1));
    }
  }
  // add_face gives a face the halfedge into its first corner.
  for (int f = 0; f < nf; ++f) mesh.set_halfedge_handle(OpenMesh::FaceHandle(f), HH(handle[3 * f + 2]));
  for (int v = 0; v < nv; ++v) {
    if (first[v + 1] == first[v]) continue;
    const HH out = open_in[v] >= 0 ? HH(handle[open_in[v]] ^ 1) : HH(handle[outgoing[first[v]]]);
    mesh.set_halfedge_handle(OpenMesh::VertexHandle(v), out);
  }
  return true;
}

}  // namespace geotext
