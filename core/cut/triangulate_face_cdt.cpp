// The CGAL wrapper for per-face constrained triangulation (see the header).
#include "core/cut/triangulate_face_cdt.h"

#include <deque>
#include <map>
#include <set>
#include <unordered_map>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "core/base/errors.h"

namespace geotext {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact predicates; the crossing points of two chords are constructed in double, which is
// all the overlay needs (they become new vertices inside the face).
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Ctp = CGAL::Constrained_triangulation_plus_2<Cdt>;
using VH = Ctp::Vertex_handle;

// Without crossings: a plain constrained Delaunay triangulation that refuses any constraint
// meeting another anywhere but at a shared end (CGAL throws), with a flag per face for the
// flood. No constraint hierarchy is kept: each chord stays one edge, which is checked.
using FlatFb = CGAL::Constrained_triangulation_face_base_2<K, CGAL::Triangulation_face_base_with_info_2<char, K>>;
using FlatTds = CGAL::Triangulation_data_structure_2<Vb, FlatFb>;
using FlatCdt = CGAL::Constrained_Delaunay_triangulation_2<K, FlatTds, CGAL::No_constraint_intersection_tag>;

}  // namespace

std::optional<FaceTriangulation> triangulate_face_without_crossings(const FaceTriangulationInput& in) {
  FlatCdt cdt;
  std::vector<FlatCdt::Vertex_handle> handles(in.points.size());
  for (size_t i = 0; i < in.points.size(); ++i) {
    handles[i] = cdt.insert(K::Point_2(in.points[i].x, in.points[i].y));
    GEOTEXT_ASSERT(cdt.number_of_vertices() == i + 1,
                   "triangulate_face_cdt: two input points coincide (snapping failed)");
    handles[i]->info() = static_cast<int>(i);
  }
  // The outline's pieces: `next_on_outline[a] == b` for each piece a -> b.
  std::vector<int> next_on_outline(in.points.size(), -1);
  const size_t nb = in.boundary.size();
  for (size_t i = 0; i < nb; ++i) next_on_outline[in.boundary[i]] = in.boundary[(i + 1) % nb];
  try {
    for (size_t i = 0; i < nb; ++i) cdt.insert_constraint(handles[in.boundary[i]], handles[in.boundary[(i + 1) % nb]]);
    for (const auto& [a, b] : in.constraints) cdt.insert_constraint(handles[a], handles[b]);
  } catch (const FlatCdt::Intersection_of_constraints_exception&) {
    return std::nullopt;  // two constraints cross, overlap, or one runs through a point
  }
  for (size_t i = 0; i < nb; ++i)
    if (!cdt.is_edge(handles[in.boundary[i]], handles[in.boundary[(i + 1) % nb]])) return std::nullopt;
  for (const auto& [a, b] : in.constraints)
    if (!cdt.is_edge(handles[a], handles[b])) return std::nullopt;

  FaceTriangulation out;
  out.points = in.points;
  for (size_t k = 0; k < in.constraints.size(); ++k)
    out.subsegments.push_back({in.constraints[k][0], in.constraints[k][1], {static_cast<int>(k)}});
  // Faces inside the outline: flood from the infinite face, stopping at outline edges.
  auto on_outline = [&](FlatCdt::Vertex_handle va, FlatCdt::Vertex_handle vb) {
    if (cdt.is_infinite(va) || cdt.is_infinite(vb)) return false;
    return next_on_outline[va->info()] == vb->info() || next_on_outline[vb->info()] == va->info();
  };
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = 0;
  std::vector<FlatCdt::Face_handle> stack{cdt.infinite_face()};
  cdt.infinite_face()->info() = 1;
  while (!stack.empty()) {
    const FlatCdt::Face_handle f = stack.back();
    stack.pop_back();
    for (int i = 0; i < 3; ++i) {
      const FlatCdt::Face_handle g = f->neighbor(i);
      if (g->info() || on_outline(f->vertex(FlatCdt::cw(i)), f->vertex(FlatCdt::ccw(i)))) continue;
      g->info() = 1;
      stack.push_back(g);
    }
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (!f->info()) out.triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return out;
}

FaceTriangulation triangulate_face_with_crossings(const FaceTriangulationInput& in) {
  Ctp cdt;
  std::vector<VH> handles(in.points.size());
  for (size_t i = 0; i < in.points.size(); ++i) {
    handles[i] = cdt.insert(K::Point_2(in.points[i].x, in.points[i].y));
    GEOTEXT_ASSERT(cdt.number_of_vertices() == i + 1,
                   "triangulate_face_cdt: two input points coincide (snapping failed)");
    handles[i]->info() = static_cast<int>(i);
  }
  std::set<VH> known(handles.begin(), handles.end());

  // Constraint ids: boundary pieces map to -1, chord k maps to k.
  std::map<Ctp::Constraint_id, int> chord_of;
  std::set<std::pair<int, int>> boundary_pairs;
  for (size_t i = 0; i < in.boundary.size(); ++i) {
    int a = in.boundary[i], b = in.boundary[(i + 1) % in.boundary.size()];
    cdt.insert_constraint(handles[a], handles[b]);
  }
  for (size_t k = 0; k < in.constraints.size(); ++k) {
    auto [a, b] = in.constraints[k];
    chord_of[cdt.insert_constraint(handles[a], handles[b])] = static_cast<int>(k);
  }

  FaceTriangulation out;
  out.points = in.points;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (known.count(VH(v))) continue;
    v->info() = static_cast<int>(out.points.size());  // a chord crossing made this vertex
    out.points.push_back({v->point().x(), v->point().y()});
  }

  // A subconstraint is on the outline when one of its enclosing constraints is not a chord.
  std::set<std::pair<int, int>> outline_edges;
  for (auto sc = cdt.subconstraints_begin(); sc != cdt.subconstraints_end(); ++sc) {
    VH va = sc->first.first, vb = sc->first.second;
    FaceSubsegment piece{va->info(), vb->info(), {}};
    bool on_outline = false;
    for (auto ctx = cdt.contexts_begin(va, vb); ctx != cdt.contexts_end(va, vb); ++ctx) {
      auto it = chord_of.find(ctx->id());
      if (it == chord_of.end()) {
        on_outline = true;
        continue;
      }
      auto [ca, cb] = in.constraints[it->second];
      Vec2 dir = in.points[cb] - in.points[ca];
      Vec2 piece_dir = out.points[piece.b] - out.points[piece.a];
      // Each piece is stored a -> b along its first chord; reversed chords are recorded as
      // a negative entry (-1 - k) so the caller can sign the crossing.
      piece.constraints.push_back(glm::dot(dir, piece_dir) >= 0 ? it->second : -1 - it->second);
    }
    if (on_outline) {
      outline_edges.insert({std::min(piece.a, piece.b), std::max(piece.a, piece.b)});
    }
    if (!piece.constraints.empty()) out.subsegments.push_back(std::move(piece));
  }

  // Faces inside the outline: flood from the infinite face, stopping at outline edges.
  std::unordered_map<Ctp::Face_handle, bool> outside;
  std::deque<Ctp::Face_handle> queue{cdt.infinite_face()};
  outside[cdt.infinite_face()] = true;
  while (!queue.empty()) {
    auto f = queue.front();
    queue.pop_front();
    for (int i = 0; i < 3; ++i) {
      auto g = f->neighbor(i);
      if (outside.count(g)) continue;
      VH va = f->vertex(Ctp::cw(i)), vb = f->vertex(Ctp::ccw(i));
      bool blocked = !cdt.is_infinite(va) && !cdt.is_infinite(vb) &&
                     outline_edges.count({std::min(va->info(), vb->info()),
                                          std::max(va->info(), vb->info())});
      if (blocked) continue;
      outside[g] = true;
      queue.push_back(g);
    }
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (outside.count(f)) continue;
    out.triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  }
  return out;
}

FaceTriangulation triangulate_face_cdt(const FaceTriangulationInput& in) {
  if (auto simple = triangulate_face_without_crossings(in)) return std::move(*simple);
  return triangulate_face_with_crossings(in);
}

}  // namespace geotext
