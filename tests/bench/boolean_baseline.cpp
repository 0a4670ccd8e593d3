#include "tests/bench/boolean_baseline.h"

#include <chrono>
#include <cmath>
#include <map>
#include <vector>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/boost/graph/helpers.h>

#include "core/base/errors.h"
#include "core/base/timing.h"

namespace geotext::bench {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = BaselineKernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;  // index into the solid, -1 unset
using Fb = CGAL::Constrained_triangulation_face_base_2<
    K, CGAL::Triangulation_face_base_with_info_2<bool, K>>;      // info: inside the fill
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact predicates; crossing constraints (overlapping contours) get constructed points.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// One closed polyline per contour, em units, first point not repeated at the end.
using Polyline = std::vector<Vec2>;

Vec2 eval_segment(const Segment& s, double t) {
  const double u = 1 - t;
  if (s.kind == SegmentKind::Quadratic) return u * u * s.p[0] + 2 * u * t * s.p[1] + t * t * s.p[2];
  return u * u * u * s.p[0] + 3 * u * u * t * s.p[1] + 3 * u * t * t * s.p[2] + t * t * t * s.p[3];
}

std::vector<Polyline> flatten_glyph(const ShapedGlyph& glyph, int samples) {
  std::vector<Polyline> out;
  for (const Contour& contour : glyph.outline.contours) {
    Polyline line;
    for (const Segment& s : contour.segments) {
      line.push_back(glyph.pen + s.p[0]);
      if (s.kind == SegmentKind::Line) continue;
      for (int k = 1; k < samples; ++k) line.push_back(glyph.pen + eval_segment(s, double(k) / samples));
    }
    if (line.size() >= 3) out.push_back(std::move(line));
  }
  return out;
}

// Winding number of the polylines around p (Sunday's crossing rule, orientation-signed).
int winding_number(const std::vector<Polyline>& lines, Vec2 p) {
  int w = 0;
  for (const Polyline& line : lines) {
    for (size_t i = 0; i < line.size(); ++i) {
      const Vec2 a = line[i], b = line[(i + 1) % line.size()];
      const double side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
      if (a.y <= p.y) {
        if (b.y > p.y && side > 0) ++w;
      } else if (b.y <= p.y && side < 0) {
        --w;
      }
    }
  }
  return w;
}

struct Frame {
  Vec3 origin, t, b, n;  // b = n x t, the glyphs' up direction
};

Frame make_frame(const BooleanBaselineOptions& opt) {
  const Vec3 n = glm::normalize(opt.normal);
  const Vec3 t_raw = opt.tangent - glm::dot(opt.tangent, n) * n;
  if (!std::isfinite(n.x + n.y + n.z) || glm::length(t_raw) < 1e-9)
    throw InputError("boolean baseline: the normal and tangent at the curve start are degenerate or parallel");
  const Vec3 t = glm::normalize(t_raw);
  return {opt.origin, t, glm::cross(n, t), n};
}

}  // namespace

BaselineMesh to_baseline_mesh(const Mesh& mesh) {
  BaselineMesh out;
  out.reserve(BaselineMesh::size_type(mesh.n_vertices()), BaselineMesh::size_type(mesh.n_edges()),
              BaselineMesh::size_type(mesh.n_faces()));
  std::vector<BaselineMesh::Vertex_index> vertex(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    vertex[size_t(v.idx())] = out.add_vertex(K::Point_3(p[0], p[1], p[2]));
  }
  for (auto f : mesh.faces()) {
    const auto c = face_corners(mesh, f);
    out.add_face(vertex[size_t(c[0])], vertex[size_t(c[1])], vertex[size_t(c[2])]);
  }
  return out;
}

