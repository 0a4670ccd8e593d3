// Output checks around a text patch (see the header).
#include "core/patch/check_patch.h"

#include <algorithm>
#include <cmath>

#include "core/base/edge_key.h"
#include "core/base/index_map.h"
#include "core/base/errors.h"
#include "core/patch/find_intersections.h"

namespace geotext {
namespace {

using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;

// A patch's faces (and base faces beside them) as a soup with its own compact vertex
// numbering: each patch vertex once, a base one at its base position.
struct PatchSoup {
  const Mesh& base;
  const TextPatch& patch;
  std::vector<Vec3> positions;
  std::vector<std::array<int, 3>> triangles;
  IndexMap local;                      // base vertex -> soup vertex
  std::vector<int> fresh_local;        // new patch vertex (v - base_vertex_count) -> soup vertex
  int index(int v) {
    const int nb = patch.base_vertex_count;
    if (v >= nb) {
      if (fresh_local.empty()) fresh_local.assign(patch.vertices.size(), -1);
      int& at = fresh_local[v - nb];
      if (at < 0) at = static_cast<int>(positions.size()), positions.push_back(patch.vertices[v - nb]);
      return at;
    }
    const auto [at, fresh] = local.emplace(v, static_cast<int>(positions.size()));
    if (fresh) positions.push_back(point(base, v));
    return *at;
  }
  void add(const std::array<int, 3>& t) { triangles.push_back({index(t[0]), index(t[1]), index(t[2])}); }
};

double signed_volume(const Vec3& a, const Vec3& b, const Vec3& c) {
  return glm::dot(a, glm::cross(b, c)) / 6.0;
}

}  // namespace

std::vector<std::pair<int, int>> find_self_intersections(
    const std::vector<Vec3>& pos, const std::vector<std::array<int, 3>>& tris, int first_checked) {
  return find_intersections(pos, tris, first_checked);
}

std::vector<std::pair<int, int>> find_self_intersections(const Mesh& mesh,
                                                         const std::atomic<bool>* cancel) {
  std::vector<Vec3> pos;
  pos.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) pos.push_back(to_glm(mesh.point(v)));
  std::vector<std::array<int, 3>> tris;
  tris.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) tris.push_back(face_corners(mesh, f));
  return find_intersections(pos, tris, 0, cancel);
}

