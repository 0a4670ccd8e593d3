#include "core/geodesic/shortest_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <functional>
#include <tuple>

#include "core/base/conventions.h"
#include "core/base/errors.h"
#include "core/geodesic/trace_geodesic.h"
#include "core/geodesic/unfold_strip.h"

namespace geotext {
namespace {

constexpr double kPi = 3.14159265358979323846;

double face_tolerance(const MeshGeometry& geom, int f) {
  const auto& l = geom.edge_length[f];
  return kSnapRelativeTolerance * std::max({l[0], l[1], l[2]});
}

// Faces that contain p: its face, the face across its edge, or the fan around its vertex.
void incident_faces(const MeshGeometry& geom, const SurfacePoint& p, std::vector<int>& out) {
  out.clear();
  if (p.kind == SurfacePointKind::Vertex) {
    vertex_faces(geom, vertex_of(geom, p), out);
    if (std::find(out.begin(), out.end(), p.face) == out.end()) out.push_back(p.face);
    return;
  }
  out.push_back(p.face);
  if (p.kind == SurfacePointKind::Edge && geom.neighbor[p.face][p.element] >= 0)
    out.push_back(geom.neighbor[p.face][p.element]);
}

bool same_point(const MeshGeometry& geom, const SurfacePoint& a, const SurfacePoint& b) {
  const auto f = common_face(geom, a, b);
  if (!f) return false;
  return point_in_face(geom, *f, a).bary == point_in_face(geom, *f, b).bary;
}

// The point of edge [A, B] nearest to the line from p towards b: where a straight path
// from p to b would cross the edge, or the nearer end if it misses.
Vec3 crossing_towards(Vec3 A, Vec3 B, Vec3 p, Vec3 b) {
  const Vec3 u = B - A, v = b - p, w = A - p;
  const double uu = glm::dot(u, u), uv = glm::dot(u, v), vv = glm::dot(v, v);
  const double den = uu * vv - uv * uv;
  double s = den > 1e-300 ? (uv * glm::dot(v, w) - vv * glm::dot(u, w)) / den : 0.5;
  s = std::clamp(s, 0.0, 1.0);
  return A + s * u;
}

// A* over the dual graph from the faces around a to any face around b. Each face carries
// the point where the search entered it, placed on the entry edge where a straight line to
// b would cross; the cost is the length of that polyline and the heuristic the straight
// distance to b. Centroid-to-centroid costs would instead be anisotropic (cheap along the
// triangulation's diagonals), which can pick the wrong way around a cylinder.
using Item = std::pair<double, int>;  // A* key, face
struct StripSearchArrays {
  std::vector<Item> open;
  std::vector<int> faces, targets;
};

bool find_strip(const MeshGeometry& geom, const SurfacePoint& a, const SurfacePoint& b,
                const PathOptions& opt, std::vector<int>& strip, PathResult& result) {
  FaceScratch& s = thread_face_scratch();
  s.reset();
  const Vec3 pa = position(geom, a), pb = position(geom, b);
  // The open list (a binary heap, as std::priority_queue keeps it) and the end faces reuse
  // this thread's arrays: most searches visit a few dozen faces, where allocating them
  // would cost as much as the search.
  thread_local StripSearchArrays arrays;
  std::vector<Item>& open = arrays.open;
  open.clear();
  const auto push = [&open](Item item) {
    open.push_back(item);
    std::push_heap(open.begin(), open.end(), std::greater<>());
  };
  std::vector<int>& faces = arrays.faces;
  incident_faces(geom, a, faces);
  for (int f : faces) {
    FaceScratch::Entry& e = s.touch(f);
    e.cost = 0.0;
    e.point = pa;
    e.parent = -1;
    push({opt.heuristic_weight * glm::length(pa - pb), f});
  }
  std::vector<int>& targets = arrays.targets;
  incident_faces(geom, b, targets);
  int goal = -1;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), std::greater<>());
    const auto [key, f] = open.back();
    open.pop_back();
    FaceScratch::Entry& ef = *s.find(f);
    if (ef.closed) continue;
    ef.closed = 1;
    if (++result.visited_faces > opt.max_visited_faces) {
      result.failure = "shortest path: visit budget of " + std::to_string(opt.max_visited_faces) +
                       " faces exceeded (points too far apart for a local path)";
      return false;
    }
    if (std::find(targets.begin(), targets.end(), f) != targets.end()) {
      goal = f;
      break;
    }
    const Vec3 pf = ef.point;  // copied: touching a neighbour may move the entries
    const double cf = ef.cost;
    const double tol = face_tolerance(geom, f);
    for (int i = 0; i < 3; ++i) {
      const int g = geom.neighbor[f][i];
      // A zero-length edge (coincident vertices) is a portal of no width: the strip could
      // not be unfolded across it. The zero-area faces beside it are reached through their
      // other edges.
      if (g < 0 || geom.edge_length[f][i] <= tol) continue;
      FaceScratch::Entry& eg = s.touch(g);
      if (eg.closed) continue;
      const Vec3 x = crossing_towards(geom.positions[geom.corners[f][i]],
                                      geom.positions[geom.corners[f][(i + 1) % 3]], pf, pb);
      const double c = cf + glm::length(x - pf);
      if (!(c < eg.cost)) continue;
      eg.cost = c;
      eg.point = x;
      eg.parent = f;
      push({c + opt.heuristic_weight * glm::length(x - pb), g});
    }
  }
  if (goal < 0) {
    result.failure = "shortest path: the points lie on different connected components";
    return false;
  }
  int length = 0;
  for (int f = goal; f >= 0; f = s.find(f)->parent) ++length;
  strip.resize(length);  // one allocation, filled from the goal back
  for (int f = goal; f >= 0; f = s.find(f)->parent) strip[--length] = f;
  return true;
}