TextSolid make_text_solid(const GlyphRun& run, const BooleanBaselineOptions& opt) {
  if (!std::isfinite(opt.depth) || opt.depth == 0)
    throw InputError("boolean baseline: the depth must be finite and non-zero (got " +
                     std::to_string(opt.depth) + ")");
  const Frame frame = make_frame(opt);
  const double sink = opt.sink < 0 ? opt.size : opt.sink;
  // Emboss: from inside the model up to +depth; engrave: from above the surface down to depth.
  const double z_low = opt.depth > 0 ? -sink : opt.depth;
  const double z_high = opt.depth > 0 ? opt.depth : sink;
  auto place = [&](const K::Point_2& p, double z) {
    const Vec3 q = frame.origin + opt.size * (p.x() * frame.t + p.y() * frame.b) + z * frame.n;
    return K::Point_3(q.x, q.y, q.z);
  };

  TextSolid solid;
  auto t0 = Clock::now();
  std::vector<Cdt> cdts;
  for (const ShapedGlyph& glyph : run.glyphs) {
    const std::vector<Polyline> lines = flatten_glyph(glyph, std::max(1, opt.samples));
    if (lines.empty()) continue;
    Cdt& cdt = cdts.emplace_back();
    for (const Polyline& line : lines) {
      std::vector<Cdt::Vertex_handle> vs;
      for (const Vec2& p : line) vs.push_back(cdt.insert(K::Point_2(p.x, p.y)));
      for (size_t i = 0; i < vs.size(); ++i) {
        const auto a = vs[i], b = vs[(i + 1) % vs.size()];
        if (a != b) cdt.insert_constraint(a, b);
      }
    }
    for (auto v : cdt.finite_vertex_handles()) v->info() = -1;
    for (auto f : cdt.all_face_handles()) f->info() = false;
    for (auto f : cdt.finite_face_handles()) {
      const auto c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
      f->info() = winding_number(lines, Vec2(c.x(), c.y())) != 0;
      solid.triangles_2d += f->info() ? 1 : 0;
    }
  }
  solid.outline_ms = ms_since(t0);

  t0 = Clock::now();
  BaselineMesh& m = solid.mesh;
  std::vector<BaselineMesh::Vertex_index> low, high;
  auto index_of = [&](Cdt::Vertex_handle v) {
    if (v->info() < 0) {
      v->info() = int(low.size());
      low.push_back(m.add_vertex(place(v->point(), z_low)));
      high.push_back(m.add_vertex(place(v->point(), z_high)));
    }
    return size_t(v->info());
  };
  bool faces_ok = true;
  auto add = [&](BaselineMesh::Vertex_index a, BaselineMesh::Vertex_index b, BaselineMesh::Vertex_index c) {
    faces_ok = m.add_face(a, b, c) != BaselineMesh::null_face() && faces_ok;
  };
  for (Cdt& cdt : cdts) {
    for (auto f : cdt.finite_face_handles()) {
      if (!f->info()) continue;
      const size_t a = index_of(f->vertex(0)), b = index_of(f->vertex(1)), c = index_of(f->vertex(2));
      add(high[a], high[b], high[c]);  // cap facing +n
      add(low[a], low[c], low[b]);     // cap facing -n
      for (int i = 0; i < 3; ++i) {
        const auto nb = f->neighbor(i);
        if (!cdt.is_infinite(nb) && nb->info()) continue;
        // The edge opposite vertex i, in the face's CCW order: the fill lies on its left.
        const size_t p = index_of(f->vertex(Cdt::ccw(i))), q = index_of(f->vertex(Cdt::cw(i)));
        add(low[p], low[q], high[q]);
        add(low[p], high[q], high[p]);
      }
    }
  }
  solid.closed = faces_ok && CGAL::is_closed(m);
  solid.solid_ms = ms_since(t0);
  return solid;
}

BooleanBaselineResult run_boolean_baseline(BaselineMesh& model, bool model_closed,
                                           const GlyphRun& run,
                                           const BooleanBaselineOptions& opt,
                                           BaselineMesh* output) {
  BooleanBaselineResult r;
  if (!model_closed) {
    r.status = "not closed";
    return r;
  }
  TextSolid solid = make_text_solid(run, opt);
  r.outline_ms = solid.outline_ms;
  r.solid_ms = solid.solid_ms;
  r.solid_faces = long(solid.mesh.number_of_faces());
  if (!solid.closed) {
    r.status = "solid not closed";
    return r;
  }
  const auto t0 = Clock::now();
  bool done = false;
  try {
    const auto np = CGAL::parameters::throw_on_self_intersection(true);
    done = opt.depth > 0 ? PMP::corefine_and_compute_union(model, solid.mesh, model, np, np)
                         : PMP::corefine_and_compute_difference(model, solid.mesh, model, np, np);
  } catch (const PMP::Corefinement::Self_intersection_exception&) {
    r.boolean_ms = ms_since(t0);
    r.status = "self-intersection";
    return r;
  } catch (const std::exception& e) {
    r.boolean_ms = ms_since(t0);
    r.status = std::string("exception: ") + e.what();
    return r;
  }
  r.boolean_ms = ms_since(t0);
  r.total_ms = r.outline_ms + r.solid_ms + r.boolean_ms;
  if (!done) {
    r.status = "boolean failed";
    return r;
  }
  r.output_faces = long(model.number_of_faces());
  r.output_closed = CGAL::is_closed(model);
  r.ok = r.output_closed;
  r.status = r.ok ? "ok" : "output not closed";
  if (output) *output = model;
  return r;
}

}  // namespace geotext::bench
