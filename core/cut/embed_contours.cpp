// Overlay construction for cutting (see the header). The base mesh is only read.
#include "core/cut/embed_contours.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/errors.h"
#include "core/base/index_map.h"
#include "core/cut/triangulate_face_cdt.h"

namespace geotext {
namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

// Faces whose height over their longest edge is below this fraction of it are cut in a
// parameter chart (see cut_face).
constexpr double kThinChart = 1e-6;

struct Chord {
  int a, b, contour;
};
struct AlongEdge {
  int edge, a, b, contour;
};

struct Builder {
  Builder(const Mesh& m, CutOverlay& o, double snap_relative) : mesh(m), out(o), snap(snap_relative) {}
  const Mesh& mesh;
  CutOverlay& out;
  double snap;
  // The overlay vertices inside each base edge and each base face, in the order they were
  // made: lists threaded through next_node from a head per edge or face (index maps, not a
  // vector per key: a glyph group cuts a few hundred faces).
  IndexMap edge_head, face_head;
  std::vector<int> next_node;                  // per overlay vertex: the next on its edge or face
  std::vector<std::pair<int, Chord>> chords;   // (base face, chord inside it), sorted by face before cutting
  std::vector<AlongEdge> along;
  // Scratch reused from face to face.
  std::vector<int> faces_a, faces_b, loop, interior, list, local_to_overlay;
  std::vector<std::pair<int, Vec2>> chart;     // overlay vertex -> its place in the face's chart

  // Appends the new overlay vertex `id` to the list starting at `head` (-1: empty).
  void append(int& head, int id) {
    if (next_node.size() <= static_cast<size_t>(id)) next_node.resize(id + 1, -1);
    next_node[id] = -1;
    if (head < 0) {
      head = id;
      return;
    }
    int last = head;
    while (next_node[last] >= 0) last = next_node[last];
    next_node[last] = id;
  }
  // The overlay vertices of the list starting at `head`, into `into` (cleared first).
  void gather(int head, std::vector<int>& into) const {
    into.clear();
    for (int id = head; id >= 0; id = next_node[id]) into.push_back(id);
  }

  double edge_length(int e) const {
    auto h = mesh.halfedge_handle(EdgeHandle(e), 0);
    return glm::length(to_glm(mesh.point(mesh.to_vertex_handle(h))) -
                       to_glm(mesh.point(mesh.from_vertex_handle(h))));
  }

  int edge_node(int e, double t, double tol) {
    const int head = edge_head.find(e);
    double len = edge_length(e);
    for (int id = head; id >= 0; id = next_node[id])
      if (std::abs(out.vertices[id].t - t) * len <= tol) return id;
    auto h = mesh.halfedge_handle(EdgeHandle(e), 0);
    Vec3 p0 = to_glm(mesh.point(mesh.from_vertex_handle(h)));
    Vec3 p1 = to_glm(mesh.point(mesh.to_vertex_handle(h)));
    CutVertex v;
    v.kind = CutVertexKind::Edge;
    v.edge = e;
    v.t = t;
    v.position = p0 + t * (p1 - p0);
    out.vertices.push_back(v);
    const int id = static_cast<int>(out.vertices.size()) - 1;
    append(*edge_head.emplace(e, -1).first, id);
    return id;
  }

  int face_node(int f, Vec3 bary, const Vec3& pos, double tol) {
    for (int id = face_head.find(f); id >= 0; id = next_node[id])
      if (glm::length(out.vertices[id].position - pos) <= tol) return id;
    CutVertex v;
    v.kind = CutVertexKind::Face;
    v.face = f;
    v.bary = bary;
    v.position = pos;
    out.vertices.push_back(v);
    const int id = static_cast<int>(out.vertices.size()) - 1;
    append(*face_head.emplace(f, -1).first, id);
    return id;
  }

