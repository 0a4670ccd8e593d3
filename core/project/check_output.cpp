#include "core/project/check_output.h"

#include <unordered_map>
#include <unordered_set>

#include "core/base/edge_key.h"
#include "core/base/union_find.h"
#include "core/mesh/check_topology.h"

namespace geotext {

OutputCheck check_output(const Mesh& base, const Mesh& output) {
  return check_output(check_topology(base), output);
}

OutputCheck check_output(const TopologyCheck& in, const Mesh& output) {
  const TopologyCheck out = check_topology(output);
  OutputCheck r;
  r.checked = true;
  r.closed = out.closed;
  r.manifold = out.manifold;
  r.oriented = out.oriented;
  r.boundary_edges = out.boundary_edges;
  r.non_manifold_vertices = out.non_manifold_vertices;
  r.non_manifold_edges = out.non_manifold_edges;
  r.components = out.components;
  r.input_closed = in.closed;
  r.input_manifold = in.manifold;
  return r;
}

namespace {

// One edge of a replaced or a patch face: what it carries before and after the patch.
struct ChangedEdge {
  int base_faces = 0;   // faces on it in the base
  int kept_faces = 0;   // ... of which the output keeps
  int patch_faces = 0;  // patch faces on it
  int base_to = -1;     // where a base face's halfedge along it points
  int out_to = -1;      // where an output face's halfedge along it points
  int replaced = -1;    // a replaced face on it (index in replaced_faces), if any
  int patch_face = -1;  // a patch face on it, if any
  int out_faces() const { return kept_faces + patch_faces; }
};

}  // namespace

std::optional<OutputCheck> check_output_local(const Mesh& base, const TopologyCheck& base_topology,
                                              const TextPatch& patch) {
  if (patch.text_only) return std::nullopt;
  using OpenMesh::FaceHandle;
  using OpenMesh::VertexHandle;
  const int nb = patch.base_vertex_count;
  const std::unordered_set<int> replaced(patch.replaced_faces.begin(), patch.replaced_faces.end());

  // Only the edges of replaced and patch faces change; every other edge and its faces are
  // the base's.
  std::unordered_map<uint64_t, ChangedEdge> edges;
  auto edge = [&](int a, int b) -> ChangedEdge& {
    auto [it, fresh] = edges.try_emplace(undirected_edge_key(a, b));
    ChangedEdge& e = it->second;
    if (fresh && a < nb && b < nb) {
      const auto h = base.find_halfedge(VertexHandle(a), VertexHandle(b));
      if (h.is_valid())
        for (const auto hh : {h, base.opposite_halfedge_handle(h)}) {
          const FaceHandle f = base.face_handle(hh);
          if (!f.is_valid()) continue;
          ++e.base_faces;
          e.base_to = base.to_vertex_handle(hh).idx();
          if (replaced.count(f.idx())) continue;
          ++e.kept_faces;
          e.out_to = e.base_to;
        }
    }
    return e;
  };
  // Pieces of the region (replaced faces joined across edges) and of the patch.
  UnionFind region(patch.replaced_faces.size()), pieces(patch.faces.size());
  for (size_t i = 0; i < patch.replaced_faces.size(); ++i) {
    const auto c = face_corners(base, FaceHandle(patch.replaced_faces[i]));
    for (int k = 0; k < 3; ++k) {
      ChangedEdge& e = edge(c[k], c[(k + 1) % 3]);
      if (e.replaced >= 0) region.unite(e.replaced, static_cast<int>(i));
      e.replaced = static_cast<int>(i);
    }
  }
  for (size_t f = 0; f < patch.faces.size(); ++f) {
    const auto& t = patch.faces[f];
    for (int k = 0; k < 3; ++k) {
      ChangedEdge& e = edge(t[k], t[(k + 1) % 3]);
      ++e.patch_faces;
      e.out_to = t[(k + 1) % 3];
      if (e.patch_face >= 0) pieces.unite(e.patch_face, static_cast<int>(f));
      e.patch_face = static_cast<int>(f);
    }
  }

  // The boundary: the patch must keep each base boundary edge it touches, with its one face
  // running the same way, and make no new one. Then every vertex keeps its boundary gaps (two
  // or more: several fans, as check_topology counts them), and the base's figures hold.
  for (const auto& [key, e] : edges) {
    if (e.out_faces() > 2) return std::nullopt;  // not an output apply_patch builds
    if ((e.base_faces == 1) != (e.out_faces() == 1)) return std::nullopt;
    if (e.base_faces == 1 && e.out_to != e.base_to) return std::nullopt;
    // The patch joins the base only where the region did: across another base edge it could
    // join two pieces.
    if (e.replaced < 0 && e.kept_faces > 0 && e.patch_faces > 0) return std::nullopt;
  }
  OutputCheck r;
  r.checked = true;
  r.input_closed = base_topology.closed;
  r.input_manifold = base_topology.manifold;
  r.boundary_edges = base_topology.boundary_edges;
  r.non_manifold_vertices = base_topology.non_manifold_vertices;
  r.non_manifold_edges = 0;  // a halfedge output holds none (check_topology)

  // Pieces: when each piece of the region is taken over, all along its border, by one piece
  // of the patch of its own, and each piece of the patch holds on to kept base faces, the
  // output has the base's pieces. Anything else is left to the whole check.
  // (One patch piece over two region pieces could join two pieces of the base.)
  std::unordered_map<int, int> taken_over_by;  // region root -> patch root
  std::unordered_map<int, int> taking_over;    // patch root -> region root
  std::unordered_set<int> holding;             // patch roots with a kept base face beside them
  for (const auto& [key, e] : edges) {
    if (e.kept_faces == 0) continue;
    if (e.patch_face >= 0) holding.insert(pieces.find(e.patch_face));
    if (e.replaced < 0) continue;
    if (e.patch_face < 0) return std::nullopt;  // the border is open there
    const int p = pieces.find(e.patch_face), q = region.find(e.replaced);
    const auto [it, fresh] = taken_over_by.emplace(q, p);
    const auto [jt, first] = taking_over.emplace(p, q);
    if ((!fresh && it->second != p) || (!first && jt->second != q)) return std::nullopt;
  }
  for (size_t i = 0; i < patch.replaced_faces.size(); ++i)
    if (!taken_over_by.count(region.find(static_cast<int>(i)))) return std::nullopt;
  for (size_t f = 0; f < patch.faces.size(); ++f)
    if (!holding.count(pieces.find(static_cast<int>(f)))) return std::nullopt;
  r.components = base_topology.components;
  r.closed = r.boundary_edges == 0 && (base.n_faces() > patch.replaced_faces.size() || !patch.faces.empty());
  r.manifold = r.non_manifold_vertices == 0;
  r.oriented = true;  // a halfedge output holds no neighbours that disagree (check_topology)
  return r;
}

}  // namespace geotext