namespace {

// The corner at v of a face (v, a, b), counter-clockwise: the edge a -> b of v's link.
struct Wedge {
  int v, a, b;
};

// Whether the wedges around one vertex make one chain or one cycle: every a and every b at
// most once, and the walk along them from the chain's start (an a that is no b; any a on a
// cycle) visits every wedge. Sorted, for a vertex of many faces.
bool one_turn(std::vector<Wedge>& around, std::vector<int>& ends) {
  const int first_a = around[0].a;
  std::sort(around.begin(), around.end(), [](const Wedge& x, const Wedge& y) { return x.a < y.a; });
  ends.clear();
  for (const Wedge& w : around) ends.push_back(w.b);
  std::sort(ends.begin(), ends.end());
  bool ok = std::adjacent_find(around.begin(), around.end(), [](const Wedge& x, const Wedge& y) {
              return x.a == y.a;
            }) == around.end() &&
            std::adjacent_find(ends.begin(), ends.end()) == ends.end();
  if (!ok) return false;
  auto next = [&](int x) -> const Wedge* {
    auto it = std::lower_bound(around.begin(), around.end(), x,
                               [](const Wedge& w, int key) { return w.a < key; });
    return it != around.end() && it->a == x ? &*it : nullptr;
  };
  int start = first_a;
  for (const Wedge& w : around)
    if (!std::binary_search(ends.begin(), ends.end(), w.a)) start = w.a;
  size_t steps = 0;
  for (const Wedge* w = next(start); w && steps <= around.size(); w = next(w->b)) {
    ++steps;
    if (w->b == start) break;
  }
  return steps == around.size();
}

// The same by looking at every pair, for the few wedges of most vertices: cheaper than the
// sorts. Where several chains or cycles start, any start leaves wedges unvisited, so the
// answer does not depend on which one is taken.
constexpr size_t kFewWedges = 16;
bool one_turn_among_few(const std::vector<Wedge>& around) {
  const size_t d = around.size();
  for (size_t i = 0; i < d; ++i)
    for (size_t j = i + 1; j < d; ++j)
      if (around[i].a == around[j].a || around[i].b == around[j].b) return false;
  auto next = [&](int x) -> const Wedge* {
    for (const Wedge& w : around)
      if (w.a == x) return &w;
    return nullptr;
  };
  auto is_an_end = [&](int x) {
    for (const Wedge& w : around)
      if (w.b == x) return true;
    return false;
  };
  int start = around[0].a;
  for (const Wedge& w : around)
    if (!is_an_end(w.a)) start = w.a;
  size_t steps = 0;
  for (const Wedge* w = next(start); w && steps <= d; w = next(w->b)) {
    ++steps;
    if (w->b == start) break;
  }
  return steps == d;
}

PatchTopology topology(const Mesh& base, const TextPatch& patch, const IndexMap* only) {
  // Counting sorts over the patch's own vertex numbering rather than hash maps or comparison
  // sorts: a patch has a few thousand faces, and this runs once per glyph group and once on
  // the merged patch.
  PatchTopology out;
  const int nb = patch.base_vertex_count;
  // Index maps for "replaced?" and "which patch vertex?": asked for every corner and every
  // face around the patch's base vertices, they cost a probe where a binary search took ten.
  IndexMap replaced(patch.replaced_faces.size());  // replaced face -> times listed
  for (int f : patch.replaced_faces) ++*replaced.emplace(f, 0).first;
  auto is_replaced = [&](int f) { return replaced.contains(f); };
  auto counted = [&](int v) { return v < nb && only->contains(v); };  // with `only`
  // With `only`, the faces at its vertices: every edge and fan counted has all its faces
  // among them.
  std::vector<std::array<int, 3>> near;
  if (only && only->size() > 0) {
    // The counted vertices span a small range of indices: most corners are told apart by it
    // before any lookup.
    int lowest = nb, highest = -1;
    only->for_each([&](int v, int) { lowest = std::min(lowest, v), highest = std::max(highest, v); });
    const auto maybe = [&](int v) { return static_cast<unsigned>(v - lowest) <= static_cast<unsigned>(highest - lowest); };
    for (const auto& t : patch.faces)
      if ((maybe(t[0]) | maybe(t[1]) | maybe(t[2])) && (counted(t[0]) || counted(t[1]) || counted(t[2])))
        near.push_back(t);
  }
  const std::vector<std::array<int, 3>>& faces = only ? near : patch.faces;
  // Patch vertices numbered 0..n-1: its new vertices by index, then the base vertices its
  // faces use, in the order the faces first name them.
  const int fresh = static_cast<int>(patch.vertices.size());
  IndexMap base_local;  // base vertex -> its place in base_used
  std::vector<int> base_used;
  for (const auto& t : faces)
    for (int v : t)
      if (v < nb && base_local.emplace(v, static_cast<int>(base_used.size())).second) base_used.push_back(v);
  const int n = fresh + static_cast<int>(base_used.size());
  auto local_of = [&](int v) {
    if (v >= nb) return v - nb;
    const int at = base_local.find(v);
    return at >= 0 ? fresh + at : -1;
  };
  // Buckets by vertex (a counting sort, in face order): every directed edge of the patch
  // faces under the lower vertex of its edge, and every face corner (its wedge) under its own.
  struct Side {
    int other;        // the edge's higher vertex
    int other_local;  // its number in the patch
    bool down;        // true: it runs from the higher vertex to the lower one
  };
  const size_t corners = 3 * faces.size();
  std::vector<int> corner_local(corners);
  std::vector<int> edge_start(n + 1, 0), wedge_start(n + 1, 0);
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) corner_local[3 * f + k] = local_of(faces[f][k]);
  for (size_t f = 0; f < faces.size(); ++f) {
    const auto& t = faces[f];
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++edge_start[(a < b ? corner_local[3 * f + k] : corner_local[3 * f + (k + 1) % 3]) + 1];
      ++wedge_start[corner_local[3 * f + k] + 1];
    }
  }
  for (int v = 0; v < n; ++v) edge_start[v + 1] += edge_start[v], wedge_start[v + 1] += wedge_start[v];
  std::vector<Side> sides(corners);
  std::vector<Wedge> wedges(corners);
  {
    std::vector<int> edge_fill(edge_start.begin(), edge_start.end() - 1);
    std::vector<int> wedge_fill(wedge_start.begin(), wedge_start.end() - 1);
    for (size_t f = 0; f < faces.size(); ++f) {
      const auto& t = faces[f];
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        const int la = corner_local[3 * f + k], lb = corner_local[3 * f + (k + 1) % 3];
        sides[edge_fill[a < b ? la : lb]++] = {std::max(a, b), a < b ? lb : la, a > b};
        wedges[wedge_fill[corner_local[3 * f + k]]++] = {a, b, t[(k + 2) % 3]};
      }
    }
  }
  auto count_of = [&](int a, int b) {  // patch faces holding directed edge a -> b
    const int low = local_of(std::min(a, b));
    if (low < 0) return 0;
    int count = 0;
    for (int i = edge_start[low]; i < edge_start[low + 1]; ++i)
      count += sides[i].other == std::max(a, b) && sides[i].down == (a > b) ? 1 : 0;
    return count;
  };
  auto kept_face_with = [&](int a, int b) {  // a kept base face holding directed edge a -> b
    if (patch.text_only || a >= nb || b >= nb) return false;
    auto h = base.find_halfedge(VertexHandle(a), VertexHandle(b));
    return h.is_valid() && base.face_handle(h).is_valid() && !is_replaced(base.face_handle(h).idx());
  };
  auto base_boundary = [&](int a, int b) {  // base edge a -> b exists with no face on it
    if (patch.text_only || a >= nb || b >= nb) return false;
    auto h = base.find_halfedge(VertexHandle(a), VertexHandle(b));
    return h.is_valid() && !base.face_handle(h).is_valid();
  };
  // Directed edge a -> b held by `count` patch faces, its reverse by `reverse` of them.
  auto tally = [&](int a, int b, int count, int reverse) {
    if (count > 1 || kept_face_with(a, b)) ++out.duplicate_edges;
    const int opposite = reverse + (kept_face_with(b, a) ? 1 : 0);
    if (opposite == 0 && !base_boundary(b, a)) ++out.open_edges;
  };
  // Each edge once, from the bucket of its lower vertex: its two directions counted together,
  // per higher vertex (marked with the lower one's number, so nothing is cleared between).
  std::vector<int> mark(n, -1), ups(n, 0), downs(n, 0), highs;
  for (int v = 0; v < n; ++v) {
    const int lo = v < fresh ? nb + v : base_used[v - fresh];
    highs.clear();
    for (int i = edge_start[v]; i < edge_start[v + 1]; ++i) {
      const int h = sides[i].other_local;
      if (mark[h] != v) mark[h] = v, ups[h] = downs[h] = 0, highs.push_back(i);
      ++(sides[i].down ? downs[h] : ups[h]);
    }
    for (int i : highs) {
      const int h = sides[i].other_local, hi = sides[i].other;
      if (only && !counted(lo) && !counted(hi)) continue;
      if (ups[h] > 0) tally(lo, hi, ups[h], downs[h]);
      if (downs[h] > 0) tally(hi, lo, downs[h], ups[h]);
    }
  }
  // The border of the replaced region must be taken over by the patch, edge for edge.
  if (!patch.text_only) {
    auto border = [&](int f) {
      for (auto h : base.fh_range(FaceHandle(f))) {
        auto g = base.face_handle(base.opposite_halfedge_handle(h));
        if (!g.is_valid() || is_replaced(g.idx())) continue;
        int a = base.from_vertex_handle(h).idx(), b = base.to_vertex_handle(h).idx();
        if (only && !counted(a) && !counted(b)) continue;
        if (count_of(a, b) == 0) ++out.open_edges;
      }
    };
    if (only) {
      // The replaced faces with a counted corner, found around those few vertices rather
      // than by the corners of every replaced face; each as often as the patch lists it.
      std::vector<int> at;
      only->for_each([&](int v, int) {
        if (v >= nb || v >= static_cast<int>(base.n_vertices())) return;
        for (auto f : base.vf_range(VertexHandle(v)))
          if (is_replaced(f.idx())) at.push_back(f.idx());
      });
      std::sort(at.begin(), at.end());
      at.erase(std::unique(at.begin(), at.end()), at.end());
      for (int f : at)
        for (int k = replaced.find(f); k > 0; --k) border(f);
    } else {
      for (int f : patch.replaced_faces) border(f);
    }
  }
  // Vertex fans: the link of each patch vertex must be one chain or one cycle (one_turn).
  std::vector<Wedge> around;
  std::vector<int> ends;
  for (int lv = 0; lv < n; ++lv) {
    if (wedge_start[lv] == wedge_start[lv + 1]) continue;
    const int v = wedges[wedge_start[lv]].v;
    if (only && !counted(v)) continue;
    around.assign(wedges.begin() + wedge_start[lv], wedges.begin() + wedge_start[lv + 1]);
    if (!patch.text_only && v < nb)
      for (auto f : base.vf_range(VertexHandle(v))) {
        if (is_replaced(f.idx())) continue;
        auto c = face_corners(base, f);
        int k = c[0] == v ? 0 : c[1] == v ? 1 : 2;
        around.push_back({v, c[(k + 1) % 3], c[(k + 2) % 3]});
      }
    const bool ok = around.size() <= kFewWedges ? one_turn_among_few(around) : one_turn(around, ends);
    if (!ok) ++out.non_manifold_vertices;
  }
  out.seamless = out.open_edges == 0 && out.duplicate_edges == 0;
  out.manifold = out.non_manifold_vertices == 0;
  return out;
}

}  // namespace

