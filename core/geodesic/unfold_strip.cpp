#include "core/geodesic/unfold_strip.h"

#include <algorithm>
#include <cmath>

#include "core/base/errors.h"

namespace geotext {
namespace {

double cross2(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
Vec2 perp(Vec2 a) { return {-a.y, a.x}; }

int shared_slot(const MeshGeometry& geom, int f, int g) {
  for (int i = 0; i < 3; ++i)
    if (geom.neighbor[f][i] == g) return i;
  GEOTEXT_ASSERT(false, "strip faces are not adjacent");
  return -1;
}

}  // namespace

FunnelResult funnel_strip(const MeshGeometry& geom, const std::vector<int>& strip,
                          const SurfacePoint& a, const SurfacePoint& b) {
  GEOTEXT_ASSERT(!strip.empty(), "empty strip");
  FunnelResult r;
  const int m = static_cast<int>(strip.size());
  r.portals.resize(m - 1);
  // Unfold: corner positions of the current face in the common plane.
  std::array<Vec2, 3> cur = geom.layout[strip[0]];
  r.start = layout_position(geom, point_in_face(geom, strip[0], a));
  for (int k = 0; k + 1 < m; ++k) {
    const int f = strip[k], g = strip[k + 1];
    const int e = shared_slot(geom, f, g);
    const int ke = geom.neighbor_slot[f][e];
    StripPortal& p = r.portals[k];
    p.face = f;
    p.slot = e;
    p.right = cur[e];
    p.left = cur[(e + 1) % 3];
    p.right_vertex = geom.corners[f][e];
    p.left_vertex = geom.corners[f][(e + 1) % 3];
    // g's corner ke is f's corner e+1 (left), ke+1 is f's corner e (right).
    const auto& lg = geom.layout[g];
    const Vec2 la = lg[ke], lb = lg[(ke + 1) % 3], lc = lg[(ke + 2) % 3];
    // A portal of zero length (coincident vertices) leaves the next face's rotation
    // undefined; shortest_path never puts one in a strip.
    const double ll = glm::length(lb - la);
    const Vec2 A = p.left, B = p.right;
    const double bl = glm::length(B - A);
    GEOTEXT_ASSERT(ll > 0.0 && bl > 0.0, "funnel_strip: the strip crosses an edge of zero length");
    const Vec2 u = (lb - la) / ll;
    const double cx = glm::dot(lc - la, u), cy = cross2(u, lc - la);
    const Vec2 U = (B - A) / bl;
    std::array<Vec2, 3> next;
    next[ke] = A;
    next[(ke + 1) % 3] = B;
    next[(ke + 2) % 3] = A + cx * U + cy * perp(U);
    cur = next;
  }
  {
    const SurfacePoint bb = point_in_face(geom, strip.back(), b);
    r.end = bb.bary[0] * cur[0] + bb.bary[1] * cur[1] + bb.bary[2] * cur[2];
  }
  // Simple stupid funnel. Portal index m-1 is the end point itself.
  const int n = m - 1;
  auto portal_left = [&](int i) { return i < n ? r.portals[i].left : r.end; };
  auto portal_right = [&](int i) { return i < n ? r.portals[i].right : r.end; };
  Vec2 apex = r.start, left = portal_left(0), right = portal_right(0);
  int left_i = 0, right_i = 0;
  for (int i = 1; i <= n; ++i) {
    const Vec2 pl = portal_left(i), pr = portal_right(i);
    // Right side: pr must not be right of apex->right (tightens or keeps).
    if (cross2(right - apex, pr - apex) >= 0.0) {
      if (apex == right || cross2(left - apex, pr - apex) <= 0.0) {
        right = pr;
        right_i = i;
      } else {
        // Crossed over the left side: left becomes a bend. (Collinear points tighten
        // instead, so a straight path through a vertex is no bend.)
        if (left_i >= n) break;
        r.apexes.push_back({left_i, r.portals[left_i].left_vertex, true, left});
        apex = left;
        const int restart = left_i;
        left = right = apex;
        left_i = right_i = restart;
        i = restart;
        continue;
      }
    }
    if (cross2(left - apex, pl - apex) <= 0.0) {
      if (apex == left || cross2(right - apex, pl - apex) >= 0.0) {
        left = pl;
        left_i = i;
      } else {
        if (right_i >= n) break;
        r.apexes.push_back({right_i, r.portals[right_i].right_vertex, false, right});
        apex = right;
        const int restart = right_i;
        left = right = apex;
        left_i = right_i = restart;
        i = restart;
        continue;
      }
    }
  }
  Vec2 prev = r.start;
  for (const auto& ap : r.apexes) {
    r.length += glm::length(ap.pos - prev);
    prev = ap.pos;
  }
  r.length += glm::length(r.end - prev);
  return r;
}

SurfacePath funnel_path(const MeshGeometry& geom, const std::vector<int>& strip,
                        const FunnelResult& fn, const SurfacePoint& a, const SurfacePoint& b) {
  SurfacePath path;
  const int n = static_cast<int>(fn.portals.size());
  path.points.reserve(n + 2);  // the start, at most one point per portal, the end
  path.points.push_back(point_in_face(geom, strip.front(), a));
  // Segment endpoints: start, apexes, end; with the vertex each is (-1: not a vertex).
  const int va = vertex_of(geom, a), vb = vertex_of(geom, b);
  size_t seg = 0;  // current segment runs from node seg to node seg + 1
  auto node_pos = [&](size_t j) {
    if (j == 0) return fn.start;
    if (j <= fn.apexes.size()) return fn.apexes[j - 1].pos;
    return fn.end;
  };
  auto node_vertex = [&](size_t j) {
    if (j == 0) return va;
    if (j <= fn.apexes.size()) return fn.apexes[j - 1].vertex;
    return vb;
  };
  for (int i = 0; i < n; ++i) {
    const StripPortal& p = fn.portals[i];
    while (seg < fn.apexes.size() && fn.apexes[seg].portal < i) ++seg;
    SurfacePoint x;
    const int v0 = node_vertex(seg), v1 = node_vertex(seg + 1);
    const int hit_vertex = (p.left_vertex == v1 || p.left_vertex == v0)   ? p.left_vertex
                           : (p.right_vertex == v1 || p.right_vertex == v0) ? p.right_vertex
                                                                            : -1;
    if (hit_vertex >= 0) {
      x = vertex_point(geom, p.face, corner_of(geom, p.face, hit_vertex));
    } else {
      const Vec2 P = node_pos(seg), D = node_pos(seg + 1) - P;
      const Vec2 W = p.left - p.right;
      const double den = cross2(W, D);
      // Parallel (the segment runs along the portal's line, as across a zero-area face, or
      // has zero length): the portal point nearest to the segment's start, which the
      // segment passes through.
      const double s = std::abs(den) > 1e-12 * glm::length(W) * glm::length(D)
                           ? cross2(P - p.right, D) / den
                           : std::clamp(glm::dot(P - p.right, W) / glm::dot(W, W), 0.0, 1.0);
      x = edge_point(geom, p.face, p.slot, s);
    }
    const int g = geom.neighbor[p.face][p.slot];
    x = point_in_face(geom, g, x);
    if (x.kind == SurfacePointKind::Vertex) {
      const int v = vertex_of(geom, x);
      if (v == vertex_of(geom, path.points.back())) {
        path.points.back() = x;  // same vertex: keep it in the latest face
        continue;
      }
    }
    path.points.push_back(x);
  }
  const SurfacePoint end = point_in_face(geom, strip.back(), b);
  if (end.kind == SurfacePointKind::Vertex && vertex_of(geom, end) == vertex_of(geom, path.points.back()))
    path.points.back() = end;
  else
    path.points.push_back(end);
  return path;
}

}  // namespace geotext