// Drops strip faces before the last one containing a and after the first one containing b,
// so every portal of the funnel is a proper edge away from both endpoints.
void trim_strip(const MeshGeometry& geom, const SurfacePoint& a, const SurfacePoint& b,
                std::vector<int>& strip) {
  int i = 0;
  for (int k = static_cast<int>(strip.size()) - 1; k >= 0; --k)
    if (face_contains(geom, strip[k], a)) {
      i = k;
      break;
    }
  int j = static_cast<int>(strip.size()) - 1;
  for (int k = i; k < static_cast<int>(strip.size()); ++k)
    if (face_contains(geom, strip[k], b)) {
      j = k;
      break;
    }
  strip.erase(strip.begin() + j + 1, strip.end());
  strip.erase(strip.begin(), strip.begin() + i);
}

// Removes immediate back-and-forth (f, g, f) in a strip, which rerouting can create.
void simplify_strip(std::vector<int>& strip) {
  std::vector<int> out;
  out.reserve(strip.size());
  for (int f : strip) {
    if (out.size() >= 2 && out[out.size() - 2] == f) {
      out.pop_back();
      continue;
    }
    if (!out.empty() && out.back() == f) continue;
    out.push_back(f);
  }
  strip.swap(out);
}

double unsigned_angle(Vec2 u, Vec2 v) {
  return std::atan2(std::abs(u.x * v.y - u.y * v.x), glm::dot(u, v));
}

// A bend at an interior vertex whose far side (not covered by the strip) is narrower than
// pi: going around that side is shorter (the path is not locally shortest there).
struct Reroute {
  int first = 0, last = 0;   // strip faces [first, last] contain the vertex; inner ones go
  std::vector<int> fan;      // replacement for strip (first, last), around the other side
  double far_angle = 0.0;
};

