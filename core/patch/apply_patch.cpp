// Applying a text patch (see the header).
//
// The output is the base's connectivity copied array by array (OpenMesh's kernel copy, about
// memcpy speed), the replaced faces deleted, the patch's vertices and faces added (in one
// pass where they fill the hole exactly, core/mesh/stitch_faces.h), and then the holes the
// deletions left closed by moving the last live element of each kind into each hole. Only
// the moved elements' neighbours are rewritten, so apart from the copy the cost is the size
// of the patch; OpenMesh's garbage_collection would rewrite every handle of the mesh.
#include "core/patch/apply_patch.h"

#include <algorithm>
#include <string>

#include <tbb/task_group.h>

#include "core/base/errors.h"
#include "core/mesh/stitch_faces.h"

namespace geotext {
namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

// Moves the live face `from` into the deleted slot `to`: its halfedges and every face
// property (status, ...) follow it.
void move_face(Mesh& m, int from, int to) {
  const FaceHandle dst(to);
  const HalfedgeHandle h0 = m.halfedge_handle(FaceHandle(from));
  m.set_halfedge_handle(dst, h0);
  HalfedgeHandle h = h0;
  do {
    m.set_face_handle(h, dst);
    h = m.next_halfedge_handle(h);
  } while (h != h0);
  for (size_t i = 0; i < m.n_fprops(); ++i) m._fprop(i).copy(from, to);
}

// Moves the live vertex `from` into the deleted slot `to`. A vertex is referenced only by
// the halfedges that end at it: the opposites of its outgoing ones, one turn around it.
void move_vertex(Mesh& m, int from, int to) {
  const VertexHandle dst(to);
  const HalfedgeHandle out0 = m.halfedge_handle(VertexHandle(from));
  m.set_halfedge_handle(dst, out0);
  HalfedgeHandle h = out0;
  do {
    const HalfedgeHandle in = m.opposite_halfedge_handle(h);
    m.set_vertex_handle(in, dst);
    h = m.next_halfedge_handle(in);
  } while (h != out0);
  for (size_t i = 0; i < m.n_vprops(); ++i) m._vprop(i).copy(from, to);
}

// Moves the live edge `from` (halfedges 2 from, 2 from + 1) into the deleted slot `to`,
// relinking the neighbours' next/prev and the handles of its start vertices and faces.
void move_edge(Mesh& m, int from, int to) {
  auto moved = [&](HalfedgeHandle h) {
    return h.idx() / 2 == from ? HalfedgeHandle(2 * to + (h.idx() & 1)) : h;
  };
  for (int k = 0; k < 2; ++k) {
    const HalfedgeHandle src(2 * from + k), dst(2 * to + k);
    m.set_vertex_handle(dst, m.to_vertex_handle(src));
    m.set_face_handle(dst, m.face_handle(src));
  }
  for (int k = 0; k < 2; ++k) {
    const HalfedgeHandle src(2 * from + k), dst(2 * to + k);
    // set_next_halfedge_handle also sets the prev link of its second argument. Neither
    // call writes to the old slots, so `src` keeps reading the original links.
    m.set_next_halfedge_handle(dst, moved(m.next_halfedge_handle(src)));
    m.set_next_halfedge_handle(moved(m.prev_halfedge_handle(src)), dst);
    const VertexHandle start = m.to_vertex_handle(HalfedgeHandle(2 * to + (1 - k)));
    if (m.halfedge_handle(start) == src) m.set_halfedge_handle(start, dst);
    const FaceHandle f = m.face_handle(dst);
    if (f.is_valid() && m.halfedge_handle(f) == src) m.set_halfedge_handle(f, dst);
    for (size_t i = 0; i < m.n_hprops(); ++i) m._hprop(i).copy(src.idx(), dst.idx());
  }
  for (size_t i = 0; i < m.n_eprops(); ++i) m._eprop(i).copy(from, to);
}

// Closes the holes (sorted, distinct indices into [0, n)) by moving the last live element
// into each hole below the new size; returns the new size.
template <class Move>
int fill_holes(int n, const std::vector<int>& holes, Move move) {
  const int size = n - static_cast<int>(holes.size());
  size_t back = holes.size();
  int last = n - 1;
  for (size_t i = 0; i < holes.size() && holes[i] < size; ++i) {
    while (back > 0 && holes[back - 1] == last) --back, --last;
    move(last, holes[i]);
    --last;
  }
  return size;
}

void check_patch_indices(const Mesh& base, const TextPatch& patch) {
  GEOTEXT_ASSERT(patch.base_vertex_count == static_cast<int>(base.n_vertices()),
                 "apply_patch: the patch was built on a mesh with " +
                     std::to_string(patch.base_vertex_count) + " vertices, this one has " +
                     std::to_string(base.n_vertices()));
  const int nf = static_cast<int>(base.n_faces());
  for (int f : patch.replaced_faces)
    GEOTEXT_ASSERT(f >= 0 && f < nf, "apply_patch: replaced face out of range");
  const int nv = patch.base_vertex_count + static_cast<int>(patch.vertices.size());
  for (const auto& t : patch.faces)
    for (int v : t) GEOTEXT_ASSERT(v >= 0 && v < nv, "apply_patch: bad patch vertex");
}

}  // namespace

