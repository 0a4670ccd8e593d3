#include "core/geodesic/trace_geodesic.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/base/conventions.h"
#include "core/base/errors.h"

namespace geotext {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Crossings at zero distance in a row before a trace gives up: each one steps through a
// zero-area face, and a real mesh has no long chains of them at one point.
constexpr int kMaxInstantCrossings = 64;

double cross2(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
Vec2 perp(Vec2 a) { return {-a.y, a.x}; }  // +90 degrees: the inward side of a CCW edge
Vec2 rotate(Vec2 a, double ang) {
  const double c = std::cos(ang), s = std::sin(ang);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}

double face_tolerance(const MeshGeometry& geom, int f) {
  const auto& l = geom.edge_length[f];
  return kSnapRelativeTolerance * std::max({l[0], l[1], l[2]});
}

// Unit vector of the edge from corner `corner` of `face` to corner + 1: the reference ray of
// the face's wedge at that corner (angles around a vertex are measured CCW from it). When that
// edge has zero length (coincident corners, at the snap tolerance) the wedge has zero angle
// and its other edge gives the ray; a face whose corners all coincide has none, so +x.
Vec2 wedge_ray(const MeshGeometry& geom, int face, int corner) {
  const auto& l = geom.layout[face];
  const double tol = face_tolerance(geom, face);
  Vec2 r(1.0, 0.0);
  if (geom.edge_length[face][corner] > tol)
    r = l[(corner + 1) % 3] - l[corner];
  else if (geom.edge_length[face][(corner + 2) % 3] > tol)
    r = l[(corner + 2) % 3] - l[corner];
  return glm::normalize(r);
}

// CCW angle of `dir` from the wedge ray at `corner` of `face`, in (-pi, pi].
double wedge_angle(const MeshGeometry& geom, int face, int corner, Vec2 dir) {
  const Vec2 r = wedge_ray(geom, face, corner);
  return std::atan2(cross2(r, dir), glm::dot(r, dir));
}

// One face further around the point at `corner` of `face`: CCW across the edge corner+2 ->
// corner, or CW across corner -> corner+1. An edge of zero length there joins two coincident
// vertices, and the faces beside it are zero-angle wedges of both: the walk switches to the
// vertex at its other end and crosses that vertex's edge instead, so it goes around the point
// the coincident vertices share rather than around one of them.
struct FanStep {
  int face = -1;  // -1: no face (see boundary)
  int corner = -1;
  bool boundary = false;  // the edge to cross is a boundary edge (else: every edge has zero length)
  bool switched = false;  // left `corner` of the start face for the coincident vertex beside it
};
FanStep fan_step(const MeshGeometry& geom, int face, int corner, bool ccw) {
  const double tol = face_tolerance(geom, face);
  int c = corner;
  for (int k = 0; k < 3; ++k) {
    const int slot = ccw ? (c + 2) % 3 : c;
    if (geom.edge_length[face][slot] > tol) {
      const int g = geom.neighbor[face][slot];
      if (g < 0) return {-1, -1, true, k > 0};
      return {g, corner_of(geom, g, geom.corners[face][c]), false, k > 0};
    }
    c = ccw ? (c + 2) % 3 : (c + 1) % 3;
  }
  return {};
}

enum class Turn { Landed, Boundary, Degenerate };

// The angle of the wedge at `corner` of `face` around its point: the corner angle, or 0 when
// an edge at the corner has zero length, as both rays of the wedge then run from the point
// to the third corner (the corner angles of a needle there measure against its short edge).
double wedge_width(const MeshGeometry& geom, int face, int corner) {
  const double tol = face_tolerance(geom, face);
  const auto& l = geom.edge_length[face];
  if (l[corner] <= tol || l[(corner + 2) % 3] <= tol) return 0.0;
  return geom.corner_angle[face][corner];
}

// Total angle around the point at `corner` of `face`: Theta_v, or with coincident vertices
// the sum over the point they share. Boundary when the walk meets one.
struct Cone {
  Turn outcome = Turn::Landed;
  double angle = 0.0;
};
Cone cone_angle(const MeshGeometry& geom, int face, int corner) {
  const int v = geom.corners[face][corner];
  if (geom.vertex_on_boundary[v]) return {Turn::Boundary, 0.0};
  double sum = 0.0;
  bool shared = false;
  int f = face, c = corner;
  for (int guard = 0; guard < 4096; ++guard) {
    sum += wedge_width(geom, f, c);
    const FanStep s = fan_step(geom, f, c, true);
    if (s.face < 0) return {s.boundary ? Turn::Boundary : Turn::Degenerate, 0.0};
    shared = shared || geom.corners[s.face][s.corner] != geom.corners[f][c];
    f = s.face;
    c = s.corner;
    if (f == face && c == corner) return {Turn::Landed, shared ? sum : geom.angle_sum[v]};
  }
  return {Turn::Degenerate, 0.0};
}

// Turns around the point at `corner` of `face` by `angle` measured from that face's wedge
// ray (CCW when positive, CW when negative). Returns the face and corner whose wedge holds
// the result and the angle from its wedge ray in [0, corner angle]. A zero-area face holds
// only directions strictly inside its wedge: along its edges a direction belongs to the face
// beside it, where it can leave.
struct WedgeHit {
  Turn outcome = Turn::Degenerate;
  int face = -1;
  int corner = -1;
  double angle = 0.0;
  // Each coincident vertex the turn left, as (face, corner): in a face that also holds the
  // vertex it went on to, so a path can step between them there (a zero-length segment).
  std::vector<std::pair<int, int>> hops;
};
WedgeHit turn_around_vertex(const MeshGeometry& geom, int face, int corner, double angle) {
  WedgeHit h;
  int f = face, c = corner;
  for (int guard = 0; guard < 4096; ++guard) {
    const double w = wedge_width(geom, f, c);
    const bool inside = geom.face_degenerate[f] ? angle > 0.0 && angle < w : angle >= 0.0 && angle <= w;
    if (inside) {
      h.outcome = Turn::Landed;
      h.face = f;
      h.corner = c;
      h.angle = angle;
      return h;
    }
    const bool ccw = angle >= w;
    const FanStep s = fan_step(geom, f, c, ccw);
    if (s.face < 0) {
      h.outcome = s.boundary ? Turn::Boundary : Turn::Degenerate;
      return h;
    }
    if (s.switched) h.hops.emplace_back(f, c);
    angle += ccw ? -w : wedge_width(geom, s.face, s.corner);
    f = s.face;
    c = s.corner;
  }
  return h;  // no face holds it: the fan is degenerate throughout
}

// Direction across edge `slot` of face f, continued into the neighbour g (edge slot k):
// the along-edge component flips with the edge's orientation, the across component keeps
// its magnitude and changes side (unfolding).
Vec2 unfold_direction(const MeshGeometry& geom, int f, int slot, int g, int k, Vec2 d) {
  const auto& lf = geom.layout[f];
  const auto& lg = geom.layout[g];
  const Vec2 ef = glm::normalize(lf[(slot + 1) % 3] - lf[slot]);
  const Vec2 eg = glm::normalize(lg[(k + 1) % 3] - lg[k]);
  const double along = glm::dot(d, ef), across = glm::dot(d, perp(ef));
  return -along * eg - across * perp(eg);
}

}  // namespace

Vec2 direction_in_face(const MeshGeometry& geom, const SurfacePoint& p, int from_face, Vec2 dir,
                       int to_face) {
  if (from_face == to_face) return dir;
  const SurfacePoint q = point_in_face(geom, from_face, p);
  if (q.kind == SurfacePointKind::Edge) {
    const int g = geom.neighbor[from_face][q.element];
    GEOTEXT_ASSERT(g == to_face, "direction_in_face: faces do not share the point's edge");
    return unfold_direction(geom, from_face, q.element, g, geom.neighbor_slot[from_face][q.element],
                            dir);
  }
  GEOTEXT_ASSERT(q.kind == SurfacePointKind::Vertex,
                 "direction_in_face: interior point has only its own face");
  const int c0 = q.element;
  const double len = glm::length(dir);
  if (!(len > 0.0)) return dir;
  // CCW position of the direction around the vertex, relative to from_face's wedge ray.
  double psi = wedge_angle(geom, from_face, c0, dir);
  // Offset of to_face's wedge ray, walking CCW from from_face (or CW at a boundary), around
  // the point the vertex shares with any coincident ones (as trace_geodesic turns).
  double delta = 0.0;
  int to_corner = -1;
  for (bool ccw : {true, false}) {
    int f = from_face, c = c0;
    double acc = 0.0;
    for (int guard = 0; guard < 4096 && to_corner < 0; ++guard) {
      if (ccw) acc += wedge_width(geom, f, c);
      const FanStep s = fan_step(geom, f, c, ccw);
      if (s.face < 0 || (s.face == from_face && s.corner == c0)) break;
      if (!ccw) acc -= wedge_width(geom, s.face, s.corner);
      f = s.face;
      c = s.corner;
      if (f == to_face) {
        delta = acc;
        to_corner = c;
      }
    }
    if (to_corner >= 0) break;
  }
  GEOTEXT_ASSERT(to_corner >= 0, "direction_in_face: face is not around the point's vertex");
  double phi = psi - delta;
  const Cone cone = cone_angle(geom, from_face, c0);
  if (cone.outcome == Turn::Landed) {
    // Encode as the angle trace_geodesic decodes: CCW when <= pi, else CW the other way.
    const double theta = cone.angle;
    phi = std::fmod(phi, theta);
    if (phi < 0.0) phi += theta;
    if (phi > kPi) phi = theta - phi <= kPi ? -(theta - phi) : kPi;
  }
  return len * rotate(wedge_ray(geom, to_face, to_corner), phi);
}

TraceResult trace_geodesic(const MeshGeometry& geom, const SurfacePoint& start_in, Vec2 direction,
                           double length, const TraceOptions& options) {
  GEOTEXT_ASSERT(std::isfinite(length) && length >= 0.0, "trace length must be finite and >= 0");
  const double dl = glm::length(direction);
  GEOTEXT_ASSERT(dl > 0.0 && std::isfinite(dl), "trace direction must be nonzero and finite");
  TraceResult r;
  SurfacePoint cur = classify(geom, start_in);
  Vec2 d = direction / dl;
  int f = cur.face;
  double remaining = length;
  int exit_only = -1;  // leaving a vertex: only the opposite edge may be crossed
  int entered = -1;    // crossing an edge: never exit through it again
  bool done = false;

  int instant = 0;      // consecutive crossings at zero distance (zero-area faces)

  auto leave_vertex = [&](int face, int corner, double angle) -> Turn {
    const WedgeHit h = turn_around_vertex(geom, face, corner, angle);
    if (h.outcome != Turn::Landed) return h.outcome;
    for (const auto& [hf, hc] : h.hops) r.path.points.push_back(vertex_point(geom, hf, hc));
    f = h.face;
    const int c = h.corner;
    d = rotate(wedge_ray(geom, f, c), h.angle);
    cur = vertex_point(geom, f, c);
    exit_only = (c + 1) % 3;
    entered = -1;
    return Turn::Landed;
  };
  auto stop = [&](Turn why) {
    r.hit_boundary = why == Turn::Boundary;
    r.hit_degenerate_face = why == Turn::Degenerate;
  };

  // Start: find the face the initial direction points into.
  if (cur.kind == SurfacePointKind::Vertex) {
    const Turn t = leave_vertex(f, cur.element, wedge_angle(geom, f, cur.element, d));
    if (t != Turn::Landed) {
      if (length > 0.0) stop(t);
      done = true;
    }
  } else if (cur.kind == SurfacePointKind::Edge) {
    const auto& l = geom.layout[f];
    const Vec2 e = l[(cur.element + 1) % 3] - l[cur.element];
    // A zero-area face is left at once; a direction along it runs along its edge in the
    // face beside it.
    const double into = glm::dot(d, perp(e));
    if ((into < 0.0 || (into == 0.0 && geom.face_degenerate[f])) && length > 0.0) {
      const int g = geom.neighbor[f][cur.element];
      if (g < 0) {
        r.hit_boundary = true;
        done = true;
      } else {
        const int k = geom.neighbor_slot[f][cur.element];
        d = unfold_direction(geom, f, cur.element, g, k, d);
        cur = point_in_face(geom, g, cur);
        f = g;
        entered = k;
      }
    } else {
      entered = cur.element;
    }
  }
  r.path.points.push_back(cur);

  while (!done && remaining > 0.0) {
    if (r.steps >= options.max_steps) {
      r.hit_step_limit = true;
      break;
    }
    const auto& l = geom.layout[f];
    const Vec2 q = layout_position(geom, cur);
    // Exit edge: smallest positive time to reach an edge line we move towards. In a zero-area
    // face every edge line passes through q and is reached at once: the edge whose span
    // holds the hit point is the one crossed.
    int best = -1;
    double best_t = 0.0, best_out = 0.0;
    for (int e = 0; e < 3; ++e) {
      if (e == entered || (exit_only >= 0 && e != exit_only)) continue;
      const Vec2 E = l[(e + 1) % 3] - l[e];
      const double el = glm::length(E);
      if (!(el > 0.0)) continue;
      const Vec2 nrm = perp(E) / el;
      const double rate = glm::dot(d, nrm);
      if (!(rate < 0.0)) continue;
      const double h = std::max(0.0, glm::dot(q - l[e], nrm));
      const double t = h / -rate;
      const double s = glm::dot(q + t * d - l[e], E) / (el * el);
      const double out = el * std::max({0.0, -s, s - 1.0});  // distance beyond the edge's ends
      if (best < 0 || t < best_t || (t == best_t && out < best_out)) {
        best = e;
        best_t = t;
        best_out = out;
      }
    }
    // No edge ahead: the direction runs along a zero-area face (or every edge of the face
    // has zero length). Reported, never a silent stop.
    if (best < 0 || (best_t == 0.0 && ++instant > kMaxInstantCrossings)) {
      stop(Turn::Degenerate);
      break;
    }
    if (best_t > 0.0) instant = 0;
    if (remaining <= best_t) {
      SurfacePoint end;
      end.face = f;
      end.bary = bary_from_layout(geom, f, q + remaining * d);
      cur = classify(geom, end);
      r.path.points.push_back(cur);
      remaining = 0.0;
      break;
    }
    remaining -= best_t;
    ++r.steps;
    const Vec2 hit = q + best_t * d;
    const Vec2 E = l[(best + 1) % 3] - l[best];
    const double s = glm::dot(hit - l[best], E) / glm::dot(E, E);
    const SurfacePoint ep = edge_point(geom, f, best, s);
    if (ep.kind == SurfacePointKind::Vertex) {
      // Polthier & Schmies: leave with Theta_v / 2 on each side. Measured CCW from the
      // incoming ray (pointing back along the path), from this face's wedge ray. That ray
      // may lie just outside this face's wedge when the path entered the face within a few
      // snap tolerances of the vertex; it then belongs to the wedge beside, and the turn
      // counts from there (clamping it into this wedge bent such paths by that angle).
      // Coincident vertices count as the one point they are (cone_angle, fan_step).
      const Cone cone = cone_angle(geom, f, ep.element);
      const double back = wedge_angle(geom, f, ep.element, -d);
      const Turn t = cone.outcome == Turn::Landed
                         ? leave_vertex(f, ep.element, back + 0.5 * cone.angle)
                         : cone.outcome;
      if (t != Turn::Landed) {
        cur = ep;
        stop(t);
        r.path.points.push_back(cur);
        break;
      }
      r.path.points.push_back(cur);
      continue;
    }
    const int g = geom.neighbor[f][best];
    if (g < 0) {
      cur = ep;
      r.hit_boundary = true;
      r.path.points.push_back(cur);
      break;
    }
    const int k = geom.neighbor_slot[f][best];
    d = glm::normalize(unfold_direction(geom, f, best, g, k, d));
    cur = point_in_face(geom, g, ep);
    f = g;
    entered = k;
    exit_only = -1;
    r.path.points.push_back(cur);
  }
  r.end = cur;
  r.end_direction = d;
  r.end_direction_world = to_world(geom, f, d);
  r.remaining_length = remaining;
  r.length_traced = length - remaining;
  return r;
}

}  // namespace geotext
