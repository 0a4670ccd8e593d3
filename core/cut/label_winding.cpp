// Nonzero-winding labelling of the cut overlay (see the header).
#include "core/cut/label_winding.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <numeric>
#include <set>

#include "core/base/edge_key.h"
#include "core/base/edge_table.h"
#include "core/base/index_map.h"
#include "core/base/errors.h"
#include "core/base/union_find.h"

namespace geotext {
namespace {

using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;

}  // namespace

// Needle tips of T_F, then pieces of T_F (connected across interior edges) thinner than
// min_width on average, leave T_F (LabelOptions::min_piece_width), named in warnings.
void drop_slivers(TextRegion& out, const std::vector<std::array<int, 3>>& across,
                  const std::vector<const MappedContour*>& contours, const EdgeTable& contour_on,
                  double min_width) {
  const int R = static_cast<int>(out.triangles.size());
  auto pos = [&](int v) { return out.vertices[v].position; };
  auto on_boundary = [&](int tri, int k) {  // edge k of a T_F triangle borders no T_F triangle
    const int n = across[tri][k];
    return n < 0 || !out.inside[n];
  };
  // Spikes first: a triangle of T_F with two boundary edges that is thinner than min_width
  // (twice its area over its longest edge) is the end of a needle (an outline running out
  // and back along itself) or a sliver along the boundary; peeled off, tip first, it
  // changes the text by less than min_width and leaves the rest of its piece.
  int spikes = 0;
  std::set<int> spiked_glyphs;
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < R; ++i) {
      if (!out.inside[i]) continue;
      const auto& t = out.triangles[i];
      for (int k = 0; k < 3; ++k) {
        const int km = (k + 2) % 3;  // edges km (t[km] -> t[k]) and k (t[k] -> t[k+1]) meet at t[k]
        if (!on_boundary(i, k) || !on_boundary(i, km)) continue;
        const Vec3 p0 = pos(t[0]), p1 = pos(t[1]), p2 = pos(t[2]);
        const double longest = std::max({glm::length(p1 - p0), glm::length(p2 - p1), glm::length(p0 - p2)});
        if (!(longest > 0) || glm::length(glm::cross(p1 - p0, p2 - p0)) >= min_width * longest) continue;
        out.inside[i] = 0;
        ++spikes;
        const int c = contour_on.find(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
        if (c >= 0) spiked_glyphs.insert(contours[c]->glyph);
        changed = true;
        break;
      }
    }
  }
  if (spikes) {
    std::string list;
    for (int g : spiked_glyphs) list += (list.empty() ? "" : ", ") + std::to_string(g);
    out.warnings.push_back("cutting: " + std::to_string(spikes) + " needle-thin triangles of text" +
                           (list.empty() ? std::string() : " in glyph " + list) +
                           ", where an outline runs out and back along itself, were left out: no "
                           "solid that thin can be built");
  }
  std::vector<uint8_t> seen(R, 0);
  for (int s = 0; s < R; ++s) {
    if (!out.inside[s] || seen[s]) continue;
    std::vector<int> piece{s};
    seen[s] = 1;
    double area = 0, perimeter = 0;
    int contour = -1;
    for (size_t q = 0; q < piece.size(); ++q) {
      const auto& t = out.triangles[piece[q]];
      area += 0.5 * glm::length(glm::cross(pos(t[1]) - pos(t[0]), pos(t[2]) - pos(t[0])));
      for (int k = 0; k < 3; ++k) {
        const int u = t[k], v = t[(k + 1) % 3];
        const int n = across[piece[q]][k];
        if (n >= 0 && out.inside[n]) {
          if (!seen[n]) seen[n] = 1, piece.push_back(n);
          continue;
        }
        perimeter += glm::length(pos(v) - pos(u));
        if (contour < 0) contour = contour_on.find(std::min(u, v), std::max(u, v));
      }
    }
    if (!(perimeter > 0) || 2 * area / perimeter >= min_width) continue;
    for (int i : piece) out.inside[i] = 0;
    char width[32];
    std::snprintf(width, sizeof width, "%.3g", 2 * area / perimeter);
    out.warnings.push_back(
        "cutting: a sliver of text " + std::string(width) + " wide" +
        (contour >= 0 ? " in glyph " + std::to_string(contours[contour]->glyph) : std::string()) +
        ", where an outline crosses itself or runs along another, was left out: no solid that "
        "thin can be built");
  }
}