Mesh apply_patch(const Mesh& base, const TextPatch& patch, std::vector<bool>* text_faces) {
  Mesh out;
  apply_patch(base, patch, out, text_faces);
  return out;
}

void copy_base(const Mesh& base, Mesh& out, size_t more_vertices, size_t more_faces) {
  // Reserve first so that neither the copy nor the additions reallocate (OpenMesh's own
  // assignment clones the property arrays at their exact size, and the first added vertex
  // would then copy them all again).
  out.clear();
  out.reserve(base.n_vertices() + more_vertices, base.n_edges() + more_faces * 3 / 2 + 16,
              base.n_faces() + more_faces);
  out.assign_connectivity(base);  // vertices, halfedges, faces and their status flags
  out.property(out.points_pph()).data_vector() = base.property(base.points_pph()).data_vector();
}

std::vector<int> unused_vertices(const Mesh& mesh) {
  std::vector<int> unused;
  for (auto v : mesh.vertices())
    if (!mesh.halfedge_handle(v).is_valid()) unused.push_back(v.idx());
  return unused;
}

void apply_patch(const Mesh& base, const TextPatch& patch, Mesh& out, std::vector<bool>* text_faces) {
  if (!patch.text_only) copy_base(base, out, patch.vertices.size(), patch.faces.size());
  const std::vector<int> unused = patch.text_only ? std::vector<int>{} : unused_vertices(base);
  apply_patch_to_copy(base, patch, out, unused, text_faces);
}

