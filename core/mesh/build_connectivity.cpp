#include "core/mesh/build_connectivity.h"

#include "core/mesh/pair_edges.h"

namespace geotext {

// Face halfedge h = 3 f + s runs from corner s of face f to corner s + 1; its OpenMesh handle
// is 2 e or 2 e + 1 of the edge e it belongs to.
bool build_connectivity(Mesh& mesh, const std::vector<std::array<int, 3>>& triangles) {
  const EdgePairs pairs = pair_edges(triangles, static_cast<int>(mesh.n_vertices()));
  return build_connectivity(mesh, triangles, pairs);
}

bool build_connectivity(Mesh& mesh, const std::vector<std::array<int, 3>>& triangles,
                        const EdgePairs& pairs) {
  // An edge with three faces, or two running it the same way: add_face would refuse one.
  if (pairs.overused_edges > 0 || pairs.disagreeing > 0) return false;
  const std::vector<int>& twin = pairs.opposite;
  const int nv = static_cast<int>(mesh.n_vertices());
  const int nf = static_cast<int>(triangles.size());
  const int nh = 3 * nf;
  if (mesh.n_edges() != 0 || mesh.n_faces() != 0) return false;
  auto from = [&](int h) { return triangles[h / 3][h % 3]; };
  auto to = [&](int h) { return triangles[h / 3][(h % 3 + 1) % 3]; };
  auto next = [](int h) { return h - h % 3 + (h % 3 + 1) % 3; };
  auto prev = [](int h) { return h - h % 3 + (h % 3 + 2) % 3; };

  // One fan per vertex: turning around it from face to face across paired edges reaches all
  // of its faces. Each vertex is turned around when the halfedges, taken in order, first
  // leave it (so its faces are near the ones just read): one way until the turn closes or
  // meets a border, then from the start the other way to the border's other end; every
  // halfedge out of it is then marked, and an unmarked one found later is a second fan.
  // Per vertex, side by side: its first outgoing halfedge and the border halfedge into it.
  struct Corner {
    int first_out = -1, open_in = -1;
  };
  std::vector<Corner> at(nv);
  std::vector<char> turned(nh, 0);
  // Edges numbered by first use, as add_face creates them.
  std::vector<int> handle(nh, -1);
  int ne = 0;
  for (int h = 0; h < nh; ++h) {
    if (!turned[h]) {
      Corner& c = at[from(h)];
      if (c.first_out >= 0) return false;
      c.first_out = h;
      turned[h] = 1;
      // twin[prev(g)]: the halfedge out of the vertex in the face across g's face's edge into
      // it. With edges paired one to one this never revisits a halfedge before h.
      int g = h;
      for (int around = twin[prev(g)]; around != h; around = twin[prev(g)]) {
        if (around < 0) {
          c.open_in = prev(g);
          for (g = h; twin[g] >= 0;) {
            g = next(twin[g]);
            turned[g] = 1;
          }
          break;
        }
        g = around;
        turned[g] = 1;
      }
    }
    if (handle[h] < 0) {
      handle[h] = 2 * ne;
      if (twin[h] >= 0) handle[twin[h]] = 2 * ne + 1;
      ++ne;
    }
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
      mesh.set_next_halfedge_handle(border, HH(handle[at[from(h)].open_in] ^ 1));
    }
  }
  // add_face gives a face the halfedge into its first corner.
  for (int f = 0; f < nf; ++f) mesh.set_halfedge_handle(OpenMesh::FaceHandle(f), HH(handle[3 * f + 2]));
  for (int v = 0; v < nv; ++v) {
    const Corner& c = at[v];
    if (c.first_out < 0) continue;
    const HH out = c.open_in >= 0 ? HH(handle[c.open_in] ^ 1) : HH(handle[c.first_out]);
    mesh.set_halfedge_handle(OpenMesh::VertexHandle(v), out);
  }
  return true;
}

}  // namespace geotext