bool plan_reroute(const MeshGeometry& geom, const std::vector<int>& strip, const FunnelResult& fn,
                  size_t apex_index, Reroute& out) {
  const StripApex& ap = fn.apexes[apex_index];
  const int v = ap.vertex;
  if (v < 0 || geom.vertex_on_boundary[v]) return false;
  const int n = static_cast<int>(fn.portals.size());
  auto has_v = [&](int i) {
    return i >= 0 && i < n && (ap.left ? fn.portals[i].left_vertex : fn.portals[i].right_vertex) == v;
  };
  int pi = ap.portal, pj = ap.portal;
  while (has_v(pi - 1)) --pi;
  while (has_v(pj + 1)) ++pj;
  const Vec2 prev = apex_index == 0 ? fn.start : fn.apexes[apex_index - 1].pos;
  const Vec2 next = apex_index + 1 < fn.apexes.size() ? fn.apexes[apex_index + 1].pos : fn.end;
  auto other_end = [&](int i) { return ap.left ? fn.portals[i].right : fn.portals[i].left; };
  // Strip-side angle: incoming ray to portal pi, the inner wedges, portal pj to outgoing ray.
  double inner = glm::length(prev - ap.pos) > 0.0
                     ? unsigned_angle(prev - ap.pos, other_end(pi) - ap.pos)
                     : 0.0;
  for (int k = pi + 1; k <= pj; ++k) {
    const int f = strip[k];
    inner += geom.corner_angle[f][corner_of(geom, f, v)];
  }
  inner += glm::length(next - ap.pos) > 0.0 ? unsigned_angle(other_end(pj) - ap.pos, next - ap.pos)
                                            : 0.0;
  const double far = geom.angle_sum[v] - inner;
  if (!(far < kPi - 1e-9)) return false;
  // Walk from strip[pi] around v the other way until strip[pj + 1].
  const int from = strip[pi], to = strip[pj + 1];
  const int c = corner_of(geom, from, v);
  const bool strip_ccw = geom.neighbor[from][(c + 2) % 3] == strip[pi + 1];
  out.fan.clear();
  int f = from;
  for (int guard = 0; guard < 1024; ++guard) {
    const int cf = corner_of(geom, f, v);
    const int slot = strip_ccw ? cf : (cf + 2) % 3;
    const int g = geom.neighbor[f][slot];
    // A zero-length edge on the far side: v has a coincident twin there, its angle sum is
    // not the angle around the point, and the strip cannot be unfolded across that edge.
    if (g < 0 || geom.edge_length[f][slot] <= face_tolerance(geom, f)) return false;
    if (g == to) {
      out.first = pi;
      out.last = pj + 1;
      out.far_angle = far;
      return true;
    }
    out.fan.push_back(g);
    f = g;
  }
  return false;
}

std::vector<int> apply_reroutes(const std::vector<int>& strip, std::vector<Reroute>& rs) {
  std::sort(rs.begin(), rs.end(), [](const Reroute& x, const Reroute& y) { return x.first < y.first; });
  std::vector<int> out;
  int k = 0;
  for (const Reroute& r : rs) {
    while (k <= r.first) out.push_back(strip[k++]);
    out.insert(out.end(), r.fan.begin(), r.fan.end());
    k = r.last;
  }
  while (k < static_cast<int>(strip.size())) out.push_back(strip[k++]);
  return out;
}

// An order on surface points independent of the face a point is expressed in.
std::tuple<int, int, int, double, double, double> point_key(const MeshGeometry& geom,
                                                           const SurfacePoint& p) {
  const auto& c = geom.corners[p.face];
  if (p.kind == SurfacePointKind::Vertex) return {0, c[p.element], 0, 0.0, 0.0, 0.0};
  if (p.kind == SurfacePointKind::Edge) {
    const int u = c[p.element], w = c[(p.element + 1) % 3];
    const double t = p.bary[u < w ? (p.element + 1) % 3 : p.element];
    return {1, std::min(u, w), std::max(u, w), t, 0.0, 0.0};
  }
  return {2, p.face, 0, p.bary[0], p.bary[1], p.bary[2]};
}

// The same path walked backwards, each point re-expressed in the face of the segment that
// now starts at it.
SurfacePath reversed(const MeshGeometry& geom, const SurfacePath& path) {
  SurfacePath out;
  const size_t n = path.points.size();
  out.points.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const SurfacePoint& p = path.points[n - 1 - i];
    out.points[i] = i + 1 < n ? point_in_face(geom, path.points[n - 2 - i].face, p) : p;
  }
  return out;
}

PathResult shortest_path_ordered(const MeshGeometry& geom, const SurfacePoint& a,
                                 const SurfacePoint& b, const PathOptions& opt);