PatchTopology check_patch_topology(const Mesh& base, const TextPatch& patch) { return topology(base, patch, nullptr); }

PatchTopology check_patch_topology_at(const Mesh& base, const TextPatch& patch, const IndexMap& at) {
  return topology(base, patch, &at);
}

double patch_volume_change(const Mesh& base, const TextPatch& patch) {
  const int nb = patch.base_vertex_count;
  auto pos = [&](int v) { return v < nb ? point(base, v) : patch.vertices[v - nb]; };
  double vol = 0;
  for (const auto& t : patch.faces) vol += signed_volume(pos(t[0]), pos(t[1]), pos(t[2]));
  if (!patch.text_only)
    for (int f : patch.replaced_faces) {
      auto c = face_corners(base, FaceHandle(f));
      vol -= signed_volume(point(base, c[0]), point(base, c[1]), point(base, c[2]));
    }
  return vol;
}

std::vector<PatchIntersection> find_patch_intersections(const Mesh& base, const TextPatch& patch,
                                                        const SurfaceQuery* query, bool cut) {
  const int nb = patch.base_vertex_count;
  PatchSoup soup{base, patch, {}, {}, {}, {}};
  std::vector<int> base_face_of;  // per context triangle: its base face
  if (!patch.text_only) {
    // Kept base faces near the patch: those whose box meets the box of a glyph's faces (one
    // box per glyph keeps a long curved line from pulling in the whole mesh). A box search
    // rather than a walk over the surface: a deep engraving can reach the far side of a thin
    // part, which no walk finds.
    std::vector<std::pair<int, BBox>> boxes;  // per glyph (-1: the surface around the text)
    for (size_t f = 0; f < patch.faces.size(); ++f) {
      const int g = f < patch.face_glyph.size() ? patch.face_glyph[f] : -1;
      auto it = std::find_if(boxes.begin(), boxes.end(), [g](const auto& b) { return b.first == g; });
      if (it == boxes.end()) it = boxes.insert(boxes.end(), {g, BBox{}});
      for (int v : patch.faces[f]) it->second.extend(v < nb ? point(base, v) : patch.vertices[v - nb]);
    }
    std::vector<int> replaced = patch.replaced_faces;
    if (!std::is_sorted(replaced.begin(), replaced.end())) std::sort(replaced.begin(), replaced.end());
    std::vector<int> near;
    std::vector<int> found;
    for (auto& [g, box] : boxes) {
      const double margin = 1e-9 * std::max(box.diagonal(), 1e-300);
      box.min -= Vec3(margin);
      box.max += Vec3(margin);
      found.clear();
      if (query) {
        query->faces_in_box(box, found);
      } else {
        for (auto f : base.faces()) {
          BBox b;
          for (int v : face_corners(base, f)) b.extend(point(base, v));
          if (glm::all(glm::lessThanEqual(b.min, box.max)) && glm::all(glm::lessThanEqual(box.min, b.max)))
            found.push_back(f.idx());
        }
      }
      for (int f : found)
        if (!std::binary_search(replaced.begin(), replaced.end(), f)) near.push_back(f);
    }
    std::sort(near.begin(), near.end());  // deterministic soup order
    near.erase(std::unique(near.begin(), near.end()), near.end());
    for (int f : near) {
      soup.add(face_corners(base, FaceHandle(f)));
      base_face_of.push_back(f);
    }
  }
  const int first = static_cast<int>(soup.triangles.size());
  for (const auto& t : patch.faces) soup.add(t);
  std::vector<PatchIntersection> out;
  for (auto [i, j] : find_intersections(soup.positions, soup.triangles, first, nullptr, cut)) {
    // i <= j and j is always a patch face: i is a base face when it lies in the context.
    if (i < first)
      out.push_back({j - first, base_face_of[i], true});
    else
      out.push_back({i - first, j - first, false});
  }
  return out;
}