  // Classifies one contour point (length-based snapping) and returns its overlay vertex.
  int node_of(const SurfacePoint& sp, int glyph, size_t index) {
    auto bad = [&](const std::string& why) {
      return InputError("cutting: outline point " + std::to_string(index) + " of glyph " +
                        std::to_string(glyph) + " " + why);
    };
    if (sp.face < 0 || sp.face >= static_cast<int>(mesh.n_faces()))
      throw bad("names face " + std::to_string(sp.face) + ", which the mesh does not have");
    if (!std::isfinite(sp.bary.x) || !std::isfinite(sp.bary.y) || !std::isfinite(sp.bary.z))
      throw bad("has non-finite barycentric coordinates");
    double sum = sp.bary.x + sp.bary.y + sp.bary.z;
    if (std::abs(sum - 1.0) > 1e-6 || std::min({sp.bary.x, sp.bary.y, sp.bary.z}) < -1e-6)
      throw bad("has barycentric coordinates outside its face");
    Vec3 b = glm::max(sp.bary, Vec3(0.0)) / std::max(sum, 1e-300);
    FaceHandle fh(sp.face);
    auto c = face_corners(mesh, fh);
    Vec3 P[3] = {point(mesh, c[0]), point(mesh, c[1]), point(mesh, c[2])};
    double longest = std::max({glm::length(P[1] - P[0]), glm::length(P[2] - P[1]),
                               glm::length(P[0] - P[2])});
    double tol = snap * longest;
    Vec3 pos = b.x * P[0] + b.y * P[1] + b.z * P[2];
    ++out.stats.contour_points;

    int corner = -1;
    if (sp.kind == SurfacePointKind::Vertex && sp.element >= 0 && sp.element < 3) corner = sp.element;
    for (int i = 0; i < 3 && corner < 0; ++i)
      if (glm::length(pos - P[i]) <= tol) corner = i;
    if (corner >= 0) {
      ++out.stats.snapped_to_vertex;
      return overlay_vertex_of_base(out, mesh, c[corner]);
    }
    // The point's own edge first: a zero-area face has edges that overlap in space, and a
    // point on one of them is also within the tolerance of another, whose other face is
    // not where the outline goes.
    const int own = sp.kind == SurfacePointKind::Edge && sp.element >= 0 && sp.element < 3 ? sp.element : 0;
    for (int k = 0; k < 3; ++k) {
      const int slot = (own + k) % 3;
      Vec3 a = P[slot], e = P[(slot + 1) % 3] - a;
      if (!(glm::dot(e, e) > 0.0)) continue;  // coincident corners: their points snapped above
      double s = glm::clamp(glm::dot(pos - a, e) / glm::dot(e, e), 0.0, 1.0);
      bool on = sp.kind == SurfacePointKind::Edge && sp.element == slot;
      if (on) {
        double w0 = b[slot], w1 = b[(slot + 1) % 3];
        s = w0 + w1 > 0 ? w1 / (w0 + w1) : 0.5;
      }
      if (!on && glm::length(a + s * e - pos) > tol) continue;
      double len = glm::length(e);
      if (s * len <= tol) return ++out.stats.snapped_to_vertex, overlay_vertex_of_base(out, mesh, c[slot]);
      if ((1 - s) * len <= tol)
        return ++out.stats.snapped_to_vertex, overlay_vertex_of_base(out, mesh, c[(slot + 1) % 3]);
      HalfedgeHandle h = face_edge_halfedge(mesh, fh, slot);
      EdgeHandle eh = mesh.edge_handle(h);
      double t = mesh.halfedge_handle(eh, 0) == h ? s : 1 - s;
      ++out.stats.snapped_to_edge;
      return edge_node(eh.idx(), t, tol);
    }
    return face_node(sp.face, b, pos, tol);
  }

  // The base faces around overlay vertex `node`, sorted, into `fs`.
  void faces_of(int node, std::vector<int>& fs) const {
    const CutVertex& v = out.vertices[node];
    fs.clear();
    if (v.kind == CutVertexKind::Vertex) {
      for (auto f : mesh.vf_range(VertexHandle(v.base_vertex))) fs.push_back(f.idx());
    } else if (v.kind == CutVertexKind::Edge) {
      for (int i = 0; i < 2; ++i) {
        auto f = mesh.face_handle(mesh.halfedge_handle(EdgeHandle(v.edge), i));
        if (f.is_valid()) fs.push_back(f.idx());
      }
    } else {
      fs.push_back(v.face);
    }
    std::sort(fs.begin(), fs.end());
  }

  // The base edge both overlay vertices lie on, or -1.
  int common_edge(int a, int b) const {
    const CutVertex& va = out.vertices[a];
    const CutVertex& vb = out.vertices[b];
    auto ends = [&](int e) {
      auto h = mesh.halfedge_handle(EdgeHandle(e), 0);
      return std::pair{mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx()};
    };
    using K = CutVertexKind;
    if (va.kind == K::Edge && vb.kind == K::Edge) return va.edge == vb.edge ? va.edge : -1;
    if (va.kind == K::Vertex && vb.kind == K::Vertex) {
      auto h = mesh.find_halfedge(VertexHandle(va.base_vertex), VertexHandle(vb.base_vertex));
      return h.is_valid() ? mesh.edge_handle(h).idx() : -1;
    }
    if (va.kind == K::Face || vb.kind == K::Face) return -1;
    const CutVertex& ev = va.kind == K::Edge ? va : vb;
    const CutVertex& vv = va.kind == K::Edge ? vb : va;
    auto [p, q] = ends(ev.edge);
    return (p == vv.base_vertex || q == vv.base_vertex) ? ev.edge : -1;
  }

