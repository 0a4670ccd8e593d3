#include "core/mesh/stitch_faces.h"

#include <cstddef>
#include <cstdint>

namespace geotext {

using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

namespace {

// Directed edges between the new faces' vertices (their local numbers) -> the new side and
// the mesh's halfedge that run it (-1: none), in one open-addressing array: each side is
// looked up several times, and a row scan per vertex (EdgeTable) mispredicts its way
// through every vertex's sides.
class SideTable {
 public:
  struct Slot {
    uint64_t key = kEmpty;
    int side = -1, mesh = -1;
  };
  explicit SideTable(std::size_t entries) {
    std::size_t capacity = 16;
    for (shift_ = 60; capacity < 2 * entries; capacity *= 2) --shift_;
    slots_.assign(capacity, Slot{});
  }
  Slot& operator()(int a, int b) {  // inserted when absent
    Slot& s = slots_[slot_of(key_of(a, b))];
    s.key = key_of(a, b);
    return s;
  }
  const Slot* find(int a, int b) const {
    const Slot& s = slots_[slot_of(key_of(a, b))];
    return s.key == kEmpty ? nullptr : &s;
  }

 private:
  static constexpr uint64_t kEmpty = ~uint64_t{0};
  static uint64_t key_of(int a, int b) {
    return (uint64_t{static_cast<uint32_t>(a)} << 32) | static_cast<uint32_t>(b);
  }
  std::size_t slot_of(uint64_t key) const {
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
    while (slots_[i].key != kEmpty && slots_[i].key != key) i = (i + 1) & mask;
    return i;
  }
  std::vector<Slot> slots_;
  int shift_ = 60;
};

// Side h = 3 f + s of the new faces runs from corner s of face f to corner s + 1.
int next_side(int h) { return h - h % 3 + (h % 3 + 1) % 3; }
int prev_side(int h) { return h - h % 3 + (h % 3 + 2) % 3; }

}  // namespace

StitchPlan plan_stitch(const std::vector<std::array<int, 3>>& faces) {
  StitchPlan p;
  const int nf = static_cast<int>(faces.size());
  const int nh = 3 * nf;
  p.local_of = IndexMap(nf);
  p.global.reserve(nf);
  p.corners.resize(faces.size());
  for (int f = 0; f < nf; ++f)
    for (int s = 0; s < 3; ++s) {
      const int v = faces[f][s];
      if (v < 0) return p;
      const auto [at, fresh] = p.local_of.emplace(v, static_cast<int>(p.global.size()));
      if (fresh) p.global.push_back(v);
      p.corners[f][s] = *at;
    }
  const int nl = static_cast<int>(p.global.size());
  auto from = [&](int h) { return p.corners[h / 3][h % 3]; };
  auto to = [&](int h) { return p.corners[h / 3][(h % 3 + 1) % 3]; };

  SideTable sides(nh);
  for (int h = 0; h < nh; ++h) {
    if (from(h) == to(h)) return p;
    int& side = sides(from(h), to(h)).side;
    if (side >= 0) return p;  // a directed edge used twice
    side = h;
  }
  p.twin.resize(nh);
  p.gaps.assign(nl, 0);
  for (int h = 0; h < nh; ++h) {
    const SideTable::Slot* back = sides.find(to(h), from(h));
    p.twin[h] = back ? back->side : -1;
    if (p.twin[h] < 0) ++p.gaps[from(h)];
  }

  // Turning around the start of side h, the next side out of it is the opposite of the side
  // into it in h's face. From an open side (one that must fill a boundary halfedge) the turn
  // ends at an open side into the vertex; the sides it does not reach must close on
  // themselves, once per vertex, at a vertex with no open side.
  std::vector<char> visited(nh, 0);
  p.turn_end.assign(nh, -1);
  for (int h = 0; h < nh; ++h) {
    if (p.twin[h] >= 0) continue;
    int g = h;
    for (;;) {
      visited[g] = 1;
      const int n = p.twin[prev_side(g)];
      if (n < 0) break;
      if (visited[n]) return p;
      g = n;
    }
    p.turn_end[h] = prev_side(g);
  }
  p.closed.assign(nl, 0);
  for (int h = 0; h < nh; ++h) {
    if (visited[h]) continue;
    const int v = from(h);
    if (p.gaps[v] > 0 || p.closed[v]) return p;  // a second fan at the vertex
    p.closed[v] = 1;
    int g = h;
    do {
      visited[g] = 1;
      g = p.twin[prev_side(g)];
    } while (g >= 0 && !visited[g]);
    if (g != h) return p;
  }
  p.usable = true;
  return p;
}

bool stitch_faces(Mesh& mesh, const std::vector<std::array<int, 3>>& faces) {
  return stitch_faces(mesh, faces, plan_stitch(faces));
}

// The plan's tables are in the new faces' own vertex numbers, so that nothing here is the size
// of the mesh.
bool stitch_faces(Mesh& mesh, const std::vector<std::array<int, 3>>& faces, const StitchPlan& p) {
  const int nf = static_cast<int>(faces.size());
  const int nh = 3 * nf;
  if (nf == 0) return true;
  if (!p.usable || static_cast<int>(p.corners.size()) != nf) return false;
  const int nl = static_cast<int>(p.global.size());
  for (int v : p.global)
    if (v >= static_cast<int>(mesh.n_vertices())) return false;
  auto from = [&](int h) { return p.corners[h / 3][h % 3]; };
  auto to = [&](int h) { return p.corners[h / 3][(h % 3 + 1) % 3]; };
  auto vh = [&](int local) { return VertexHandle(p.global[local]); };

  // The mesh's halfedges between the new faces' vertices, from one turn around each vertex
  // that has faces (new vertices and emptied ones have none). A closed new fan needs a
  // vertex without faces.
  struct Existing {
    int from, to, halfedge;
  };
  std::vector<Existing> existing;
  std::vector<char> has_faces(nl, 0);
  for (int v = 0; v < nl; ++v) {
    const HalfedgeHandle h0 = mesh.halfedge_handle(vh(v));
    if (!h0.is_valid()) continue;
    if (p.closed[v]) return false;
    has_faces[v] = 1;
    HalfedgeHandle h = h0;
    do {
      const int w = p.local_of.find(mesh.to_vertex_handle(h).idx());
      if (w >= 0) existing.push_back({v, w, h.idx()});
      h = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h));
    } while (h != h0);
  }
  SideTable on_mesh(existing.size());
  for (const Existing& e : existing) on_mesh(e.from, e.to).mesh = e.halfedge;
  auto mesh_halfedge = [&](int a, int b) {
    const SideTable::Slot* s = on_mesh.find(a, b);
    return s ? s->mesh : -1;
  };

  // Each open side fills the mesh's boundary halfedge that runs it; a paired side must not
  // meet an edge of the mesh, which would get a third face.
  std::vector<int> handle(nh, -1);
  IndexMap rim;  // filled boundary halfedges -> the side filling them
  for (int h = 0; h < nh; ++h) {
    if (p.twin[h] >= 0) {
      if (h < p.twin[h] && has_faces[from(h)] && has_faces[to(h)] &&
          (mesh_halfedge(from(h), to(h)) >= 0 || mesh_halfedge(to(h), from(h)) >= 0))
        return false;
      continue;
    }
    const int on = mesh_halfedge(from(h), to(h));
    if (on < 0 || mesh.face_handle(HalfedgeHandle(on)).is_valid()) return false;
    handle[h] = on;
    rim.emplace(on, h);
  }
  // Every boundary loop met is filled whole: a halfedge left on it would need re-linking.
  bool whole = true;
  rim.for_each([&](int he, int) { whole = whole && rim.contains(mesh.next_halfedge_handle(HalfedgeHandle(he)).idx()); });
  if (!whole) return false;

  // At a vertex with several gaps the kept fans and the new ones must make one turn around
  // it, not two cones touching there: from each gap's new fan on across the kept fan that
  // follows it to the next gap, every gap is met before the first comes round again.
  std::vector<char> joined(nl, 0);
  for (int h = 0; h < nh; ++h) {
    const int v = from(h);
    if (handle[h] < 0 || p.gaps[v] < 2 || joined[v]) continue;
    joined[v] = 1;
    int gaps = 0;
    for (int at = h;;) {
      if (++gaps > p.gaps[v]) return false;
      const HalfedgeHandle start = mesh.opposite_halfedge_handle(HalfedgeHandle(handle[p.turn_end[at]]));
      if (!mesh.face_handle(start).is_valid()) return false;
      HalfedgeHandle g = start;
      for (;;) {
        g = mesh.opposite_halfedge_handle(mesh.prev_halfedge_handle(g));
        if (!mesh.face_handle(g).is_valid()) break;
        if (g == start) return false;  // a kept fan that closes without a gap
      }
      at = rim.find(g.idx());
      if (at < 0) return false;  // a boundary this does not fill
      if (at == h) break;
    }
    if (gaps != p.gaps[v]) return false;
  }

  // Edges numbered in order of first use, as add_face creates them.
  int ne = static_cast<int>(mesh.n_edges());
  for (int h = 0; h < nh; ++h)
    if (handle[h] < 0) {
      handle[h] = 2 * ne;
      handle[p.twin[h]] = 2 * ne + 1;
      ++ne;
    }
  const int nf0 = static_cast<int>(mesh.n_faces());
  mesh.resize(mesh.n_vertices(), ne, nf0 + nf);
  for (int f = 0; f < nf; ++f) {
    const FaceHandle fh(nf0 + f);
    for (int s = 0; s < 3; ++s) {
      const int h = 3 * f + s;
      const HalfedgeHandle hh(handle[h]);
      mesh.set_vertex_handle(hh, vh(to(h)));
      mesh.set_face_handle(hh, fh);
      mesh.set_next_halfedge_handle(hh, HalfedgeHandle(handle[next_side(h)]));
    }
    mesh.set_halfedge_handle(fh, HalfedgeHandle(handle[3 * f + 2]));
  }
  // A vertex that had no faces takes any side out of it; one with a filled gap may still be
  // on another boundary, whose halfedge it must then name.
  std::vector<int> first_out(nl, -1);
  for (int h = nh - 1; h >= 0; --h) first_out[from(h)] = handle[h];
  for (int v = 0; v < nl; ++v) {
    if (p.gaps[v] > 0) mesh.adjust_outgoing_halfedge(vh(v));
    else if (!mesh.halfedge_handle(vh(v)).is_valid()) mesh.set_halfedge_handle(vh(v), HalfedgeHandle(first_out[v]));
  }
  return true;
}

}  // namespace geotext