std::vector<PatchIntersection> find_patch_parts_meeting(const Mesh& base, const TextPatch& patch,
                                                        const std::vector<int>& part_of_face,
                                                        const std::atomic<bool>* cancel) {
  GEOTEXT_ASSERT(part_of_face.size() == patch.faces.size(), "find_patch_parts_meeting: one part per face");
  // Only a face whose box meets another part's box can meet that part (parts side by side,
  // glyph groups along a line, leave most faces out): the search is over those faces alone.
  // Each face of a meeting pair is among them, so the pairs are those of a search of all.
  const int nb = patch.base_vertex_count;
  const size_t n = patch.faces.size();
  std::vector<BBox> box(n);
  std::vector<std::pair<int, BBox>> part_box;  // a few parts
  for (size_t f = 0; f < n; ++f) {
    for (int v : patch.faces[f]) box[f].extend(v < nb ? point(base, v) : patch.vertices[v - nb]);
    auto it = std::find_if(part_box.begin(), part_box.end(), [&](const auto& p) { return p.first == part_of_face[f]; });
    if (it == part_box.end()) it = part_box.insert(part_box.end(), {part_of_face[f], BBox{}});
    it->second.extend(box[f].min);
    it->second.extend(box[f].max);
  }
  auto meet = [](const BBox& a, const BBox& b) {
    return glm::all(glm::lessThanEqual(a.min, b.max)) && glm::all(glm::lessThanEqual(b.min, a.max));
  };
  PatchSoup soup{base, patch, {}, {}, {}, {}};
  std::vector<int> face_of, part_of;  // per soup triangle: its patch face and part
  for (size_t f = 0; f < n; ++f)
    for (const auto& [part, b] : part_box)
      if (part != part_of_face[f] && meet(b, box[f])) {
        soup.add(patch.faces[f]);
        face_of.push_back(static_cast<int>(f));
        part_of.push_back(part_of_face[f]);
        break;
      }
  std::vector<PatchIntersection> out;
  for (auto [i, j] : find_intersections_across(soup.positions, soup.triangles, part_of, cancel))
    out.push_back({face_of[i], face_of[j], false});
  return out;
}

int count_patch_self_intersections(const Mesh& base, const TextPatch& patch,
                                   const SurfaceQuery* query) {
  return static_cast<int>(find_patch_intersections(base, patch, query).size());
}

}  // namespace geotext
