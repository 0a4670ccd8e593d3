#include "core/geodesic/mesh_geometry.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/conventions.h"
#include "core/base/errors.h"

namespace geotext {
namespace {

double cross2(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

double angle_between(Vec3 u, Vec3 v) {
  // atan2 of |u x v| and u.v stays accurate for angles near 0 and pi, unlike acos.
  return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
}

double face_tolerance(const MeshGeometry& geom, int f) {
  const auto& l = geom.edge_length[f];
  return kSnapRelativeTolerance * std::max({l[0], l[1], l[2]});
}

// The edge of `face` nearest to layout point q, and the fraction along it of q's
// projection (clamped). Edges of zero length are skipped unless all are: barycentrics of a
// degenerate face are not unique, this picks the ones that say where q is.
struct EdgeHit {
  int slot = 0;
  double s = 0.0;
};
EdgeHit nearest_edge(const MeshGeometry& geom, int face, Vec2 q) {
  const auto& l = geom.layout[face];
  EdgeHit best;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const Vec2 a = l[i], e = l[(i + 1) % 3] - a;
    const double ee = glm::dot(e, e);
    if (!(ee > 0.0)) continue;
    const double s = std::clamp(glm::dot(q - a, e) / ee, 0.0, 1.0);
    const double d = glm::length(a + s * e - q);
    if (d < best_d) {
      best_d = d;
      best = {i, s};
    }
  }
  return best;
}

}  // namespace

MeshGeometry make_mesh_geometry(const Mesh& mesh) {
  MeshGeometry g;
  g.num_vertices = static_cast<int>(mesh.n_vertices());
  g.num_faces = static_cast<int>(mesh.n_faces());
  const int nv = g.num_vertices;
  const int nf = g.num_faces;
  g.positions.resize(nv);
  for (int v = 0; v < nv; ++v) {
    g.positions[v] = point(mesh, v);
    g.bbox.extend(g.positions[v]);
  }
  g.corners.resize(nf);
  g.layout.resize(nf);
  g.frames.resize(nf);
  g.edge_length.resize(nf);
  g.corner_angle.resize(nf);
  g.face_area.resize(nf);
  g.face_degenerate.assign(nf, 0);
  g.neighbor.resize(nf);
  g.neighbor_slot.resize(nf);
  g.angle_sum.assign(nv, 0.0);
  g.vertex_on_boundary.assign(nv, 0);
  g.vertex_face.assign(nv, -1);
  g.vertex_normals.assign(nv, Vec3(0.0));

  // Each face on its own first, in parallel (the trigonometry is most of the cost); then, in
  // face order on one thread, what faces add up at their vertices, so every sum is taken in
  // the same order whatever the thread count.
  tbb::parallel_for(tbb::blocked_range<int>(0, nf, 4096), [&](const tbb::blocked_range<int>& range) {
    for (int f = range.begin(); f < range.end(); ++f) {
      const OpenMesh::FaceHandle fh(f);
      const auto c = face_corners(mesh, fh);
      g.corners[f] = c;
      const Vec3 p0 = g.positions[c[0]], p1 = g.positions[c[1]], p2 = g.positions[c[2]];
      const Vec3 u = p1 - p0, w = p2 - p0;
      const Vec3 cr = glm::cross(u, w);
      const double cl = glm::length(cr);
      const double ul = glm::length(u);
      for (int i = 0; i < 3; ++i)
        g.edge_length[f][i] = glm::length(g.positions[c[(i + 1) % 3]] - g.positions[c[i]]);
      const double longest = std::max({g.edge_length[f][0], g.edge_length[f][1], g.edge_length[f][2]});
      // Thinner than the snap tolerance over its longest edge: every point of the face lies on
      // one of its edges at the resolution classify() works to.
      const bool degenerate = cl <= kSnapRelativeTolerance * longest * longest;
      g.face_degenerate[f] = degenerate;
      FaceFrame fr;
      if (!degenerate) {
        fr.e1 = u / ul;
        fr.n = glm::normalize(cr / cl - glm::dot(cr / cl, fr.e1) * fr.e1);
        fr.e2 = glm::cross(fr.n, fr.e1);
        g.layout[f] = {Vec2(0.0), Vec2(ul, 0.0), Vec2(glm::dot(w, fr.e1), glm::dot(w, fr.e2))};
      } else {
        // A segment (or a point): e1 along its line, oriented so corner 1 lies on +x; the
        // layout is that segment on the x axis. n is taken from the corners' vertex normals
        // below, as the face has none of its own.
        int s = 0;
        for (int i = 1; i < 3; ++i)
          if (g.edge_length[f][i] > g.edge_length[f][s]) s = i;
        const Vec3 line = g.positions[c[(s + 1) % 3]] - g.positions[c[s]];
        fr.e1 = longest > 0.0 ? line / longest : Vec3(1, 0, 0);
        if (glm::dot(u, fr.e1) < 0.0 || (ul == 0.0 && glm::dot(w, fr.e1) < 0.0)) fr.e1 = -fr.e1;
        g.layout[f] = {Vec2(0.0), Vec2(glm::dot(u, fr.e1), 0.0), Vec2(glm::dot(w, fr.e1), 0.0)};
      }
      g.frames[f] = fr;
      g.face_area[f] = 0.5 * cl;
      for (int i = 0; i < 3; ++i) {
        const Vec3 a = g.positions[c[i]], b = g.positions[c[(i + 1) % 3]],
                   d = g.positions[c[(i + 2) % 3]];
        g.corner_angle[f][i] = angle_between(b - a, d - a);
      }
      auto h = mesh.halfedge_handle(fh);
      for (int i = 0; i < 3; ++i, h = mesh.next_halfedge_handle(h)) {
        const auto gh = mesh.face_handle(mesh.opposite_halfedge_handle(h));
        g.neighbor[f][i] = gh.is_valid() ? gh.idx() : -1;  // its slot there is found below
        if (!gh.is_valid()) g.neighbor_slot[f][i] = -1;
      }
    }
  });
  double edge_sum = 0.0;
  long edge_count = 0;
  for (int f = 0; f < nf; ++f) {
    const auto& c = g.corners[f];
    for (int i = 0; i < 3; ++i) {
      const double ang = g.corner_angle[f][i];
      g.angle_sum[c[i]] += ang;
      if (!g.face_degenerate[f]) g.vertex_normals[c[i]] += ang * g.frames[f].n;
      if (g.vertex_face[c[i]] < 0) g.vertex_face[c[i]] = f;
      g.max_edge_length = std::max(g.max_edge_length, g.edge_length[f][i]);
    }
    for (int i = 0; i < 3; ++i) {
      const int across = g.neighbor[f][i];
      if (across < 0) {
        g.vertex_on_boundary[c[i]] = 1;
        g.vertex_on_boundary[c[(i + 1) % 3]] = 1;
      }
      if (across < 0 || f < across) {
        edge_sum += g.edge_length[f][i];
        ++edge_count;
      }
    }
  }
  // The neighbour's side is the one that starts where this side ends (it runs the edge the
  // other way): read off the corners, one look at the neighbour's three, rather than walking
  // its halfedges.
  for (int f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const int h = g.neighbor[f][i];
      if (h < 0) continue;
      const int slot = corner_of(g, h, g.corners[f][(i + 1) % 3]);
      GEOTEXT_ASSERT(slot >= 0 && g.corners[h][(slot + 1) % 3] == g.corners[f][i],
                     "a face's neighbour does not share its edge");
      g.neighbor_slot[f][i] = static_cast<std::int8_t>(slot);
    }
  // Boundary vertices start their CCW fan right after the boundary, so vertex_faces()
  // can walk one way; interior vertices keep any face.
  for (int v = 0; v < nv; ++v) {
    const double l = glm::length(g.vertex_normals[v]);
    g.vertex_normals[v] = l > 0.0 ? g.vertex_normals[v] / l : Vec3(0, 0, 1);
    int f = g.vertex_face[v];
    if (f < 0 || !g.vertex_on_boundary[v]) continue;
    for (int guard = 0; guard < 1 << 20; ++guard) {
      const int c = corner_of(g, f, v);
      const int prev = g.neighbor[f][c];  // across edge v -> corner c+1: the CW neighbour
      if (prev < 0 || prev == g.vertex_face[v]) break;
      f = prev;
    }
    g.vertex_face[v] = f;
  }
  // Degenerate faces: the normal of the surface around them (their corners' normals, which
  // they do not contribute to), made perpendicular to their line.
  for (int f = 0; f < nf; ++f) {
    if (!g.face_degenerate[f]) continue;
    FaceFrame& fr = g.frames[f];
    Vec3 n(0.0);
    for (int i = 0; i < 3; ++i) n += g.vertex_normals[g.corners[f][i]];
    const auto& len = g.edge_length[f];
    if (!(std::max({len[0], len[1], len[2]}) > 0.0) && glm::length(n) > 1e-6) {
      // A point: no line to keep, so e1 is made to fit the normal instead.
      n = glm::normalize(n);
      const Vec3 axis = std::abs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
      fr.e1 = glm::normalize(glm::cross(axis, n));
    }
    n -= glm::dot(n, fr.e1) * fr.e1;
    if (!(glm::length(n) > 1e-6)) {  // no usable neighbour normal: any unit vector across e1
      const Vec3 axis = std::abs(fr.e1.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
      n = glm::cross(fr.e1, axis);
    }
    fr.n = glm::normalize(n);
    fr.e2 = glm::cross(fr.n, fr.e1);
  }
  g.mean_edge_length = edge_count > 0 ? edge_sum / static_cast<double>(edge_count) : 0.0;
  return g;
}

int corner_of(const MeshGeometry& geom, int face, int v) {
  const auto& c = geom.corners[face];
  for (int i = 0; i < 3; ++i)
    if (c[i] == v) return i;
  return -1;
}

void vertex_faces(const MeshGeometry& geom, int v, std::vector<int>& out) {
  const int start = geom.vertex_face[v];
  if (start < 0) return;
  int f = start;
  for (int guard = 0; guard < 1 << 20; ++guard) {
    out.push_back(f);
    const int c = corner_of(geom, f, v);
    const int next = geom.neighbor[f][(c + 2) % 3];  // across edge corner c+2 -> v: CCW
    if (next < 0 || next == start) return;
    f = next;
  }
}

int vertex_of(const MeshGeometry& geom, const SurfacePoint& p) {
  return p.kind == SurfacePointKind::Vertex ? geom.corners[p.face][p.element] : -1;
}

Vec3 position(const MeshGeometry& geom, const SurfacePoint& p) {
  const auto& c = geom.corners[p.face];
  if (p.kind == SurfacePointKind::Vertex) return geom.positions[c[p.element]];
  if (p.kind == SurfacePointKind::Edge) {
    // Canonical: interpolate from the lower vertex id with its own weight, so both faces of
    // the edge evaluate the same expression.
    int a = c[p.element], b = c[(p.element + 1) % 3];
    double t = p.bary[(p.element + 1) % 3];
    if (a > b) {
      std::swap(a, b);
      t = p.bary[p.element];
    }
    return geom.positions[a] + t * (geom.positions[b] - geom.positions[a]);
  }
  return p.bary[0] * geom.positions[c[0]] + p.bary[1] * geom.positions[c[1]] +
         p.bary[2] * geom.positions[c[2]];
}

Vec2 layout_position(const MeshGeometry& geom, const SurfacePoint& p) {
  const auto& l = geom.layout[p.face];
  return p.bary[0] * l[0] + p.bary[1] * l[1] + p.bary[2] * l[2];
}

Vec3 to_world(const MeshGeometry& geom, int face, Vec2 dir) {
  const auto& fr = geom.frames[face];
  return dir.x * fr.e1 + dir.y * fr.e2;
}

Vec2 to_face(const MeshGeometry& geom, int face, Vec3 dir) {
  const auto& fr = geom.frames[face];
  return {glm::dot(dir, fr.e1), glm::dot(dir, fr.e2)};
}

Vec3 bary_from_layout(const MeshGeometry& geom, int face, Vec2 q) {
  const auto& l = geom.layout[face];
  if (geom.face_degenerate[face]) {
    const EdgeHit e = nearest_edge(geom, face, q);
    Vec3 b(0.0);
    b[e.slot] = 1.0 - e.s;
    b[(e.slot + 1) % 3] = e.s;
    return b;
  }
  const double area2 = cross2(l[1] - l[0], l[2] - l[0]);
  const double b1 = cross2(q - l[0], l[2] - l[0]) / area2;
  const double b2 = cross2(l[1] - l[0], q - l[0]) / area2;
  return {1.0 - b1 - b2, b1, b2};
}

SurfacePoint vertex_point(const MeshGeometry& geom, int face, int corner) {
  (void)geom;
  SurfacePoint p;
  p.face = face;
  p.bary = Vec3(0.0);
  p.bary[corner] = 1.0;
  p.kind = SurfacePointKind::Vertex;
  p.element = corner;
  return p;
}

SurfacePoint edge_point(const MeshGeometry& geom, int face, int slot, double s) {
  s = std::clamp(s, 0.0, 1.0);
  const double len = geom.edge_length[face][slot];
  const double tol = face_tolerance(geom, face);
  if (s * len <= tol) return vertex_point(geom, face, slot);
  if ((1.0 - s) * len <= tol) return vertex_point(geom, face, (slot + 1) % 3);
  const int a = geom.corners[face][slot], b = geom.corners[face][(slot + 1) % 3];
  const double t = a < b ? s : 1.0 - s;  // fraction from the lower vertex id
  SurfacePoint p;
  p.face = face;
  p.bary = Vec3(0.0);
  const int lo = a < b ? slot : (slot + 1) % 3;
  const int hi = a < b ? (slot + 1) % 3 : slot;
  p.bary[lo] = 1.0 - t;
  p.bary[hi] = t;
  p.kind = SurfacePointKind::Edge;
  p.element = slot;
  return p;
}

SurfacePoint classify(const MeshGeometry& geom, SurfacePoint p) {
  GEOTEXT_ASSERT(p.face >= 0 && p.face < geom.num_faces, "surface point face out of range");
  Vec3 b = p.bary;
  for (int i = 0; i < 3; ++i) GEOTEXT_ASSERT(std::isfinite(b[i]), "non-finite barycentric");
  b = glm::max(b, Vec3(0.0));
  const double sum = b.x + b.y + b.z;
  b = sum > 0.0 ? b / sum : Vec3(1.0, 0.0, 0.0);
  const double tol = face_tolerance(geom, p.face);
  const auto& l = geom.layout[p.face];
  const Vec2 q = b[0] * l[0] + b[1] * l[1] + b[2] * l[2];
  for (int i = 0; i < 3; ++i)
    if (glm::length(q - l[i]) <= tol) return vertex_point(geom, p.face, i);
  if (geom.face_degenerate[p.face]) {
    // No interior: the point is on the edge that holds its position (the heights below
    // are all zero and would pick any edge, even one of zero length).
    const EdgeHit e = nearest_edge(geom, p.face, q);
    return edge_point(geom, p.face, e.slot, e.s);
  }
  // Distance to the edge opposite corner k is b_k times the height over that edge.
  const double area2 = 2.0 * geom.face_area[p.face];
  int best = -1;
  double best_d = tol;
  for (int k = 0; k < 3; ++k) {
    const int slot = (k + 1) % 3;
    const double len = geom.edge_length[p.face][slot];
    const double d = len > 0.0 ? b[k] * area2 / len : 0.0;
    if (d <= best_d) {
      best_d = d;
      best = slot;
    }
  }
  if (best >= 0) {
    // The foot of the perpendicular: dropping the third barycentric instead would slide the
    // point along the edge by that weight times its corner's offset, which on a needle is
    // far more than the distance snapped.
    const Vec2 E = l[(best + 1) % 3] - l[best];
    const double ee = glm::dot(E, E);
    const double s = ee > 0.0 ? std::clamp(glm::dot(q - l[best], E) / ee, 0.0, 1.0) : 0.0;
    return edge_point(geom, p.face, best, s);
  }
  p.bary = b;
  p.kind = SurfacePointKind::Face;
  p.element = -1;
  return p;
}

bool face_contains(const MeshGeometry& geom, int face, const SurfacePoint& p) {
  if (face == p.face) return true;
  if (face < 0 || face >= geom.num_faces) return false;
  const auto& c = geom.corners[p.face];
  if (p.kind == SurfacePointKind::Vertex) return corner_of(geom, face, c[p.element]) >= 0;
  if (p.kind == SurfacePointKind::Edge) return geom.neighbor[p.face][p.element] == face;
  return false;
}

SurfacePoint point_in_face(const MeshGeometry& geom, int face, const SurfacePoint& p) {
  if (face == p.face) return p;
  const auto& c = geom.corners[p.face];
  if (p.kind == SurfacePointKind::Vertex) {
    const int corner = corner_of(geom, face, c[p.element]);
    GEOTEXT_ASSERT(corner >= 0, "point_in_face: face does not contain the vertex");
    return vertex_point(geom, face, corner);
  }
  if (p.kind == SurfacePointKind::Edge) {
    GEOTEXT_ASSERT(geom.neighbor[p.face][p.element] == face,
                   "point_in_face: face is not across the point's edge");
    const int slot = geom.neighbor_slot[p.face][p.element];
    const int a = c[p.element], b = c[(p.element + 1) % 3];
    const double t = p.bary[a < b ? (p.element + 1) % 3 : p.element];  // weight of the higher id
    SurfacePoint q;
    q.face = face;
    q.bary = Vec3(0.0);
    const auto& gc = geom.corners[face];
    const int lo = gc[slot] < gc[(slot + 1) % 3] ? slot : (slot + 1) % 3;
    const int hi = lo == slot ? (slot + 1) % 3 : slot;
    q.bary[lo] = 1.0 - t;
    q.bary[hi] = t;
    q.kind = SurfacePointKind::Edge;
    q.element = slot;
    return q;
  }
  const SurfacePoint k = classify(geom, p);
  GEOTEXT_ASSERT(k.kind != SurfacePointKind::Face,
                 "point_in_face: interior point expressed in another face");
  return point_in_face(geom, face, k);
}

std::optional<int> common_face(const MeshGeometry& geom, const SurfacePoint& a,
                               const SurfacePoint& b) {
  if (face_contains(geom, a.face, b)) return a.face;
  if (face_contains(geom, b.face, a)) return b.face;
  if (a.kind == SurfacePointKind::Face || b.kind == SurfacePointKind::Face) return std::nullopt;
  // Both on edges / vertices: candidate faces of a, checked against b.
  if (a.kind == SurfacePointKind::Edge) {
    const int g = geom.neighbor[a.face][a.element];
    if (g >= 0 && face_contains(geom, g, b)) return g;
    return std::nullopt;
  }
  thread_local std::vector<int> ring;
  ring.clear();
  vertex_faces(geom, vertex_of(geom, a), ring);
  for (int f : ring)
    if (face_contains(geom, f, b)) return f;
  return std::nullopt;
}

void FaceScratch::reset() {
  for (size_t slot : used_) table_[slot].face = -1;
  used_.clear();
}

// Fibonacci hashing: the top bits of the face times 2^32 / golden ratio, then linear probing.
size_t FaceScratch::slot_of(int face) const {
  return static_cast<size_t>((static_cast<std::uint32_t>(face) * 2654435769u) >> (32 - bits_));
}

const FaceScratch::Entry* FaceScratch::find(int face) const {
  if (table_.empty()) return nullptr;
  const size_t mask = table_.size() - 1;
  for (size_t slot = slot_of(face);; slot = (slot + 1) & mask) {
    if (table_[slot].face == face) return &table_[slot];
    if (table_[slot].face < 0) return nullptr;
  }
}

FaceScratch::Entry* FaceScratch::find(int face) {
  return const_cast<Entry*>(static_cast<const FaceScratch&>(*this).find(face));
}

FaceScratch::Entry& FaceScratch::touch(int face) {
  if (Entry* e = find(face)) return *e;
  if (2 * (used_.size() + 1) > table_.size()) grow();
  const size_t mask = table_.size() - 1;
  size_t slot = slot_of(face);
  while (table_[slot].face >= 0) slot = (slot + 1) & mask;
  table_[slot] = Entry{face, 0, -1, std::numeric_limits<double>::infinity(), Vec3(0.0)};
  used_.push_back(slot);
  return table_[slot];
}

void FaceScratch::grow() {
  std::vector<Entry> old;
  old.reserve(used_.size());
  for (size_t slot : used_) old.push_back(table_[slot]);
  bits_ = std::max(bits_ + 1, 10);
  table_.assign(size_t(1) << bits_, Entry{});
  used_.clear();
  const size_t mask = table_.size() - 1;
  for (const Entry& e : old) {
    size_t slot = slot_of(e.face);
    while (table_[slot].face >= 0) slot = (slot + 1) & mask;
    table_[slot] = e;
    used_.push_back(slot);
  }
}

FaceScratch& thread_face_scratch() {
  thread_local FaceScratch scratch;
  return scratch;
}

}  // namespace geotext
