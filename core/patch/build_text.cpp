// Emboss / engrave / imprint / text-only patches (see the header).
#include "core/patch/build_text.h"

#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <unordered_map>

#include "core/base/edge_table.h"
#include "core/base/errors.h"
#include "core/base/format_number.h"
#include "core/base/timing.h"
#include "core/base/union_find.h"
#include "core/geodesic/surface_query.h"
#include "core/patch/check_patch.h"
#include "core/patch/describe_intersections.h"
#include "core/patch/offset_directions.h"

namespace geotext {
namespace {

// True when triangle (q0, q1, q2), a copy of (p0, p1, p2), faces the other way (or collapsed).
bool turned_over(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& q0, const Vec3& q1,
                 const Vec3& q2) {
  return glm::dot(glm::cross(p1 - p0, p2 - p0), glm::cross(q1 - q0, q2 - q0)) <= 0;
}

// A region vertex's value interpolated from per-base-vertex values (`at(v)`), normalised.
template <class At>
Vec3 interpolate_normal(const Mesh& mesh, const MeshGeometry& geom, const CutVertex& v, At at) {
  Vec3 n(0.0);
  if (v.kind == CutVertexKind::Vertex) {
    n = at(v.base_vertex);
  } else if (v.kind == CutVertexKind::Edge) {
    auto h = mesh.halfedge_handle(OpenMesh::EdgeHandle(v.edge), 0);
    n = (1 - v.t) * at(mesh.from_vertex_handle(h).idx()) + v.t * at(mesh.to_vertex_handle(h).idx());
  } else {
    const auto& c = geom.corners[v.face];
    n = v.bary.x * at(c[0]) + v.bary.y * at(c[1]) + v.bary.z * at(c[2]);
  }
  double len = glm::length(n);
  return len > 0 ? n / len : Vec3(0, 0, 1);
}

// A base face holding region vertex `v`.
int base_face_of(const Mesh& mesh, const MeshGeometry& geom, const CutVertex& v) {
  if (v.kind == CutVertexKind::Face) return v.face;
  if (v.kind == CutVertexKind::Vertex) {
    std::vector<int> around;
    vertex_faces(geom, v.base_vertex, around);
    GEOTEXT_ASSERT(!around.empty(), "build_text: a region vertex on a base vertex without faces");
    return around.front();
  }
  const auto h = mesh.halfedge_handle(OpenMesh::EdgeHandle(v.edge), 0);
  const auto f = mesh.face_handle(h);
  return f.is_valid() ? f.idx() : mesh.face_handle(mesh.opposite_halfedge_handle(h)).idx();
}

// What every offset of the same cut shares: the fans and pieces of T_F, each triangle's
// glyph and the base surface's normal at each region vertex.
struct Prepared {
  const TextRegion* region = nullptr;
  std::vector<int> fan;           // per corner 3 tri + k of a T_F triangle: its fan class
  std::vector<int> piece;         // per triangle: its connected piece of T_F
  std::vector<int> glyph;         // per triangle: glyph of a T_F triangle, else -1
  std::vector<Vec3> surface;      // per region vertex: unit base surface normal
  // Per fan class at a pinch (a vertex where T_F touches itself, so that its fans get
  // separate copies): a small step from the vertex into that fan. Coincident copies would
  // touch, which is an intersection of the solid; stepped apart, each fan's walls meet the
  // others only at the shared surface vertex.
  std::unordered_map<int, Vec3> pinch_step;
};

Prepared prepare(const Mesh& mesh, const MeshGeometry& geom, const TextRegion& region,
                 const std::vector<const MappedContour*>& contours) {
  Prepared p;
  p.region = &region;
  const int R = static_cast<int>(region.triangles.size());
  // Corners of T_F triangles joined across interior T_F edges: each class is one fan of
  // faces around a vertex, and gets its own offset copy (so letters touching at a single
  // vertex stay manifold).
  const EdgeTable tri_of_edge = EdgeTable::of_triangles(static_cast<int>(region.vertices.size()), region.triangles);
  UnionFind fans(3 * R), pieces(R);
  auto corner = [&](int tri, int vert) {
    const auto& t = region.triangles[tri];
    return 3 * tri + (t[0] == vert ? 0 : t[1] == vert ? 1 : 2);
  };
  for (int i = 0; i < R; ++i) {
    if (!region.inside[i]) continue;
    for (int k = 0; k < 3; ++k) {
      int u = region.triangles[i][k], v = region.triangles[i][(k + 1) % 3];
      const int j = tri_of_edge.find(v, u);
      if (j < 0 || !region.inside[j]) continue;
      fans.unite(corner(i, u), corner(j, u));
      fans.unite(corner(i, v), corner(j, v));
      pieces.unite(i, j);
    }
  }
  p.fan.resize(3 * R);
  for (int c = 0; c < 3 * R; ++c) p.fan[c] = fans.find(c);
  p.piece.resize(R);
  p.glyph.assign(R, -1);
  for (int i = 0; i < R; ++i) {
    p.piece[i] = pieces.find(i);
    const int c = region.contour_of_triangle[i];
    if (region.inside[i] && c >= 0) p.glyph[i] = contours[c]->glyph;
  }
  // Pinches: region vertices whose T_F corners fall in more than one fan.
  std::vector<int> first_fan(region.vertices.size(), -1);  // region vertex -> a fan class at it
  std::vector<uint8_t> pinched(region.vertices.size(), 0);  // ... and whether it has another
  for (int i = 0; i < R; ++i) {
    if (!region.inside[i]) continue;
    for (int k = 0; k < 3; ++k) {
      const int v = region.triangles[i][k], c = p.fan[3 * i + k];
      if (first_fan[v] < 0) first_fan[v] = c;
      else if (first_fan[v] != c) pinched[v] = 1;
    }
  }
  std::unordered_map<int, std::pair<Vec3, int>> fan_centroid;  // fan class -> (sum, count)
  for (int i = 0; i < R; ++i) {
    if (!region.inside[i]) continue;
    for (int k = 0; k < 3; ++k) {
      if (!pinched[region.triangles[i][k]]) continue;
      const auto& t = region.triangles[i];
      auto& [sum, count] = fan_centroid[p.fan[3 * i + k]];
      sum += (region.vertices[t[0]].position + region.vertices[t[1]].position +
              region.vertices[t[2]].position) / 3.0;
      ++count;
    }
  }
  for (int i = 0; i < R; ++i) {
    if (!region.inside[i]) continue;
    for (int k = 0; k < 3; ++k) {
      const int c = p.fan[3 * i + k];
      auto it = fan_centroid.find(c);
      if (it == fan_centroid.end() || p.pinch_step.count(c)) continue;
      const Vec3 centre = it->second.first / static_cast<double>(it->second.second);
      p.pinch_step[c] = 0.02 * (centre - region.vertices[region.triangles[i][k]].position);
    }
  }
  p.surface.resize(region.vertices.size());
  for (size_t v = 0; v < region.vertices.size(); ++v)
    p.surface[v] = interpolate_normal(mesh, geom, region.vertices[v],
                                      [&](int b) { return geom.vertex_normals[b]; });
  return p;
}

// One way of choosing offset directions (OffsetNormals, with Smooth's fallbacks).
struct Field {
  OffsetNormals mode = OffsetNormals::Vertex;
  double radius_factor = 0;  // Smooth: times |d|
  const char* name = "vertex";
};

// Offset direction per region vertex (Vertex, Smooth) or per piece of T_F (GlyphAverage).
struct Directions {
  std::vector<Vec3> at_vertex;
  std::unordered_map<int, Vec3> at_piece;
  bool per_piece = false;
};

// Slivers of the cut (faces a tiny fraction of an edge high) turn over under any direction
// field that is not constant across them, however smooth. Where an offset face of T_F would
// turn over, its corners take their mean direction (the face is then translated, which
// keeps its orientation), for a few rounds, since a change reaches the neighbours.
void relax_folds(const Prepared& p, Directions& dir, double d) {
  const TextRegion& region = *p.region;
  auto pos = [&](int v) { return region.vertices[v].position; };
  for (int round = 0; round < 8; ++round) {
    bool changed = false;
    for (size_t i = 0; i < region.triangles.size(); ++i) {
      if (!region.inside[i]) continue;
      const auto& t = region.triangles[i];
      auto q = [&](int k) { return pos(t[k]) + d * dir.at_vertex[t[k]]; };
      if (!turned_over(pos(t[0]), pos(t[1]), pos(t[2]), q(0), q(1), q(2))) continue;
      const Vec3 sum = dir.at_vertex[t[0]] + dir.at_vertex[t[1]] + dir.at_vertex[t[2]];
      if (!(glm::length(sum) > 0)) continue;
      const Vec3 mean = glm::normalize(sum);
      if (dir.at_vertex[t[0]] == mean && dir.at_vertex[t[1]] == mean && dir.at_vertex[t[2]] == mean)
        continue;  // already translated: a fold no direction change can undo here
      for (int v : t) dir.at_vertex[v] = mean;
      changed = true;
    }
    if (!changed) break;
  }
}

Directions make_directions(const Mesh& mesh, const MeshGeometry& geom, const Prepared& p,
                           const Field& field, double d) {
  const TextRegion& region = *p.region;
  Directions dir;
  if (field.mode == OffsetNormals::GlyphAverage) {
    dir.per_piece = true;
    auto pos = [&](int v) { return region.vertices[v].position; };
    for (size_t i = 0; i < region.triangles.size(); ++i) {
      if (!region.inside[i]) continue;
      const auto& t = region.triangles[i];
      dir.at_piece[p.piece[i]] += glm::cross(pos(t[1]) - pos(t[0]), pos(t[2]) - pos(t[0]));
    }
    for (auto& [piece, n] : dir.at_piece) n = glm::length(n) > 0 ? glm::normalize(n) : Vec3(0, 0, 1);
    return dir;
  }
  if (field.mode == OffsetNormals::Vertex || d == 0) {
    dir.at_vertex = p.surface;
    return dir;
  }
  SmoothNormalsOptions so;
  so.radius = field.radius_factor * std::abs(d);
  const SmoothedNormals smooth = smooth_face_normals(geom, region.replaced_faces, so);
  // Read through a kernel a few edges wide, enough to span the faces around a point, but no
  // wider than the diffusion's own deviation (radius / 2), so that on a CAD part a small
  // offset's field does not reach across a crease it never diffused over.
  const double kernel = std::min(3.0 * geom.mean_edge_length, 0.5 * so.radius);
  // Read only where an offset uses it, at the corners of T_F triangles; the rest of the
  // region keeps the surface normal.
  std::vector<uint8_t> used(region.vertices.size(), 0);
  for (size_t i = 0; i < region.triangles.size(); ++i)
    if (region.inside[i])
      for (int v : region.triangles[i]) used[v] = 1;
  std::vector<int> read, faces;
  std::vector<Vec3> points;
  for (size_t v = 0; v < region.vertices.size(); ++v) {
    if (!used[v]) continue;
    read.push_back(static_cast<int>(v));
    faces.push_back(base_face_of(mesh, geom, region.vertices[v]));
    points.push_back(region.vertices[v].position);
  }
  const std::vector<Vec3> smoothed = smoothed_normals_at(geom, smooth, faces, points, kernel);
  dir.at_vertex = p.surface;
  for (size_t i = 0; i < read.size(); ++i) dir.at_vertex[read[i]] = smoothed[i];
  // A radius larger than the part (a thin plate, a small box) averages normals from all its
  // sides and can point anywhere: an offset more than 60 degrees off the surface normal is
  // no emboss or engraving, so there the surface normal is kept.
  for (size_t v = 0; v < dir.at_vertex.size(); ++v)
    if (glm::dot(dir.at_vertex[v], p.surface[v]) < 0.5) dir.at_vertex[v] = p.surface[v];
  relax_folds(p, dir, d);
  return dir;
}

struct Built {
  TextPatch patch;
  std::vector<int> face_piece;  // per patch face: its piece of T_F (walls: the piece they bound), -1 surface
  int folded_faces = 0;
  std::map<int, int> folded_by_glyph;
  int wall_faces = 0;
  double text_area = 0;
  std::vector<int> source;  // per patch vertex (patch.vertices): its region vertex
};

// Per piece of T_F (indexed by its representative triangle, Prepared::piece) the directions
// it is offset along.
using PieceDirections = std::vector<const Directions*>;

PieceDirections every_piece(const Prepared& p, const Directions& dir) {
  return PieceDirections(p.piece.size(), &dir);
}

// The patch for offset d along the pieces' directions: the surface around the text, the
// offset copy of T_F (and for text-only the copy at the surface) and the side walls.
Built make_patch(const Mesh& mesh, const Prepared& p, const PieceDirections& dirs, double d,
                 bool text_only) {
  const TextRegion& region = *p.region;
  const int R = static_cast<int>(region.triangles.size());
  const int nb = static_cast<int>(mesh.n_vertices());
  Built out;
  TextPatch& patch = out.patch;
  patch.base_vertex_count = nb;
  patch.text_only = text_only;
  auto pos = [&](int v) { return region.vertices[v].position; };
  auto new_vertex = [&](const Vec3& q, const Vec3& n, int v) {
    out.source.push_back(v);
    patch.vertices.push_back(q);
    patch.vertex_normals.push_back(n);
    return nb + static_cast<int>(patch.vertices.size()) - 1;
  };
  // Region vertex -> patch vertex at its place on the surface (base vertices keep their index).
  std::vector<int> at_surface(region.vertices.size(), -1);
  auto surface_index = [&](int v) {
    if (at_surface[v] < 0) {
      const CutVertex& cv = region.vertices[v];
      at_surface[v] = (!text_only && cv.kind == CutVertexKind::Vertex) ? cv.base_vertex
                                                                       : new_vertex(cv.position, p.surface[v], v);
    }
    return at_surface[v];
  };
  // Fan class -> patch vertices: on the surface (text-only) and offset. Shading normals: an
  // offset copy keeps its source's normal (the top is the surface moved along a slowly
  // varying field, or translated, so its normals at corresponding points are nearly the
  // same); on a text-only solid the side facing into the base (the bottom) takes the negated one.
  const double top_sign = text_only && d < 0 ? -1.0 : 1.0;
  const double low_sign = text_only && d > 0 ? -1.0 : 1.0;
  std::vector<int> fan_surface(3 * R, -1), fan_offset(3 * R, -1);  // per fan class
  auto pinch = [&](int fan) {
    auto it = p.pinch_step.find(fan);
    return it == p.pinch_step.end() ? Vec3(0.0) : it->second;
  };
  auto offset_index = [&](int tri, int k) {
    const int c = p.fan[3 * tri + k];
    if (fan_offset[c] >= 0) return fan_offset[c];
    const int v = region.triangles[tri][k];
    const Directions& dir = *dirs[p.piece[tri]];
    const Vec3 n = dir.per_piece ? dir.at_piece.at(p.piece[tri]) : dir.at_vertex[v];
    return fan_offset[c] = new_vertex(pos(v) + pinch(c) + d * n, top_sign * p.surface[v], v);
  };
  auto surface_fan_index = [&](int tri, int k) {
    if (!text_only) return surface_index(region.triangles[tri][k]);
    const int c = p.fan[3 * tri + k];
    if (fan_surface[c] >= 0) return fan_surface[c];
    const int v = region.triangles[tri][k];
    return fan_surface[c] = new_vertex(pos(v) + pinch(c), low_sign * p.surface[v], v);
  };
  auto slot = [&](int tri, int v) {
    const auto& t = region.triangles[tri];
    return t[0] == v ? 0 : t[1] == v ? 1 : 2;
  };
  auto add_face = [&](int a, int b, int c, PatchFaceKind kind, int glyph, int piece) {
    out.face_piece.push_back(piece);
    patch.faces.push_back({a, b, c});
    patch.face_is_text.push_back(kind != PatchFaceKind::Surface);
    patch.face_kind.push_back(kind);
    patch.face_glyph.push_back(glyph);
  };
  for (int i = 0; i < R; ++i) {
    const auto& t = region.triangles[i];
    if (!region.inside[i]) {
      if (!text_only)
        add_face(surface_index(t[0]), surface_index(t[1]), surface_index(t[2]), PatchFaceKind::Surface, -1, -1);
      continue;
    }
    out.text_area += 0.5 * glm::length(glm::cross(pos(t[1]) - pos(t[0]), pos(t[2]) - pos(t[0])));
    if (d == 0) {
      add_face(surface_index(t[0]), surface_index(t[1]), surface_index(t[2]), PatchFaceKind::Top, p.glyph[i], p.piece[i]);
      continue;
    }
    std::array<int, 3> top{offset_index(i, 0), offset_index(i, 1), offset_index(i, 2)};
    // A face whose offset copy turned over relative to its source: |d| beyond the radius of
    // curvature of the direction field there.
    auto q = [&](int k) { return patch.vertices[top[k] - nb]; };
    if (turned_over(pos(t[0]), pos(t[1]), pos(t[2]), q(0), q(1), q(2)))
      ++out.folded_by_glyph[p.glyph[i]], ++out.folded_faces;
    if (!text_only) {
      add_face(top[0], top[1], top[2], PatchFaceKind::Top, p.glyph[i], p.piece[i]);
      continue;
    }
    std::array<int, 3> low{surface_fan_index(i, 0), surface_fan_index(i, 1), surface_fan_index(i, 2)};
    // The solid spans the surface and its offset; the outer side keeps the base orientation.
    const auto& up = d > 0 ? top : low;
    const auto& down = d > 0 ? low : top;
    add_face(up[0], up[1], up[2], PatchFaceKind::Top, p.glyph[i], p.piece[i]);
    add_face(down[0], down[2], down[1], PatchFaceKind::Bottom, p.glyph[i], p.piece[i]);
  }
  if (d != 0) {
    for (size_t e = 0; e < region.boundary_edges.size(); ++e) {
      if (!text_only && !region.boundary_has_outer[e]) continue;  // mesh border: stays open
      int tri = region.boundary_triangle[e];
      int u = region.boundary_edges[e][0], v = region.boundary_edges[e][1];
      int ku = slot(tri, u), kv = slot(tri, v);
      // a -> b runs along the boundary on the side that keeps the base orientation.
      int a = surface_fan_index(tri, ku), b = surface_fan_index(tri, kv);
      int a2 = offset_index(tri, ku), b2 = offset_index(tri, kv);
      if (text_only && d < 0) {
        // Facing the other way (the solid lies above its offset side), but split along the
        // same diagonal a-b2 as an engraving's wall: where the directions at a and b are not
        // parallel the quad is not planar, and the inlay then still fills the engraving.
        add_face(a, b2, b, PatchFaceKind::Wall, p.glyph[tri], p.piece[tri]);
        add_face(a, a2, b2, PatchFaceKind::Wall, p.glyph[tri], p.piece[tri]);
      } else {
        add_face(a, b, b2, PatchFaceKind::Wall, p.glyph[tri], p.piece[tri]);
        add_face(a, b2, a2, PatchFaceKind::Wall, p.glyph[tri], p.piece[tri]);
      }
      out.wall_faces += 2;
    }
  }
  if (!text_only) patch.replaced_faces = region.replaced_faces;
  return out;
}

std::vector<Field> fields_for(OffsetNormals mode, double smooth_radius, double d) {
  if (d == 0) return {{OffsetNormals::Vertex, 0, "vertex"}};
  switch (mode) {
    case OffsetNormals::Vertex: return {{OffsetNormals::Vertex, 0, "vertex"}};
    case OffsetNormals::GlyphAverage: return {{OffsetNormals::GlyphAverage, 0, "average"}};
    case OffsetNormals::Smooth: break;
  }
  return {{OffsetNormals::Smooth, smooth_radius, "smooth"},
          {OffsetNormals::Smooth, 3 * smooth_radius, "smooth (wide)"},
          {OffsetNormals::GlyphAverage, 0, "average"}};
}

// A built candidate and its exact check.
struct Tried {
  Built built;
  std::vector<PatchIntersection> pairs;
  std::optional<PatchTopology> topology;  // of built.patch, when found beside the check
  std::string field;  // the field's name, or "per piece (...)" for a composition
  PieceDirections dirs;  // what it was built along (pointers into build_best's `store`)
};

// The exact check of a candidate and, beside it, the topology check the kept candidate needs
// (mostly the first one tried): a core that runs out of glyph groups takes the topology
// while the check goes on, instead of after it.
void check_candidate(const Mesh& mesh, Tried& t, const BuildOptions& opt, bool with_topology) {
  if (!with_topology) {
    t.pairs = find_patch_intersections(mesh, t.built.patch, opt.query, opt.cut_checks);
    return;
  }
  // oneTBB runs the last function on the calling thread and leaves the others to be taken.
  tbb::parallel_invoke([&] { t.topology = check_patch_topology(mesh, t.built.patch); },
                       [&] {
                         t.pairs = find_patch_intersections(mesh, t.built.patch, opt.query, opt.cut_checks);
                       });
}

// Intersecting pairs touching each piece of T_F (a pair between two pieces counts for both).
std::map<int, int> pairs_by_piece(const Tried& t) {
  std::map<int, int> out;
  for (const PatchIntersection& x : t.pairs) {
    const int a = t.built.face_piece[x.patch_face];
    const int b = x.other_is_base ? -1 : t.built.face_piece[x.other];
    if (a >= 0) ++out[a];
    if (b >= 0 && b != a) ++out[b];
  }
  return out;
}

// Per region vertex, the direction a composition offsets it along (the first piece's at a
// pinch; vertices outside T_F keep the surface normal).
std::vector<Vec3> vertex_directions(const Prepared& p, const PieceDirections& dirs) {
  const TextRegion& region = *p.region;
  std::vector<Vec3> out = p.surface;
  std::vector<uint8_t> done(out.size(), 0);
  for (size_t i = 0; i < region.triangles.size(); ++i) {
    if (!region.inside[i]) continue;
    const Directions& dir = *dirs[p.piece[i]];
    for (int v : region.triangles[i]) {
      if (done[v]) continue;
      done[v] = 1;
      out[v] = dir.per_piece ? dir.at_piece.at(p.piece[i]) : dir.at_vertex[v];
    }
  }
  return out;
}

// Region vertices of the faces in `t`'s intersecting pairs, added to `hot`.
void mark_intersecting(const Tried& t, int nb, std::vector<uint8_t>& hot) {
  auto mark = [&](int face) {
    for (int pv : t.built.patch.faces[face]) {
      if (pv < nb) continue;
      const int v = t.built.source[pv - nb];
      if (v >= 0) hot[v] = 1;
    }
  };
  for (const PatchIntersection& x : t.pairs) {
    mark(x.patch_face);
    if (!x.other_is_base) mark(x.other);
  }
}

// Per region vertex, its neighbours along the edges of T_F triangles.
std::vector<std::vector<int>> text_rings(const TextRegion& region) {
  std::vector<std::vector<int>> ring(region.vertices.size());
  for (size_t i = 0; i < region.triangles.size(); ++i) {
    if (!region.inside[i]) continue;
    for (int k = 0; k < 3; ++k) {
      const int u = region.triangles[i][k], v = region.triangles[i][(k + 1) % 3];
      if (std::find(ring[u].begin(), ring[u].end(), v) == ring[u].end()) ring[u].push_back(v);
      if (std::find(ring[v].begin(), ring[v].end(), u) == ring[v].end()) ring[v].push_back(u);
    }
  }
  return ring;
}

// `base` with every connected cluster of `hot` vertices (along `ring`) offset along the
// cluster's mean direction: there the text is translated, which keeps its shape.
Directions translate_clusters(const Prepared& p, const std::vector<std::vector<int>>& ring,
                              const std::vector<Vec3>& base, const std::vector<uint8_t>& hot,
                              double d) {
  Directions out;
  out.at_vertex = base;
  std::vector<uint8_t> seen(base.size(), 0);
  std::vector<int> cluster;
  for (size_t s = 0; s < base.size(); ++s) {
    if (!hot[s] || seen[s]) continue;
    cluster.assign(1, static_cast<int>(s));
    seen[s] = 1;
    Vec3 sum(0.0);
    for (size_t i = 0; i < cluster.size(); ++i) {
      const int v = cluster[i];
      sum += base[v];
      for (int w : ring[v])
        if (hot[w] && !seen[w]) seen[w] = 1, cluster.push_back(w);
    }
    if (!(glm::length(sum) > 0)) continue;
    const Vec3 mean = glm::normalize(sum);
    for (int v : cluster) out.at_vertex[v] = mean;
  }
  relax_folds(p, out, d);
  return out;
}

// True when candidate a is better than b: valid before invalid, unfolded before folded,
// fewer intersecting pairs before more.
bool better(const Tried& a, const Tried& b) {
  if (a.pairs.empty() != b.pairs.empty()) return a.pairs.empty();
  if (a.pairs.empty()) return a.built.folded_faces == 0 && b.built.folded_faces > 0;
  return a.pairs.size() < b.pairs.size();
}

// Where `best` still intersects, the text is translated: each connected cluster of region
// vertices of intersecting faces moves along the cluster's mean direction (a narrow wedge of
// an outline, whose two walls stand closer than the field's variation over its depth, keeps
// its shape), the rest as before. Rounds add the vertices of what still intersects, so a
// cluster grows until its translation holds; the best candidate is returned.
Tried translate_in_places(const Mesh& mesh, const Prepared& p, Tried best, double d,
                          const BuildOptions& opt, std::deque<Directions>& store) {
  constexpr int kRounds = 4;
  const int nb = static_cast<int>(mesh.n_vertices());
  if (best.pairs.empty()) return best;
  const std::vector<std::vector<int>> ring = text_rings(*p.region);
  const std::vector<Vec3> base = vertex_directions(p, best.dirs);
  std::vector<uint8_t> hot(base.size(), 0);
  mark_intersecting(best, nb, hot);
  const std::string name = best.field + ", translated in places";
  for (int round = 0; round < kRounds && !best.pairs.empty(); ++round) {
    throw_if_cancelled(opt.cancel);
    store.push_back(translate_clusters(p, ring, base, hot, d));
    Tried t;
    t.field = name;
    t.dirs = every_piece(p, store.back());
    t.built = make_patch(mesh, p, t.dirs, d, opt.text_only);
    check_candidate(mesh, t, opt, true);
    mark_intersecting(t, nb, hot);  // the next round's clusters grow by what still intersects
    if (better(t, best)) best = std::move(t);
  }
  return best;
}

// Builds the fields in order and keeps the first whose patch is free of intersections and
// folds. Failing that, each piece of the text takes the first field under which no
// intersection touches it (the pieces' offset copies and walls are separate, so fields can
// be mixed), and the composition is checked like the others; the best of these is then
// translated where it still intersects (with `translate`). Of everything built, the first
// free of intersections wins, failing that the one with the fewest intersecting pairs.
// Without the check, the first field. The directions built are kept in `store` (a deque:
// its elements stay put), which the result's `dirs` point into.
// The unchecked candidate of one field; its directions are kept in `store`.
Tried make_candidate(const Mesh& mesh, const MeshGeometry& geom, const Prepared& p, const Field& f,
                     double d, const BuildOptions& opt, std::deque<Directions>& store) {
  Tried t;
  t.field = f.name;
  store.push_back(make_directions(mesh, geom, p, f, d));
  t.dirs = every_piece(p, store.back());
  t.built = make_patch(mesh, p, t.dirs, d, opt.text_only);
  return t;
}

// `made`: the first field's candidate, made beforehand (make_candidate), its directions the
// last in `store`.
Tried build_best(const Mesh& mesh, const MeshGeometry& geom, const Prepared& p,
                 const std::vector<Field>& fields, double d, const BuildOptions& opt,
                 std::deque<Directions>& store, bool translate = true, bool with_topology = true,
                 std::optional<Tried> made = std::nullopt) {
  auto finish = [&](Tried t) {
    return translate ? translate_in_places(mesh, p, std::move(t), d, opt, store) : t;
  };
  std::optional<Tried> best;
  const size_t first = store.size() - (made ? 1 : 0);  // fields.front()'s directions
  std::vector<std::map<int, int>> dirty;  // per field: pairs per piece
  for (const Field& f : fields) {
    throw_if_cancelled(opt.cancel);
    Tried t;
    if (made) {
      t = std::move(*made);
      made.reset();
    } else {
      t = make_candidate(mesh, geom, p, f, d, opt, store);
    }
    if (!opt.check_self_intersections) return t;
    check_candidate(mesh, t, opt, with_topology);
    if (t.pairs.empty() && t.built.folded_faces == 0) return t;
    dirty.push_back(pairs_by_piece(t));
    if (!best || better(t, *best)) best = std::move(t);
  }
  if (fields.size() < 2 || best->pairs.empty()) return std::move(*best);
  // Per piece, the first field that leaves it clean; failing that, the one with the fewest
  // pairs touching it.
  throw_if_cancelled(opt.cancel);
  PieceDirections mixed(p.piece.size(), nullptr);
  std::set<int> used;
  for (size_t i = 0; i < p.piece.size(); ++i) {
    const int piece = p.piece[i];
    if (p.region->inside[i] == 0 || mixed[piece]) continue;
    size_t pick = 0;
    int fewest = std::numeric_limits<int>::max();
    for (size_t f = 0; f < fields.size(); ++f) {
      auto it = dirty[f].find(piece);
      const int n = it == dirty[f].end() ? 0 : it->second;
      if (n < fewest) fewest = n, pick = f;
      if (n == 0) break;
    }
    mixed[piece] = &store[first + pick];
    used.insert(static_cast<int>(pick));
  }
  if (used.size() < 2) return finish(std::move(*best));  // the same as one of the fields
  Tried t;
  t.field = "per piece (";
  for (int f : used) t.field += std::string(f == *used.begin() ? "" : ", ") + fields[f].name;
  t.field += ")";
  t.built = make_patch(mesh, p, mixed, d, opt.text_only);
  t.dirs = std::move(mixed);
  check_candidate(mesh, t, opt, with_topology);
  if (better(t, *best)) best = std::move(t);
  return finish(std::move(*best));
}

}  // namespace

// build_text_together's state between its halves. `prepared` and the candidates point into
// it (at `region`, into `directions`): a draft stays where draft_text made it.
struct TextDraft {
  const Mesh* mesh = nullptr;
  const MeshGeometry* geom = nullptr;
  std::vector<const MappedContour*> contours;
  BuildOptions opt;
  const MappedText* text = nullptr;
  BuildReport rep;
  TextRegion region;
  Prepared prepared;
  std::vector<Field> fields;
  std::deque<Directions> directions;
  std::optional<Tried> first;  // the first field's candidate, unchecked
  double ms_first = 0;         // making it: part of the choice, so of ms_self_intersection
};

void TextDraftDeleter::operator()(TextDraft* draft) const { delete draft; }

TextDraftPtr draft_text(const Mesh& mesh, const MeshGeometry& geom,
                        const std::vector<const MappedContour*>& contours, const BuildOptions& opt,
                        const MappedText* text) {
  TextDraftPtr draft(new TextDraft);
  draft->mesh = &mesh;
  draft->geom = &geom;
  draft->contours = contours;
  draft->opt = opt;
  draft->text = text;
  BuildReport& rep = draft->rep;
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
  LabelOptions label = opt.label;
  if (text) label.min_piece_width = std::max(label.min_piece_width, opt.min_piece_width_em * text->scale);
  draft->region = label_winding(mesh, geom, overlay, contours, label);
  const TextRegion& region = draft->region;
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
    for (int g : glyphs) names += (names.empty() ? "" : ", ") + glyph_label(text, g);
    rep.warnings.push_back("the outlines of " + (names.empty() ? std::string("the text") : names) +
                           " do not bound a consistent region (open, or around a handle of the "
                           "mesh); which side is text was not guessed");
  }