// The log map at a of the shortest path p from a.
LogMap log_map_along(const MeshGeometry& geom, const SurfacePoint& a, const PathResult& p) {
  LogMap lm;
  lm.start = a;
  if (!p.ok) {
    lm.failure = p.failure;
    return lm;
  }
  lm.ok = true;
  if (p.path.points.size() < 2 || p.length == 0.0) return lm;
  const auto& pts = p.path.points;
  // The direction is that of the first segment longer than the snap tolerance: segments
  // before it cross zero-area faces (or join coincident vertices), and their direction is
  // rounding noise. If none is, the longest one.
  auto segment = [&](size_t i) {
    return layout_position(geom, point_in_face(geom, pts[i].face, pts[i + 1])) -
           layout_position(geom, pts[i]);
  };
  size_t k = 0;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const double len = glm::length(segment(i));
    if (len > face_tolerance(geom, pts[i].face)) {
      k = i;
      break;
    }
    if (len > glm::length(segment(k))) k = i;
  }
  const Vec2 d = segment(k);
  GEOTEXT_ASSERT(glm::length(d) > 0.0, "log_map: a path of nonzero length has only zero-length segments");
  lm.start = pts[k];
  lm.start_direction = glm::normalize(d);
  // Carried back over the zero-length segments: each point lies in the previous one's face.
  Vec2 dir = lm.start_direction;
  for (size_t j = k; j > 0; --j) dir = direction_in_face(geom, pts[j], pts[j].face, dir, pts[j - 1].face);
  lm.direction = glm::normalize(direction_in_face(geom, pts[0], pts[0].face, dir, a.face));
  lm.length = p.length;
  return lm;
}

// The canonical search's result as the path from `from`, its far end, walks it: backwards.
PathResult walked_back(const MeshGeometry& geom, PathResult r, const SurfacePoint& from) {
  if (r.ok) {
    r.path = reversed(geom, r.path);
  } else {
    r.path.points = {from};
  }
  return r;
}

}  // namespace

// Computed in a canonical direction and reversed when needed, so path(a, b) and path(b, a)
// are the same curve even where two local geodesics nearly tie.
PathResult shortest_path(const MeshGeometry& geom, const SurfacePoint& a_in,
                         const SurfacePoint& b_in, const PathOptions& opt) {
  const SurfacePoint a = classify(geom, a_in), b = classify(geom, b_in);
  if (point_key(geom, b) < point_key(geom, a))
    return walked_back(geom, shortest_path_ordered(geom, b, a, opt), a);
  return shortest_path_ordered(geom, a, b, opt);
}

std::pair<PathResult, PathResult> shortest_paths_both_ways(const MeshGeometry& geom,
                                                           const SurfacePoint& a_in,
                                                           const SurfacePoint& b_in,
                                                           const PathOptions& opt) {
  const SurfacePoint a = classify(geom, a_in), b = classify(geom, b_in);
  const auto ka = point_key(geom, a), kb = point_key(geom, b);
  if (ka == kb) return {shortest_path(geom, a_in, b_in, opt), shortest_path(geom, b_in, a_in, opt)};
  if (kb < ka) {
    PathResult ba = shortest_path_ordered(geom, b, a, opt);
    PathResult ab = walked_back(geom, ba, a);
    return {std::move(ab), std::move(ba)};
  }
  PathResult ab = shortest_path_ordered(geom, a, b, opt);
  PathResult ba = walked_back(geom, ab, b);
  return {std::move(ab), std::move(ba)};
}