  void add_piece(int a, int b, int contour, int glyph, size_t index) {
    if (a == b) return;
    int e = common_edge(a, b);
    if (e >= 0) {
      along.push_back({e, a, b, contour});
      return;
    }
    faces_of(a, faces_a);
    faces_of(b, faces_b);
    // The first face both lie on.
    auto ia = faces_a.begin(), ib = faces_b.begin();
    while (ia != faces_a.end() && ib != faces_b.end() && *ia != *ib) (*ia < *ib ? ia : ib)++;
    if (ia == faces_a.end() || ib == faces_b.end())
      throw InputError("cutting: outline points " + std::to_string(index) + " and " +
                       std::to_string(index + 1) + " of glyph " + std::to_string(glyph) +
                       " share no face (the outline must cross every edge explicitly)");
    chords.push_back({*ia, {a, b, contour}});
  }

  // Parameter of an overlay vertex along base edge e (0 at from_vertex(halfedge(e, 0))).
  double t_on_edge(int node, int e) const {
    const CutVertex& v = out.vertices[node];
    if (v.kind == CutVertexKind::Edge) return v.t;
    auto h = mesh.halfedge_handle(EdgeHandle(e), 0);
    return mesh.from_vertex_handle(h).idx() == v.base_vertex ? 0.0 : 1.0;
  }

  // Overlay vertices along base edge e, ordered from corner `from` to the other end, into
  // `nodes` (cleared first).
  void nodes_along(int e, int from, std::vector<int>& nodes) {
    auto h = mesh.halfedge_handle(EdgeHandle(e), 0);
    int v0 = mesh.from_vertex_handle(h).idx(), v1 = mesh.to_vertex_handle(h).idx();
    nodes.clear();
    nodes.push_back(overlay_vertex_of_base(out, mesh, v0));
    for (int id = edge_head.find(e); id >= 0; id = next_node[id]) nodes.push_back(id);
    std::sort(nodes.begin() + 1, nodes.end(),
              [&](int x, int y) { return out.vertices[x].t < out.vertices[y].t; });
    nodes.push_back(overlay_vertex_of_base(out, mesh, v1));
    if (from != v0) std::reverse(nodes.begin(), nodes.end());
  }

  void split_along_edges() {
    for (const auto& p : along) {
      nodes_along(p.edge, -1, list);  // from v1 reversed is irrelevant: search both ends
      auto ia = std::find(list.begin(), list.end(), p.a) - list.begin();
      auto ib = std::find(list.begin(), list.end(), p.b) - list.begin();
      GEOTEXT_ASSERT(ia < static_cast<long>(list.size()) && ib < static_cast<long>(list.size()),
                     "embed_contours: an edge piece lost its end points");
      int step = ib > ia ? 1 : -1;
      for (auto i = ia; i != ib; i += step) out.segments.push_back({list[i], list[i + step], p.contour});
    }
  }