  // 3. Offset and stitch, along the first direction field whose solid is valid. The
  //    exact intersection check is part of choosing, so its time counts as the check's.
  throw_if_cancelled(opt.cancel);
  t0 = Clock::now();
  draft->prepared = prepare(mesh, geom, region, contours);
  draft->fields = fields_for(opt.normals, opt.smooth_radius, d);
  rep.ms_offset = ms_since(t0);
  throw_if_cancelled(opt.cancel);
  t0 = Clock::now();
  draft->first = make_candidate(mesh, geom, draft->prepared, draft->fields.front(), d, opt, draft->directions);
  draft->ms_first = ms_since(t0);
  return draft;
}

TextPatch finish_text(TextDraftPtr draft, BuildReport* report, TextPatch* text_part) {
  GEOTEXT_ASSERT(draft && draft->first, "finish_text: a draft is finished once");
  const Mesh& mesh = *draft->mesh;
  const MeshGeometry& geom = *draft->geom;
  const BuildOptions& opt = draft->opt;
  const MappedText* text = draft->text;
  const TextRegion& region = draft->region;
  const Prepared& prepared = draft->prepared;
  BuildReport local_report;
  BuildReport& rep = report ? *report : local_report;
  rep = std::move(draft->rep);
  const double d = opt.offset;
  const double diag = geom.bbox.diagonal();
  auto t0 = Clock::now();
  Tried chosen = build_best(mesh, geom, prepared, draft->fields, d, opt, draft->directions, true, true,
                            std::move(draft->first));
  TextPatch patch = std::move(chosen.built.patch);
  rep.offset_field = chosen.field;
  rep.text_area = chosen.built.text_area;
  rep.wall_faces = chosen.built.wall_faces;
  rep.folded_faces = chosen.built.folded_faces;
  if (opt.check_self_intersections) rep.self_intersections = static_cast<int>(chosen.pairs.size());
  if (text_part && d != 0 && !opt.text_only) {
    // The text's own solid along the very directions of the chosen patch: its offset side
    // and walls are the patch's, so it fills the embossing (or the engraving) exactly.
    Built solid = make_patch(mesh, prepared, chosen.dirs, d, true);
    if (opt.check_self_intersections)
      rep.text_part_intersections =
          static_cast<int>(find_patch_intersections(mesh, solid.patch, opt.query, opt.cut_checks).size());
    *text_part = std::move(solid.patch);
  }
  rep.ms_self_intersection = draft->ms_first + ms_since(t0);

  // 4. Checks.
  throw_if_cancelled(opt.cancel);
  t0 = Clock::now();
  for (const auto& [g, count] : chosen.built.folded_by_glyph)
    rep.warnings.push_back("offset " + format_number(d) + " exceeds the " +
                           std::string(d > 0 ? "concave" : "convex") + " radius of the surface under " +
                           glyph_label(text, g) + ": " + std::to_string(count) + " text faces turn over");
  if (d < 0 && opt.query) {
    rep.thickness_checked = true;
    std::map<int, double> thinnest;
    for (size_t i = 0; i < region.triangles.size(); ++i) {
      if (!region.inside[i]) continue;
      for (int k = 0; k < 3; ++k) {
        int v = region.triangles[i][k];
        Vec3 n = prepared.surface[v];
        double eps = 1e-7 * diag;
        auto hit = opt.query->pick(region.vertices[v].position - eps * n, -n, std::abs(d));
        if (!hit) continue;
        int g = prepared.glyph[i];
        auto it = thinnest.find(g);
        if (it == thinnest.end() || hit->distance < it->second) thinnest[g] = hit->distance + eps;
      }
    }
    for (const auto& [g, thick] : thinnest)
      rep.warnings.push_back("engraving " + format_number(-d) + " deep under " + glyph_label(text, g) +
                             " goes through the part, which is only " + format_number(thick) +
                             " thick there");
  }
  const PatchTopology topo = chosen.topology ? *chosen.topology : check_patch_topology(mesh, patch);
  rep.seamless = topo.seamless;
  rep.manifold = topo.manifold;
  rep.volume_change = patch_volume_change(mesh, patch);
  rep.ms_checks = ms_since(t0);

  if (opt.check_self_intersections) {
    rep.valid_solid = chosen.pairs.empty() && topo.seamless && topo.manifold;
    if (!chosen.pairs.empty()) {
      patch.face_intersects.assign(patch.faces.size(), 0);
      for (const PatchIntersection& x : chosen.pairs) {
        patch.face_intersects[x.patch_face] = 1;
        if (!x.other_is_base) patch.face_intersects[x.other] = 1;
      }
      rep.collisions = describe_intersections(mesh, geom, patch, chosen.pairs, text);
      if (opt.find_max_valid_offset && d != 0) {
        // Bisection on |offset|: the cut and the labels stay, only the offset is rebuilt.
        t0 = Clock::now();
        double lo = 0, hi = std::abs(d);
        const double sign = d > 0 ? 1.0 : -1.0;
        for (int step = 0; step < 10; ++step) {
          const double mid = 0.5 * (lo + hi);
          std::deque<Directions> store;
          // Without the translations: an offset valid without them is valid with them,
          // and the bisection stays ten builds of each field.
          Tried t = build_best(mesh, geom, prepared, fields_for(opt.normals, opt.smooth_radius, sign * mid),
                               sign * mid, opt, store, false, false);
          (t.pairs.empty() ? lo : hi) = mid;
        }
        rep.max_valid_offset = sign * lo;
        rep.ms_self_intersection += ms_since(t0);
      }
      rep.invalid_reason = intersection_message(rep.collisions, text, d, rep.max_valid_offset);
      rep.warnings.push_back(rep.invalid_reason);
    }
  }
  count_patch(mesh, patch, opt.text_only, rep);
  return patch;
}

TextPatch build_text_together(const Mesh& mesh, const MeshGeometry& geom,
                              const std::vector<const MappedContour*>& contours,
                              const BuildOptions& opt, BuildReport* report, const MappedText* text,
                              TextPatch* text_part) {
  if (report) *report = BuildReport{};
  return finish_text(draft_text(mesh, geom, contours, opt, text), report, text_part);
}

void count_patch(const Mesh& mesh, const TextPatch& patch, bool text_only, BuildReport& report) {
  report.patch_vertices = static_cast<int>(patch.vertices.size());
  report.patch_faces = static_cast<int>(patch.faces.size());
  report.replaced_faces = static_cast<int>(patch.replaced_faces.size());
  report.output_faces = text_only ? report.patch_faces
                                  : static_cast<int>(mesh.n_faces()) - report.replaced_faces + report.patch_faces;
}

}  // namespace geotext