namespace {

PathResult shortest_path_ordered(const MeshGeometry& geom, const SurfacePoint& a,
                                 const SurfacePoint& b, const PathOptions& opt) {
  PathResult r;
  if (same_point(geom, a, b)) {
    r.path.points = {a};
    r.ok = true;
    return r;
  }
  if (const auto f = common_face(geom, a, b)) {
    r.path.points = {point_in_face(geom, *f, a), point_in_face(geom, *f, b)};
    r.length = glm::length(position(geom, b) - position(geom, a));
    r.ok = true;
    return r;
  }
  std::vector<int> strip;
  if (!find_strip(geom, a, b, opt, strip, r)) {
    r.path.points = {a};
    return r;
  }
  trim_strip(geom, a, b, strip);
  FunnelResult fn = funnel_strip(geom, strip, a, b);
  for (int round = 0; round < opt.max_straighten_iterations; ++round) {
    std::vector<Reroute> all;
    for (size_t i = 0; i < fn.apexes.size(); ++i) {
      Reroute rr;
      if (plan_reroute(geom, strip, fn, i, rr)) all.push_back(std::move(rr));
    }
    if (all.empty()) break;
    // Non-overlapping reroutes together first; if that does not shorten, the narrowest alone.
    std::vector<Reroute> batch;
    int last_end = -1;
    for (const Reroute& rr : all)
      if (rr.first >= last_end) {
        batch.push_back(rr);
        last_end = rr.last;
      }
    const auto narrowest = std::min_element(all.begin(), all.end(), [](const Reroute& x, const Reroute& y) {
      return x.far_angle < y.far_angle;
    });
    std::vector<std::vector<Reroute>> tries{batch};
    if (batch.size() > 1) tries.push_back({*narrowest});
    bool accepted = false;
    for (auto& t : tries) {
      std::vector<int> cand = apply_reroutes(strip, t);
      simplify_strip(cand);
      trim_strip(geom, a, b, cand);
      if (cand.size() < 2) continue;  // collapsed onto a common face: handled above
      FunnelResult cf = funnel_strip(geom, cand, a, b);
      if (cf.length < fn.length * (1.0 - 1e-12)) {
        strip.swap(cand);
        fn = std::move(cf);
        ++r.straighten_rounds;
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
  }
  r.path = funnel_path(geom, strip, fn, a, b);
  r.length = path_length(geom, r.path);
  r.ok = true;
  return r;
}

}  // namespace

double path_length(const MeshGeometry& geom, const SurfacePath& path) {
  double len = 0.0;
  for (size_t i = 1; i < path.points.size(); ++i)
    len += glm::length(position(geom, path.points[i]) - position(geom, path.points[i - 1]));
  if (path.closed && path.points.size() > 1)
    len += glm::length(position(geom, path.points.front()) - position(geom, path.points.back()));
  return len;
}

std::vector<Vec3> path_positions(const MeshGeometry& geom, const SurfacePath& path) {
  std::vector<Vec3> out;
  out.reserve(path.points.size());
  for (const auto& p : path.points) out.push_back(position(geom, p));
  return out;
}

SurfacePoint point_along(const MeshGeometry& geom, const SurfacePath& path, double t) {
  GEOTEXT_ASSERT(!path.points.empty(), "point_along on an empty path");
  if (!(t > 0.0) || path.points.size() == 1) return path.points.front();
  if (t >= 1.0) return path.points.back();
  const double target = t * path_length(geom, path);
  double acc = 0.0;
  for (size_t i = 1; i < path.points.size(); ++i) {
    const SurfacePoint& p = path.points[i - 1];
    const SurfacePoint& q = path.points[i];
    const double seg = glm::length(position(geom, q) - position(geom, p));
    if (acc + seg >= target && seg > 0.0) {
      const double u = std::clamp((target - acc) / seg, 0.0, 1.0);
      const auto common = common_face(geom, p, q);
      GEOTEXT_ASSERT(common.has_value(), "point_along: consecutive path points share no face");
      const int f = *common;
      SurfacePoint x;
      x.face = f;
      x.bary = (1.0 - u) * point_in_face(geom, f, p).bary + u * point_in_face(geom, f, q).bary;
      return classify(geom, x);
    }
    acc += seg;
  }
  return path.points.back();
}

GlerpResult glerp(const MeshGeometry& geom, const SurfacePoint& a, const SurfacePoint& b, double t,
                  const PathOptions& options) {
  GlerpResult r;
  r.point = a;
  if (!(t > 0.0)) return r;
  if (t >= 1.0) {
    r.point = b;
    return r;
  }
  const PathResult p = shortest_path(geom, a, b, options);
  if (!p.ok) {
    r.path_failed = true;
    r.failure = p.failure;
    return r;
  }
  if (p.path.points.size() > 1) r.point = point_along(geom, p.path, t);
  return r;
}

LogMap log_map(const MeshGeometry& geom, const SurfacePoint& a, const SurfacePoint& b,
               const PathOptions& options) {
  return log_map_along(geom, a, shortest_path(geom, a, b, options));
}

std::pair<LogMap, LogMap> log_maps_both_ways(const MeshGeometry& geom, const SurfacePoint& a,
                                             const SurfacePoint& b, const PathOptions& options) {
  const auto [ab, ba] = shortest_paths_both_ways(geom, a, b, options);
  return {log_map_along(geom, a, ab), log_map_along(geom, b, ba)};
}

}  // namespace geotext