  void cut_face(int f);
};

double min_angle(const Vec2& a, const Vec2& b, const Vec2& c) {
  auto ang = [](Vec2 p, Vec2 q, Vec2 r) {
    Vec2 u = q - p, v = r - p;
    return std::atan2(std::abs(u.x * v.y - u.y * v.x), glm::dot(u, v));
  };
  return std::min({ang(a, b, c), ang(b, c, a), ang(c, a, b)});
}

void Builder::cut_face(int f) {
  FaceHandle fh(f);
  auto c = face_corners(mesh, fh);
  Vec3 P[3] = {point(mesh, c[0]), point(mesh, c[1]), point(mesh, c[2])};
  // The face's own chart: corner 0 at the origin, corner 1 on +x, corner 2 above (CCW).
  // A face too thin for one (zero area: collinear or coincident corners; or a needle whose
  // height is below kThinChart of its longest edge, where chart coordinates would be mostly
  // rounding) is cut in an equilateral parameter triangle instead. Every overlay position
  // comes from barycentrics or edge parameters, and the affine map between the two charts
  // keeps which points lie on which chords and where chords cross; only the triangles'
  // shapes differ (and on a zero-area face they all have zero area anyway).
  Vec2 Q[3];
  const double l01 = glm::length(P[1] - P[0]);
  const double longest = std::max({l01, glm::length(P[2] - P[1]), glm::length(P[0] - P[2])});
  const Vec3 cr = glm::cross(P[1] - P[0], P[2] - P[0]);
  if (glm::length(cr) > kThinChart * longest * longest) {
    Vec3 ex = (P[1] - P[0]) / l01;
    Vec3 nrm = glm::normalize(cr);
    Vec3 ey = glm::cross(nrm, ex);
    Q[0] = {0, 0};
    Q[1] = {l01, 0};
    Q[2] = {glm::dot(P[2] - P[0], ex), glm::dot(P[2] - P[0], ey)};
  } else {
    Q[0] = {0, 0};
    Q[1] = {1, 0};
    Q[2] = {0.5, 0.5 * std::sqrt(3.0)};
  }

  // The outline of the face: corners and the vertices on its edges, CCW.
  loop.clear();
  chart.clear();
  for (int slot = 0; slot < 3; ++slot) {
    HalfedgeHandle h = face_edge_halfedge(mesh, fh, slot);
    nodes_along(mesh.edge_handle(h).idx(), c[slot], list);
    int e = mesh.edge_handle(h).idx();
    for (size_t i = 0; i + 1 < list.size(); ++i) {
      double t = t_on_edge(list[i], e);
      double s = mesh.halfedge_handle(EdgeHandle(e), 0) == h ? t : 1 - t;
      Vec2 q = Q[slot] + s * (Q[(slot + 1) % 3] - Q[slot]);
      if (i == 0) q = Q[slot];
      loop.push_back(list[i]);
      chart.push_back({list[i], q});
    }
  }
  gather(face_head.find(f), interior);
  for (int id : interior) {
    const Vec3& b = out.vertices[id].bary;
    chart.push_back({id, b.x * Q[0] + b.y * Q[1] + b.z * Q[2]});
  }
  // A dozen entries at most: a scan beats a map.
  auto chart_at = [&](int id) {
    for (const auto& [v, q] : chart)
      if (v == id) return q;
    GEOTEXT_ASSERT(false, "embed_contours: a chord ends off the face");
    return Vec2(0.0);
  };
  const auto first_chord = std::lower_bound(chords.begin(), chords.end(), f,
                                            [](const std::pair<int, Chord>& x, int face) { return x.first < face; });
  std::vector<Chord> cs;
  for (auto it = first_chord; it != chords.end() && it->first == f; ++it) cs.push_back(it->second);

  auto emit = [&](int a, int b, int d) { out.triangles.push_back({{a, b, d}, f}); };

  // Fast path: one chord between two outline points and nothing else on the outline.
  if (interior.empty() && cs.size() == 1 && static_cast<int>(loop.size()) <= 5) {
    const Chord& ch = cs[0];
    auto ia = std::find(loop.begin(), loop.end(), ch.a) - loop.begin();
    auto ib = std::find(loop.begin(), loop.end(), ch.b) - loop.begin();
    int n = static_cast<int>(loop.size());
    bool all_used = true;
    for (int i = 0; i < n; ++i) {
      bool corner = out.vertices[loop[i]].kind == CutVertexKind::Vertex;
      if (!corner && i != ia && i != ib) all_used = false;
    }
    if (ia < n && ib < n && all_used) {
      for (auto [from, to] : {std::pair{ia, ib}, std::pair{ib, ia}}) {
        std::vector<int> poly;
        for (auto i = from;; i = (i + 1) % n) {
          poly.push_back(loop[i]);
          if (i == to) break;
        }
        if (poly.size() == 3) {
          emit(poly[0], poly[1], poly[2]);
        } else {
          GEOTEXT_ASSERT(poly.size() == 4, "embed_contours: fast path expects a quad");
          auto q = [&](int i) { return chart_at(poly[i]); };
          double d02 = std::min(min_angle(q(0), q(1), q(2)), min_angle(q(0), q(2), q(3)));
          double d13 = std::min(min_angle(q(0), q(1), q(3)), min_angle(q(1), q(2), q(3)));
          if (d02 >= d13) {
            emit(poly[0], poly[1], poly[2]);
            emit(poly[0], poly[2], poly[3]);
          } else {
            emit(poly[0], poly[1], poly[3]);
            emit(poly[1], poly[2], poly[3]);
          }
        }
      }
      out.segments.push_back({ch.a, ch.b, ch.contour});
      ++out.stats.fast_path_faces;
      return;
    }
  }

  // General case: constrained Delaunay triangulation in the face's chart.
  FaceTriangulationInput in;
  local_to_overlay.clear();
  auto add = [&](int id) {
    const auto it = std::find(local_to_overlay.begin(), local_to_overlay.end(), id);
    if (it != local_to_overlay.end()) return static_cast<int>(it - local_to_overlay.begin());
    in.points.push_back(chart_at(id));
    local_to_overlay.push_back(id);
    return static_cast<int>(local_to_overlay.size()) - 1;
  };
  for (int id : loop) in.boundary.push_back(add(id));
  for (int id : interior) add(id);
  for (const auto& ch : cs) in.constraints.push_back({add(ch.a), add(ch.b)});
  FaceTriangulation tri = triangulate_face_cdt(in);
  for (size_t i = local_to_overlay.size(); i < tri.points.size(); ++i) {
    // A crossing of two chords: a new vertex inside the face, barycentrics from the chart.
    Vec2 p = tri.points[i];
    double det = (Q[1].x - Q[0].x) * (Q[2].y - Q[0].y) - (Q[2].x - Q[0].x) * (Q[1].y - Q[0].y);
    double b1 = ((p.x - Q[0].x) * (Q[2].y - Q[0].y) - (Q[2].x - Q[0].x) * (p.y - Q[0].y)) / det;
    double b2 = ((Q[1].x - Q[0].x) * (p.y - Q[0].y) - (p.x - Q[0].x) * (Q[1].y - Q[0].y)) / det;
    CutVertex v;
    v.kind = CutVertexKind::Face;
    v.face = f;
    v.bary = {1 - b1 - b2, b1, b2};
    v.position = v.bary.x * P[0] + v.bary.y * P[1] + v.bary.z * P[2];
    out.vertices.push_back(v);
    local_to_overlay.push_back(static_cast<int>(out.vertices.size()) - 1);
    ++out.stats.crossing_points;
  }
  for (const auto& t : tri.triangles)
    emit(local_to_overlay[t[0]], local_to_overlay[t[1]], local_to_overlay[t[2]]);
  for (const auto& piece : tri.subsegments) {
    for (int k : piece.constraints) {
      int a = local_to_overlay[piece.a], b = local_to_overlay[piece.b];
      const Chord& ch = cs[k >= 0 ? k : -1 - k];
      if (k >= 0)
        out.segments.push_back({a, b, ch.contour});
      else
        out.segments.push_back({b, a, ch.contour});
    }
  }
  ++out.stats.cdt_faces;
}

}  // namespace