TextRegion label_winding(const Mesh& mesh, const CutOverlay& ov,
                         const std::vector<const MappedContour*>& contours,
                         const LabelOptions& opt) {
  return label_winding(mesh, make_mesh_geometry(mesh), ov, contours, opt);
}

TextRegion label_winding(const Mesh& mesh, const MeshGeometry& geom, const CutOverlay& ov,
                         const std::vector<const MappedContour*>& contours, const LabelOptions& opt) {
  GEOTEXT_ASSERT(geom.num_faces == static_cast<int>(mesh.n_faces()),
                 "label_winding: the MeshGeometry was made from another mesh");
  TextRegion out;
  // Directed contour pieces, counted: jump(u -> v) = #(u -> v) - #(v -> u). Edge tables
  // over the overlay's vertices rather than hash maps (core/base/edge_table.h).
  const int V = static_cast<int>(ov.vertices.size());
  std::vector<EdgeValue> piece_entries, contour_entries;
  piece_entries.reserve(ov.segments.size());
  contour_entries.reserve(ov.segments.size());
  std::vector<double> length(ov.contour_count, 0.0);
  for (const auto& s : ov.segments) {
    piece_entries.push_back({s.a, s.b, 0});
    contour_entries.push_back({std::min(s.a, s.b), std::max(s.a, s.b), s.contour});
    length[s.contour] += glm::length(ov.vertices[s.a].position - ov.vertices[s.b].position);
  }
  const EdgeTable pieces(V, piece_entries);
  const EdgeTable contour_on(V, contour_entries);  // undirected edge (lower vertex first) -> a contour on it
  auto jump = [&](int a, int b) { return pieces.count(a, b) - pieces.count(b, a); };
  double bound = 0;
  for (double L : length) bound += L * L / (4 * M_PI);
  bound *= opt.outside_area_factor;

  // The flood fill below asks about every edge of every face it visits: the faces the cut
  // touched in a hash set (a binary search mispredicts its way through each), the rarer
  // tagged base edges in a sorted array.
  IndexMap touched_set(ov.touched_faces.size());
  for (int f : ov.touched_faces) touched_set.emplace(f, 0);
  auto touched = [&](int f) { return touched_set.contains(f); };
  // Base edges (by their base vertices) that carry a contour piece: its ends are overlay
  // vertices on base vertices.
  std::vector<uint64_t> tagged_base_edges;
  for (const auto& s : ov.segments) {
    const CutVertex& ca = ov.vertices[s.a];
    const CutVertex& cb = ov.vertices[s.b];
    if (ca.kind == CutVertexKind::Vertex && cb.kind == CutVertexKind::Vertex)
      tagged_base_edges.push_back(undirected_edge_key(ca.base_vertex, cb.base_vertex));
  }
  std::sort(tagged_base_edges.begin(), tagged_base_edges.end());

  // Overlay triangle adjacency by directed edge.
  const int T = static_cast<int>(ov.triangles.size());
  std::vector<EdgeValue> tri_entries;
  tri_entries.reserve(3 * T);
  for (int i = 0; i < T; ++i)
    for (int k = 0; k < 3; ++k) tri_entries.push_back({ov.triangles[i].v[k], ov.triangles[i].v[(k + 1) % 3], i});
  const EdgeTable tri_of_edge(V, tri_entries);

  // Regions of untouched faces, split at contour pieces; bounded exploration.
  UnionFind uf;
  std::vector<double> region_area;
  std::vector<uint8_t> region_outside;
  std::vector<uint8_t> set_outside;  // per union-find root: some region of its set is outside
  // Untouched base face -> region (before union); the fill mostly meets about as many faces
  // as the cut touched.
  IndexMap region_of(2 * ov.touched_faces.size());
  auto base_tagged = [&](int a, int b) {
    return std::binary_search(tagged_base_edges.begin(), tagged_base_edges.end(), undirected_edge_key(a, b));
  };
  auto explore = [&](int seed) {
    if (region_of.contains(seed)) return;
    int r = uf.make();
    region_area.push_back(0);
    region_outside.push_back(0);
    set_outside.push_back(0);
    region_of.emplace(seed, r);
    std::deque<int> queue{seed};
    double area = 0;
    while (!queue.empty()) {
      int g = queue.front();
      queue.pop_front();
      area += geom.face_area[g];
      if (area > bound) {
        region_outside[r] = 1;
        set_outside[uf.find(r)] = 1;
        break;
      }
      const auto& corner = geom.corners[g];
      for (int k = 0; k < 3; ++k) {  // edge k runs from corner k to corner k + 1
        const int n = geom.neighbor[g][k];
        if (n < 0 || touched(n) || base_tagged(corner[k], corner[(k + 1) % 3])) continue;
        const auto [at, fresh] = region_of.emplace(n, r);
        if (!fresh) {
          const int other = uf.find(*at), own = uf.find(r);
          if (other == own) continue;  // mostly r itself
          const bool outside = set_outside[other] || set_outside[own];
          uf.unite(*at, r);
          set_outside[uf.find(r)] = outside;
          if (outside) {
            // Joined to a region known to reach past the bound: outside too, and exploring
            // it further changes nothing (every region left unexplored is outside).
            region_outside[r] = 1;
            region_area[r] = area;
            return;
          }
          continue;
        }
        queue.push_back(n);
      }
    }
    region_area[r] = area;
  };

  // Graph: overlay triangles 0..T-1, then regions; link(L, R, j) means w(L) = w(R) + j.
  struct Link {
    int l, r, j;
    int contour;  // a contour on the shared edge, or -1
  };
  auto contour_at = [&](int a, int b) { return contour_on.find(std::min(a, b), std::max(a, b)); };
  std::vector<Link> links;
  for (int i = 0; i < T; ++i) {
    for (int k = 0; k < 3; ++k) {
      int u = ov.triangles[i].v[k], v = ov.triangles[i].v[(k + 1) % 3];
      const int across = tri_of_edge.find(v, u);
      if (across >= 0) {
        if (across > i) links.push_back({i, across, jump(u, v), contour_at(u, v)});
        continue;
      }
      const CutVertex& cu = ov.vertices[u];
      const CutVertex& cv = ov.vertices[v];
      if (cu.kind != CutVertexKind::Vertex || cv.kind != CutVertexKind::Vertex) continue;
      auto h = mesh.find_halfedge(VertexHandle(cv.base_vertex), VertexHandle(cu.base_vertex));
      if (!h.is_valid() || !mesh.face_handle(h).is_valid()) continue;
      int g = mesh.face_handle(h).idx();
      if (touched(g)) continue;
      explore(g);
      links.push_back({i, -1 - g, jump(u, v), contour_at(u, v)});
    }
  }
  // Contour pieces on whole base edges between two untouched faces.
  std::set<uint64_t> seen_edges;
  for (const auto& s : ov.segments) {
    const CutVertex& ca = ov.vertices[s.a];
    const CutVertex& cb = ov.vertices[s.b];
    if (ca.kind != CutVertexKind::Vertex || cb.kind != CutVertexKind::Vertex) continue;
    if (!seen_edges.insert(undirected_edge_key(s.a, s.b)).second) continue;
    auto h = mesh.find_halfedge(VertexHandle(ca.base_vertex), VertexHandle(cb.base_vertex));
    if (!h.is_valid()) continue;
    auto fl = mesh.face_handle(h), fr = mesh.face_handle(mesh.opposite_halfedge_handle(h));
    if (!fl.is_valid() || !fr.is_valid() || touched(fl.idx()) || touched(fr.idx())) continue;
    explore(fl.idx());
    explore(fr.idx());
    links.push_back({-1 - fl.idx(), -1 - fr.idx(), jump(s.a, s.b), contour_at(s.a, s.b)});
  }

  out.explored_faces = static_cast<int>(region_of.size());
  // Compact region roots into graph nodes.
  IndexMap node_of_root;
  std::vector<int> root_of_node;
  auto graph_node = [&](int x) {
    if (x >= 0) return x;
    const int region = region_of.find(-1 - x);
    GEOTEXT_ASSERT(region >= 0, "label_winding: a linked face was never explored");
    int root = uf.find(region);
    const auto [at, fresh] = node_of_root.emplace(root, T + static_cast<int>(root_of_node.size()));
    const int node = *at;
    if (fresh) root_of_node.push_back(root);
    return node;
  };
  for (auto& l : links) {
    l.l = graph_node(l.l);
    l.r = graph_node(l.r);
  }
  const int N = T + static_cast<int>(root_of_node.size());
  // Each node's links in rows of one array (a node's in the links' order), and the contours on
  // the links of each node: a vector per node would cost a few allocations per triangle.
  std::vector<int> adj_start(N + 1, 0), contour_start(N + 1, 0);
  for (const auto& l : links) {
    ++adj_start[l.l + 1];
    ++adj_start[l.r + 1];
    if (l.contour >= 0) ++contour_start[l.l + 1];
  }
  for (int n = 0; n < N; ++n) {
    adj_start[n + 1] += adj_start[n];
    contour_start[n + 1] += contour_start[n];
  }
  std::vector<std::pair<int, int>> adj(adj_start[N]);  // (neighbour, w(nb) - w(self))
  std::vector<int> node_contour(contour_start[N]);
  {
    std::vector<int> adj_at(adj_start.begin(), adj_start.end() - 1);
    std::vector<int> contour_at_node(contour_start.begin(), contour_start.end() - 1);
    for (const auto& l : links) {
      adj[adj_at[l.l]++] = {l.r, -l.j};
      adj[adj_at[l.r]++] = {l.l, l.j};
      if (l.contour >= 0) node_contour[contour_at_node[l.l]++] = l.contour;
    }
  }
  auto tri_area = [&](int i) {
    const auto& t = ov.triangles[i].v;
    return 0.5 * glm::length(glm::cross(ov.vertices[t[1]].position - ov.vertices[t[0]].position,
                                        ov.vertices[t[2]].position - ov.vertices[t[0]].position));
  };
  std::vector<double> node_area(N, 0.0);
  std::vector<uint8_t> node_outside(N, 0);
  for (int n = T; n < N; ++n) {
    int root = root_of_node[n - T];
    for (size_t r = 0; r < region_area.size(); ++r) {
      if (uf.find(static_cast<int>(r)) != root) continue;
      node_area[n] += region_area[r];
      node_outside[n] |= region_outside[r];
    }
  }

  std::vector<int> w(N, 0);
  std::vector<uint8_t> done(N, 0);
  std::vector<int> comp;
  for (int s = 0; s < N; ++s) {
    if (done[s]) continue;
    comp.assign(1, s);
    done[s] = 1;
    w[s] = 0;
    bool conflict = false;
    for (size_t q = 0; q < comp.size(); ++q) {
      int x = comp[q];
      for (int k = adj_start[x]; k < adj_start[x + 1]; ++k) {
        const auto [y, d] = adj[k];
        if (!done[y]) {
          done[y] = 1;
          w[y] = w[x] + d;
          comp.push_back(y);
        } else if (w[y] != w[x] + d) {
          conflict = true;
        }
      }
    }
    // Fix the offset: the outside has winding 0.
    int ref = -1;
    for (int x : comp)
      if (node_outside[x]) {
        if (ref >= 0 && w[x] != w[ref]) conflict = true;
        if (ref < 0) ref = x;
      }
    if (conflict) {
      out.winding_consistent = false;
      for (int x : comp)
        for (int k = contour_start[x]; k < contour_start[x + 1]; ++k)
          out.inconsistent_contours.push_back(node_contour[k]);
    }
    bool fallback = ref < 0;
    if (fallback) {
      // A small closed mesh: every region was explored. The largest is the outside; that
      // is only doubtful when the text would then cover more than it leaves.
      for (int x : comp)
        if (x >= T && (ref < 0 || node_area[x] > node_area[ref])) ref = x;
      if (ref < 0) {
        ref = comp[0];
        for (int x : comp)
          if (w[x] < w[ref]) ref = x;
      }
    }
    int shift = w[ref];
    for (int x : comp) w[x] -= shift;
    if (fallback) {
      double text = 0, rest = 0;
      for (int x : comp) {
        double a = x >= T ? node_area[x] : tri_area(x);
        (w[x] != 0 ? text : rest) += a;
      }
      if (text > rest) out.outside_found = false;
    }
  }
  std::sort(out.inconsistent_contours.begin(), out.inconsistent_contours.end());
  out.inconsistent_contours.erase(
      std::unique(out.inconsistent_contours.begin(), out.inconsistent_contours.end()),
      out.inconsistent_contours.end());
  if (!out.winding_consistent) {
    std::set<int> glyphs;
    for (int c : out.inconsistent_contours) glyphs.insert(contours[c]->glyph);
    std::string list;
    for (int g : glyphs) list += (list.empty() ? "" : ", ") + std::to_string(g);
    out.warnings.push_back(
        "cutting: the outlines do not bound a consistent region (an open, self-overlapping or "
        "non-contractible contour) among glyphs " + list + "; the winding was not guessed");
  }
  if (!out.outside_found)
    out.warnings.push_back(
        "cutting: the text would cover more of the mesh than it leaves; the largest region "
        "was taken as the outside");

  // Assemble the region: overlay triangles, then enclosed untouched faces.
  out.vertices = ov.vertices;
  IndexMap region_of_base = ov.vertex_of_base;
  auto region_vertex = [&](int v) { return vertex_of_base(region_of_base, out.vertices, mesh, v); };
  for (int i = 0; i < T; ++i) {
    out.triangles.push_back(ov.triangles[i].v);
    out.source_face.push_back(ov.triangles[i].base_face);
    out.winding.push_back(w[i]);
  }
  std::vector<int> enclosed;
  region_of.for_each([&](int f, int r) {
    const int node = node_of_root.find(uf.find(r));
    if (node < 0 || w[node] == 0) return;
    if (node_outside[node]) return;  // inconsistent: already reported
    enclosed.push_back(f);
  });
  std::sort(enclosed.begin(), enclosed.end());
  for (int f : enclosed) {
    auto c = face_corners(mesh, FaceHandle(f));
    out.triangles.push_back({region_vertex(c[0]), region_vertex(c[1]), region_vertex(c[2])});
    out.source_face.push_back(f);
    out.winding.push_back(w[node_of_root.find(uf.find(region_of.find(f)))]);
  }
  out.enclosed_base_faces = static_cast<int>(enclosed.size());
  out.replaced_faces = ov.touched_faces;
  out.replaced_faces.insert(out.replaced_faces.end(), enclosed.begin(), enclosed.end());
  std::sort(out.replaced_faces.begin(), out.replaced_faces.end());
  const int R = static_cast<int>(out.triangles.size());
  out.inside.resize(R);
  for (int i = 0; i < R; ++i) out.inside[i] = out.winding[i] != 0;

  // The triangle across each edge of each region triangle (-1: none), looked up once: the
  // passes below ask about every edge of every text triangle, some several times.
  const EdgeTable region_tri = EdgeTable::of_triangles(static_cast<int>(out.vertices.size()), out.triangles);
  std::vector<std::array<int, 3>> across(R);
  for (int i = 0; i < R; ++i)
    for (int k = 0; k < 3; ++k) across[i][k] = region_tri.find(out.triangles[i][(k + 1) % 3], out.triangles[i][k]);
  if (opt.min_piece_width > 0) drop_slivers(out, across, contours, contour_on, opt.min_piece_width);
  for (int i = 0; i < R; ++i) out.text_triangle_count += out.inside[i];

  // Boundary of T_F and V_pair.
  std::vector<int> comp_contour(R, -1);
  std::vector<int> vpair;
  for (int i = 0; i < R; ++i) {
    if (!out.inside[i]) continue;
    for (int k = 0; k < 3; ++k) {
      int u = out.triangles[i][k], v = out.triangles[i][(k + 1) % 3];
      const int n = across[i][k];
      if (n >= 0 && out.inside[n]) continue;
      bool outer = n >= 0;
      if (!outer && out.vertices[u].kind == CutVertexKind::Vertex &&
          out.vertices[v].kind == CutVertexKind::Vertex) {
        auto h = mesh.find_halfedge(VertexHandle(out.vertices[v].base_vertex),
                                    VertexHandle(out.vertices[u].base_vertex));
        outer = h.is_valid() && mesh.face_handle(h).is_valid();
      }
      out.boundary_edges.push_back({u, v});
      out.boundary_triangle.push_back(i);
      out.boundary_has_outer.push_back(outer);
      vpair.push_back(u);
      vpair.push_back(v);
      const int c = contour_on.find(std::min(u, v), std::max(u, v));
      if (c >= 0) comp_contour[i] = c;
    }
  }
  std::sort(vpair.begin(), vpair.end());
  vpair.erase(std::unique(vpair.begin(), vpair.end()), vpair.end());
  out.boundary_vertices = std::move(vpair);
  // Spread a bounding contour over each connected piece of T_F (for glyph names, normals).
  out.contour_of_triangle.assign(R, -1);
  std::vector<uint8_t> seen(R, 0);
  for (int s = 0; s < R; ++s) {
    if (!out.inside[s] || seen[s]) continue;
    comp.assign(1, s);
    seen[s] = 1;
    int contour = -1;
    for (size_t q = 0; q < comp.size(); ++q) {
      int i = comp[q];
      if (contour < 0) contour = comp_contour[i];
      for (int k = 0; k < 3; ++k) {
        const int n = across[i][k];
        if (n < 0 || !out.inside[n] || seen[n]) continue;
        seen[n] = 1;
        comp.push_back(n);
      }
    }
    for (int i : comp) out.contour_of_triangle[i] = contour;
  }
  return out;
}

}  // namespace geotext
