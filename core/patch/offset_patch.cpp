// The offset of a cut text region (see the header).
#include "core/patch/offset_patch.h"

#include <algorithm>
#include <cmath>

#include "core/base/edge_table.h"
#include "core/base/errors.h"
#include "core/base/union_find.h"
#include "core/patch/offset_directions.h"

namespace geotext::offset_patch {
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

}  // namespace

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

}  // namespace geotext::offset_patch