int vertex_of_base(IndexMap& vertex_of_base, std::vector<CutVertex>& vertices, const Mesh& mesh, int v) {
  const auto [at, fresh] = vertex_of_base.emplace(v, static_cast<int>(vertices.size()));
  const int index = *at;
  if (fresh) {
    CutVertex cv;
    cv.kind = CutVertexKind::Vertex;
    cv.base_vertex = v;
    cv.position = point(mesh, v);
    vertices.push_back(cv);
  }
  return index;
}

CutOverlay embed_contours(const Mesh& mesh, const std::vector<const MappedContour*>& contours,
                          const CutOptions& opt) {
  CutOverlay out;
  out.contour_count = static_cast<int>(contours.size());
  Builder b(mesh, out, opt.snap_relative);
  for (size_t k = 0; k < contours.size(); ++k) {
    const auto& pts = contours[k]->path.points;
    if (pts.size() < 3)
      throw InputError("cutting: a contour of glyph " + std::to_string(contours[k]->glyph) +
                       " has fewer than 3 points");
    std::vector<int> nodes;
    for (size_t i = 0; i < pts.size(); ++i) nodes.push_back(b.node_of(pts[i], contours[k]->glyph, i));
    for (size_t i = 0; i < nodes.size(); ++i)
      b.add_piece(nodes[i], nodes[(i + 1) % nodes.size()], static_cast<int>(k),
                  contours[k]->glyph, i);
  }
  // Each face's chords in the order they were found.
  std::stable_sort(b.chords.begin(), b.chords.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<int>& touched = out.touched_faces;
  for (const auto& [f, chord] : b.chords) touched.push_back(f);
  b.face_head.for_each([&](int f, int) { touched.push_back(f); });
  b.edge_head.for_each([&](int e, int) {
    for (int i = 0; i < 2; ++i) {
      auto fh = mesh.face_handle(mesh.halfedge_handle(EdgeHandle(e), i));
      if (fh.is_valid()) touched.push_back(fh.idx());
    }
  });
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  b.split_along_edges();
  for (int f : touched) b.cut_face(f);
  out.stats.faces_cut = static_cast<int>(touched.size());
  return out;
}

}  // namespace geotext
