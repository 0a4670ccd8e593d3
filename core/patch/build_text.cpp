// Emboss / engrave / imprint / text-only patches (see the header).
#include "core/patch/build_text.h"

#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

#include "core/base/errors.h"
#include "core/base/timing.h"
#include "core/patch/check_patch.h"
#include "core/geodesic/surface_query.h"

namespace geotext {
namespace {

uint64_t key(int a, int b) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

// The base surface's normal at a region vertex, interpolated from the vertex normals.
Vec3 surface_normal(const Mesh& mesh, const MeshGeometry& geom, const CutVertex& v) {
  Vec3 n(0.0);
  if (v.kind == CutVertexKind::Vertex) {
    n = geom.vertex_normals[v.base_vertex];
  } else if (v.kind == CutVertexKind::Edge) {
    auto h = mesh.halfedge_handle(OpenMesh::EdgeHandle(v.edge), 0);
    n = (1 - v.t) * geom.vertex_normals[mesh.from_vertex_handle(h).idx()] +
        v.t * geom.vertex_normals[mesh.to_vertex_handle(h).idx()];
  } else {
    const auto& c = geom.corners[v.face];
    n = v.bary.x * geom.vertex_normals[c[0]] + v.bary.y * geom.vertex_normals[c[1]] +
        v.bary.z * geom.vertex_normals[c[2]];
  }
  double len = glm::length(n);
  return len > 0 ? n / len : Vec3(0, 0, 1);
}

std::string glyph_name(const MappedText* text, int glyph) {
  if (text && glyph >= 0 && glyph < static_cast<int>(text->glyphs.size()))
    return "'" + text->glyphs[glyph].text + "' (glyph " + std::to_string(glyph) + ")";
  return "glyph " + std::to_string(glyph);
}

}  // namespace

TextPatch build_text(const Mesh& mesh, const MeshGeometry& geom, const MappedText& text,
                     const BuildOptions& opt, BuildReport* report) {
  return build_text(mesh, geom, text.all_contours(), opt, report, &text);
}

TextPatch build_text(const Mesh& mesh, const MeshGeometry& geom,
                     const std::vector<const MappedContour*>& contours, const BuildOptions& opt,
                     BuildReport* report, const MappedText* text) {
  BuildReport local_report;
  BuildReport& rep = report ? *report : local_report;
  rep = BuildReport{};
  const double d = opt.offset;
  if (!std::isfinite(d)) throw InputError("offset must be a finite number (got " + std::to_string(d) + ")");
  double diag = geom.bbox.diagonal();
  if (std::abs(d) > diag)
    throw InputError("offset " + std::to_string(d) + " is larger than the whole mesh (bounding box diagonal " +
                     std::to_string(diag) + "); use a smaller --offset");
  if (opt.text_only && d == 0)
    throw InputError("a text-only solid needs a nonzero offset (its thickness)");
  GEOTEXT_ASSERT(geom.num_faces == static_cast<int>(mesh.n_faces()),
                 "build_text: the MeshGeometry was made from another mesh");

  // 1. Cut.
  throw_if_cancelled(opt.cancel);
  auto t0 = Clock::now();
  CutOverlay overlay = embed_contours(mesh, contours, opt.cut);
  rep.ms_cut = ms_since(t0);
  rep.contours = static_cast<int>(contours.size());
  rep.contour_points = overlay.stats.contour_points;
  rep.faces_cut = overlay.stats.faces_cut;
  rep.fast_path_faces = overlay.stats.fast_path_faces;
  rep.cdt_faces = overlay.stats.cdt_faces;
  rep.crossing_points = overlay.stats.crossing_points;

  // 2. Label.
  throw_if_cancelled(opt.cancel);
  t0 = Clock::now();
  TextRegion region = label_winding(mesh, overlay, contours, opt.label);
  rep.ms_label = ms_since(t0);
  rep.winding_consistent = region.winding_consistent;
  rep.text_faces = region.text_triangle_count;
  rep.enclosed_base_faces = region.enclosed_base_faces;
  rep.v_pair = static_cast<int>(region.boundary_vertices.size());
  for (const auto& w : region.warnings)
    if (w.rfind("cutting: the outlines do not bound", 0) != 0) rep.warnings.push_back(w);
  if (!region.winding_consistent) {
    std::set<int> glyphs;
    for (int c : region.inconsistent_contours) glyphs.insert(contours[c]->glyph);
    rep.inconsistent_glyphs.assign(glyphs.begin(), glyphs.end());
    std::string names;
    for (int g : glyphs) names += (names.empty() ? "" : ", ") + glyph_name(text, g);
    rep.warnings.push_back("the outlines of " + (names.empty() ? std::string("the text") : names) +
                           " do not bound a consistent region (open, or around a handle of the "
                           "mesh); which side is text was not guessed");
  }
  auto glyph_of_triangle = [&](int i) {
    int c = region.contour_of_triangle[i];
    return c >= 0 ? contours[c]->glyph : -1;
  };

  // 3. Offset and stitch.
  throw_if_cancelled(opt.cancel);
  t0 = Clock::now();
  const int R = static_cast<int>(region.triangles.size());
  const int nb = static_cast<int>(mesh.n_vertices());
  TextPatch patch;
  patch.base_vertex_count = nb;
  patch.text_only = opt.text_only;
  auto pos = [&](int v) { return region.vertices[v].position; };

  // Corners of T_F triangles joined across interior T_F edges: each class is one fan of
  // faces around a vertex, and gets its own offset copy (so letters touching at a single
  // vertex stay manifold).
  std::unordered_map<uint64_t, int> tri_of_edge;
  for (int i = 0; i < R; ++i)
    for (int k = 0; k < 3; ++k) tri_of_edge[key(region.triangles[i][k], region.triangles[i][(k + 1) % 3])] = i;
  UnionFind fans(3 * R), pieces(R);
  for (int i = 0; i < R; ++i) {
    if (!region.inside[i]) continue;
    for (int k = 0; k < 3; ++k) {
      int u = region.triangles[i][k], v = region.triangles[i][(k + 1) % 3];
      auto it = tri_of_edge.find(key(v, u));
      if (it == tri_of_edge.end() || !region.inside[it->second]) continue;
      int j = it->second;
      auto corner = [&](int tri, int vert) {
        const auto& t = region.triangles[tri];
        return 3 * tri + (t[0] == vert ? 0 : t[1] == vert ? 1 : 2);
      };
      fans.unite(corner(i, u), corner(j, u));
      fans.unite(corner(i, v), corner(j, v));
      pieces.unite(i, j);
    }
  }
  // Offset directions.
  std::vector<Vec3> vertex_normal(region.vertices.size());
  for (size_t v = 0; v < region.vertices.size(); ++v)
    vertex_normal[v] = surface_normal(mesh, geom, region.vertices[v]);
  std::unordered_map<int, Vec3> piece_normal;
  if (opt.normals == OffsetNormals::GlyphAverage) {
    for (int i = 0; i < R; ++i) {
      if (!region.inside[i]) continue;
      const auto& t = region.triangles[i];
      piece_normal[pieces.find(i)] += glm::cross(pos(t[1]) - pos(t[0]), pos(t[2]) - pos(t[0]));
    }
    for (auto& [p, n] : piece_normal) n = glm::length(n) > 0 ? glm::normalize(n) : Vec3(0, 0, 1);
  }
  auto new_vertex = [&](const Vec3& p, const Vec3& n) {
    patch.vertices.push_back(p);
    patch.vertex_normals.push_back(n);
    return nb + static_cast<int>(patch.vertices.size()) - 1;
  };
  // Region vertex -> patch vertex at its place on the surface (base vertices keep their index).
  std::vector<int> at_surface(region.vertices.size(), -1);
  auto surface_index = [&](int v) {
    if (at_surface[v] < 0) {
      const CutVertex& cv = region.vertices[v];
      at_surface[v] = (!opt.text_only && cv.kind == CutVertexKind::Vertex)
                          ? cv.base_vertex
                          : new_vertex(cv.position, vertex_normal[v]);
    }
    return at_surface[v];
  };
  // Fan class -> patch vertices: on the surface (text-only) and offset. Shading normals: an
  // offset copy keeps its source's normal, since moving along the normals (or translating,
  // GlyphAverage) gives a surface with the same normals at corresponding points; on a
  // text-only solid the side facing into the base (the bottom) takes the negated one.
  const double top_sign = opt.text_only && d < 0 ? -1.0 : 1.0;
  const double low_sign = opt.text_only && d > 0 ? -1.0 : 1.0;
  std::unordered_map<int, int> fan_surface, fan_offset;
  auto corner_of = [&](int tri, int k) { return fans.find(3 * tri + k); };
  auto offset_index = [&](int tri, int k) {
    int c = corner_of(tri, k);
    auto it = fan_offset.find(c);
    if (it != fan_offset.end()) return it->second;
    int v = region.triangles[tri][k];
    Vec3 n = opt.normals == OffsetNormals::GlyphAverage ? piece_normal[pieces.find(tri)] : vertex_normal[v];
    return fan_offset[c] = new_vertex(pos(v) + d * n, top_sign * vertex_normal[v]);
  };
  auto surface_fan_index = [&](int tri, int k) {
    if (!opt.text_only) return surface_index(region.triangles[tri][k]);
    int c = corner_of(tri, k);
    auto it = fan_surface.find(c);
    if (it != fan_surface.end()) return it->second;
    int v = region.triangles[tri][k];
    return fan_surface[c] = new_vertex(pos(v), low_sign * vertex_normal[v]);
  };
  auto slot = [&](int tri, int v) {
    const auto& t = region.triangles[tri];
    return t[0] == v ? 0 : t[1] == v ? 1 : 2;
  };
  auto add_face = [&](int a, int b, int c, PatchFaceKind kind) {
    patch.faces.push_back({a, b, c});
    patch.face_is_text.push_back(kind != PatchFaceKind::Surface);
    patch.face_kind.push_back(kind);
  };
  for (int i = 0; i < R; ++i) {
    const auto& t = region.triangles[i];
    if (!region.inside[i]) {
      if (!opt.text_only)
        add_face(surface_index(t[0]), surface_index(t[1]), surface_index(t[2]), PatchFaceKind::Surface);
      continue;
    }
    rep.text_area += 0.5 * glm::length(glm::cross(pos(t[1]) - pos(t[0]), pos(t[2]) - pos(t[0])));
    if (d == 0) {
      add_face(surface_index(t[0]), surface_index(t[1]), surface_index(t[2]), PatchFaceKind::Top);
      continue;
    }
    std::array<int, 3> top{offset_index(i, 0), offset_index(i, 1), offset_index(i, 2)};
    if (!opt.text_only) {
      add_face(top[0], top[1], top[2], PatchFaceKind::Top);
      continue;
    }
    std::array<int, 3> low{surface_fan_index(i, 0), surface_fan_index(i, 1), surface_fan_index(i, 2)};
    // The solid spans the surface and its offset; the outer side keeps the base orientation.
    const auto& up = d > 0 ? top : low;
    const auto& down = d > 0 ? low : top;
    add_face(up[0], up[1], up[2], PatchFaceKind::Top);
    add_face(down[0], down[2], down[1], PatchFaceKind::Bottom);
  }
  if (d != 0) {
    for (size_t e = 0; e < region.boundary_edges.size(); ++e) {
      if (!opt.text_only && !region.boundary_has_outer[e]) continue;  // mesh border: stays open
      int tri = region.boundary_triangle[e];
      int u = region.boundary_edges[e][0], v = region.boundary_edges[e][1];
      int ku = slot(tri, u), kv = slot(tri, v);
      // a -> b runs along the boundary on the side that keeps the base orientation.
      int a = surface_fan_index(tri, ku), b = surface_fan_index(tri, kv);
      int a2 = offset_index(tri, ku), b2 = offset_index(tri, kv);
      if (opt.text_only && d < 0) std::swap(a, a2), std::swap(b, b2);
      add_face(a, b, b2, PatchFaceKind::Wall);
      add_face(a, b2, a2, PatchFaceKind::Wall);
      rep.wall_faces += 2;
    }
  }
  if (!opt.text_only) patch.replaced_faces = region.replaced_faces;
  rep.ms_offset = ms_since(t0);

  // 4. Checks.
  throw_if_cancelled(opt.cancel);
  t0 = Clock::now();
  if (d != 0) {
    std::map<int, int> folded_by_glyph;
    for (int i = 0; i < R; ++i) {
      if (!region.inside[i]) continue;
      const auto& t = region.triangles[i];
      Vec3 n0 = glm::cross(pos(t[1]) - pos(t[0]), pos(t[2]) - pos(t[0]));
      auto q = [&](int k) { return patch.vertices[offset_index(i, k) - nb]; };
      Vec3 n1 = glm::cross(q(1) - q(0), q(2) - q(0));
      if (glm::dot(n0, n1) <= 0) ++folded_by_glyph[glyph_of_triangle(i)], ++rep.folded_faces;
    }
    for (const auto& [g, count] : folded_by_glyph)
      rep.warnings.push_back("offset " + std::to_string(d) + " exceeds the " +
                             std::string(d > 0 ? "concave" : "convex") +
                             " radius of the surface under " + glyph_name(text, g) + ": " +
                             std::to_string(count) + " text faces turn over");
  }
  if (d < 0 && opt.query) {
    rep.thickness_checked = true;
    std::map<int, double> thinnest;
    for (int i = 0; i < R; ++i) {
      if (!region.inside[i]) continue;
      for (int k = 0; k < 3; ++k) {
        int v = region.triangles[i][k];
        Vec3 n = vertex_normal[v];
        double eps = 1e-7 * diag;
        auto hit = opt.query->pick(pos(v) - eps * n, -n, std::abs(d));
        if (!hit) continue;
        int g = glyph_of_triangle(i);
        auto it = thinnest.find(g);
        if (it == thinnest.end() || hit->distance < it->second) thinnest[g] = hit->distance + eps;
      }
    }
    for (const auto& [g, thick] : thinnest)
      rep.warnings.push_back("engraving " + std::to_string(-d) + " deep under " + glyph_name(text, g) +
                             " goes through the part, which is only " + std::to_string(thick) +
                             " thick there");
  }
  PatchTopology topo = check_patch_topology(mesh, patch);
  rep.seamless = topo.seamless;
  rep.manifold = topo.manifold;
  rep.volume_change = patch_volume_change(mesh, patch);
  rep.ms_checks = ms_since(t0);
  if (opt.check_self_intersections) {
    throw_if_cancelled(opt.cancel);
    t0 = Clock::now();
    rep.self_intersections = count_patch_self_intersections(mesh, patch, opt.query);
    if (rep.self_intersections > 0)
      rep.warnings.push_back("the built text intersects itself or the mesh (" +
                             std::to_string(rep.self_intersections) +
                             " triangle pairs): the offset is larger than the local feature size");
    rep.ms_self_intersection = ms_since(t0);
  }
  rep.patch_vertices = static_cast<int>(patch.vertices.size());
  rep.patch_faces = static_cast<int>(patch.faces.size());
  rep.replaced_faces = static_cast<int>(patch.replaced_faces.size());
  rep.output_faces = opt.text_only ? rep.patch_faces
                                   : static_cast<int>(mesh.n_faces()) - rep.replaced_faces + rep.patch_faces;
  return patch;
}

}  // namespace geotext