void apply_patch_to_copy(const Mesh& base, const TextPatch& patch, Mesh& out,
                         const std::vector<int>& base_unused, std::vector<bool>* text_faces,
                         const std::function<void()>& beside) {
  // `beside` is finished however this ends (it does not throw, so neither does the wait).
  tbb::task_group besides;
  struct Join {
    tbb::task_group& tasks;
    ~Join() { tasks.wait(); }
  } join{besides};
  if (patch.text_only) {
    if (beside) besides.run(beside);
    if (text_faces) text_faces->assign(patch.faces.size(), true);
    patch_to_mesh(patch, out);
    return;
  }
  check_patch_indices(base, patch);
  GEOTEXT_ASSERT(out.n_vertices() == base.n_vertices() && out.n_faces() == base.n_faces() &&
                     out.n_edges() == base.n_edges(),
                 "apply_patch_to_copy: the output does not hold a copy of the base");
  const int nf = static_cast<int>(base.n_faces()), nb = static_cast<int>(base.n_vertices());
  std::vector<int> replaced = patch.replaced_faces;
  // The edges that can lose both faces are among the replaced faces' edges, the vertices
  // that can lose every face among their corners.
  std::vector<int> edge_holes, vertex_holes;
  auto delete_replaced_add_vertices = [&] {
    std::sort(replaced.begin(), replaced.end());
    replaced.erase(std::unique(replaced.begin(), replaced.end()), replaced.end());
    edge_holes.reserve(3 * replaced.size());
    vertex_holes.reserve(3 * replaced.size() + base_unused.size() + patch.vertices.size());
    for (int f : replaced)
      for (auto h : out.fh_range(FaceHandle(f))) {
        edge_holes.push_back(h.edge().idx());
        vertex_holes.push_back(h.to().idx());
      }
    for (int f : replaced) out.delete_face(FaceHandle(f), false);
    for (const Vec3& p : patch.vertices) out.add_vertex(to_om(p));  // patch index == mesh index
  };
  // Those edges and corners in order, for the closing of the holes (only this function's own
  // lists: it runs beside the stitch).
  auto order_holes = [&] {
    std::sort(edge_holes.begin(), edge_holes.end());
    edge_holes.erase(std::unique(edge_holes.begin(), edge_holes.end()), edge_holes.end());
    std::sort(vertex_holes.begin(), vertex_holes.end());
    vertex_holes.erase(std::unique(vertex_holes.begin(), vertex_holes.end()), vertex_holes.end());
  };
  // The patch faces' own plan for the one-pass stitch needs no mesh: it is made here while
  // another core deletes the replaced faces and adds the patch's vertices, and then goes on
  // to ordering the holes and to `beside` (queued by the deletion, so that this thread,
  // waiting for it, cannot take them first; what the other core leaves, this one takes
  // when it needs the holes or at the end).
  tbb::task_group deleting, ordering;
  deleting.run([&] {
    delete_replaced_add_vertices();
    if (beside) besides.run(beside);
    ordering.run(order_holes);  // queued last, so the core that deleted takes it first
  });
  StitchPlan plan;
  try {
    plan = plan_stitch(patch.faces);
  } catch (...) {
    deleting.wait();  // they write `out`, which the caller may free on this exception
    ordering.wait();
    throw;
  }
  deleting.wait();

  auto fail = [&](const std::string& what) {
    out.clear();
    GEOTEXT_ASSERT(false, what);
  };
  // Mostly the patch fills the replaced faces' hole exactly, in one pass; otherwise (a hole
  // opening into the mesh's own border, a second fan at a vertex) add_face re-links or
  // refuses face by face.
  if (!stitch_faces(out, patch.faces, plan))
    for (const auto& t : patch.faces) {
      auto f = out.add_face(VertexHandle(t[0]), VertexHandle(t[1]), VertexHandle(t[2]));
      if (!f.is_valid()) fail("apply_patch: a face could not be stitched (non-manifold patch)");
    }

  ordering.wait();
  edge_holes.erase(std::remove_if(edge_holes.begin(), edge_holes.end(),
                                  [&](int e) { return !out.status(EdgeHandle(e)).deleted(); }),
                   edge_holes.end());
  // Every vertex no face uses is dropped: the replaced region's interior, vertices the base
  // already had unused, and patch vertices no patch face names; none other can be unused.
  // The corners come sorted from the deletion, the base's unused vertices sorted from the
  // load, and the patch's own after every base vertex.
  GEOTEXT_ASSERT(std::is_sorted(base_unused.begin(), base_unused.end()),
                 "apply_patch_to_copy: the base's unused vertices are not in order");
  const size_t corners = vertex_holes.size();
  vertex_holes.insert(vertex_holes.end(), base_unused.begin(), base_unused.end());
  std::inplace_merge(vertex_holes.begin(), vertex_holes.begin() + static_cast<std::ptrdiff_t>(corners),
                     vertex_holes.end());
  vertex_holes.erase(std::unique(vertex_holes.begin(), vertex_holes.end()), vertex_holes.end());
  for (int v = nb; v < static_cast<int>(out.n_vertices()); ++v) vertex_holes.push_back(v);
  vertex_holes.erase(std::remove_if(vertex_holes.begin(), vertex_holes.end(),
                                    [&](int v) { return out.halfedge_handle(VertexHandle(v)).is_valid(); }),
                     vertex_holes.end());

  // Where each patch face ends up (only patch faces can be text: the flags are set from these
  // at the end, so no pass over the mesh's faces is needed).
  std::vector<int> patch_face_at(patch.faces.size());
  for (size_t i = 0; i < patch_face_at.size(); ++i) patch_face_at[i] = nf + static_cast<int>(i);

  // Faces first, then vertices, then edges: each pass only follows links the earlier
  // passes have already made consistent.
  const int new_nf = fill_holes(static_cast<int>(out.n_faces()), replaced, [&](int from, int to) {
    move_face(out, from, to);
    if (from >= nf) patch_face_at[from - nf] = to;
  });
  const int new_nv = fill_holes(static_cast<int>(out.n_vertices()), vertex_holes,
                                [&](int from, int to) { move_vertex(out, from, to); });
  const int new_ne = fill_holes(static_cast<int>(out.n_edges()), edge_holes,
                                [&](int from, int to) { move_edge(out, from, to); });
  out.resize(new_nv, new_ne, new_nf);

  if (text_faces) {
    text_faces->assign(new_nf, false);
    for (size_t i = 0; i < patch.faces.size() && i < patch.face_is_text.size(); ++i)
      if (patch.face_is_text[i]) (*text_faces)[patch_face_at[i]] = true;
  }
}

Mesh patch_to_mesh(const TextPatch& patch) {
  Mesh out;
  patch_to_mesh(patch, out);
  return out;
}

void patch_to_mesh(const TextPatch& patch, Mesh& out) {
  GEOTEXT_ASSERT(patch.text_only, "patch_to_mesh: the patch is not a text-only solid");
  out.clear();
  const int nb = patch.base_vertex_count;
  for (const auto& p : patch.vertices) out.add_vertex(to_om(p));
  for (const auto& t : patch.faces) {
    for (int v : t)
      GEOTEXT_ASSERT(v >= nb && v < nb + static_cast<int>(patch.vertices.size()),
                     "patch_to_mesh: a text-only face references a base vertex");
    auto f = out.add_face(OpenMesh::VertexHandle(t[0] - nb), OpenMesh::VertexHandle(t[1] - nb),
                          OpenMesh::VertexHandle(t[2] - nb));
    GEOTEXT_ASSERT(f.is_valid(), "patch_to_mesh: a face could not be stitched (non-manifold solid)");
  }
}

}  // namespace geotext
