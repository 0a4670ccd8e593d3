// Text layout along the placement curve; see layout_text.h. Glyphs are processed in visual
// order; each one starts where the shifts of the glyphs before it left it (so the text keeps
// its spacing), may move forward to leave a self-intersection (dynamic mapping, §4.1) and
// then forward again to clear every earlier glyph's box (§4.2).
#include "core/layout/layout_text.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "core/base/errors.h"
#include "core/base/format_number.h"
#include "core/base/timing.h"
#include "core/layout/glyph_box.h"
#include "core/layout/glyph_overlap.h"
#include "core/layout/map_glyph.h"
#include "core/layout/search_shift.h"

namespace geotext {
namespace {

// An outline that turns back by more than ~162 degrees on the surface (cosine below
// kSurfaceTurnback) where the font turns by less than ~143 (kFontTurnback) is a spike of
// the mapping; directions are taken over chords of at least kTurnbackChord x the size.
constexpr double kSurfaceTurnback = -0.95;
constexpr double kFontTurnback = -0.8;
constexpr double kTurnbackChord = 0.005;

struct GlyphState {
  GlyphSkeleton sk;      // em units; y includes the line's offset below the curve
  int line = 0;          // the text line it is on (GlyphRun::lines)
  const CurveParallel* parallel = nullptr;  // that line's baseline; null on the curve itself
  double line_x = 0.0;   // pen x along the line, em units, spacing included
  double base_s = 0.0;   // origin arc length before shifts
  double s = 0.0;        // current origin arc length
  double trim_lo = -std::numeric_limits<double>::infinity();  // box x limits, em, from the origin
  double trim_hi = std::numeric_limits<double>::infinity();
  int em_crossings = 0;  // crossings of the flat outline itself (overlapping contours)
  int em_turnbacks = 0;  // places where the flat outline turns back (sharp corners)
  GlyphMapping map;
  GlyphBox box;
  // Outlines built by the surface fold test at arc length outlines_s (NaN: none), reused
  // when the glyph ends there.
  double outlines_s = std::numeric_limits<double>::quiet_NaN();
  MappedGlyph outlines;
};

// Outlines: each segment's mapped control points joined by a geodesic line or Bézier, one
// closed SurfacePath per contour.
void build_outlines(const MeshGeometry& geom, const GlyphState& g, const LayoutOptions& opt, int glyph_index,
                    MappedGlyph& out) {
  BezierOptions bo;
  bo.sampling = BezierSampling::Uniform;
  bo.samples = opt.samples;
  bo.path = opt.path;
  // Every segment's path is independent of the others: all are found on all cores, then
  // joined in order.
  std::vector<std::pair<size_t, size_t>> segments;  // (contour, segment)
  for (size_t c = 0; c < g.sk.contours.size(); ++c)
    for (size_t i = 0; i < g.sk.contours[c].size(); ++i) segments.push_back({c, i});
  std::vector<std::vector<SurfacePoint>> pieces(segments.size());
  std::vector<uint8_t> failed(segments.size(), 0);
  tbb::parallel_for(size_t{0}, segments.size(), [&](size_t s) {
    const auto& seg = g.sk.contours[segments[s].first][segments[s].second];
    std::array<SurfacePoint, 4> ctrl;
    for (int k = 0; k < seg.count; ++k) ctrl[k] = g.map.points[seg.idx[k]];
    if (seg.kind == SegmentKind::Line) {
      PathResult r = shortest_path(geom, ctrl[0], ctrl[1], opt.path);
      failed[s] = !r.ok;
      pieces[s] = std::move(r.path.points);
    } else {
      BezierResult r = geodesic_bezier(geom, std::span<const SurfacePoint>(ctrl.data(), seg.count), bo);
      failed[s] = !r.ok;
      pieces[s] = std::move(r.path.points);
    }
  });
  size_t s = 0;
  for (size_t c = 0; c < g.sk.contours.size(); ++c) {
    MappedContour mc;
    mc.glyph = glyph_index;
    mc.winding = g.sk.winding[c];
    auto& pts = mc.path.points;
    for (size_t i = 0; i < g.sk.contours[c].size(); ++i, ++s) {
      const std::vector<SurfacePoint>& piece = pieces[s];
      if (failed[s]) out.outline_failed = true;
      for (size_t k = pts.empty() ? 0 : 1; k < piece.size(); ++k) pts.push_back(piece[k]);
    }
    if (pts.size() > 1) pts.pop_back();  // the contour's end is its start
    mc.path.closed = true;
    out.contours.push_back(std::move(mc));
  }
}

}  // namespace

const char* to_string(Mapping m) { return m == Mapping::Static ? "static" : "dynamic"; }
const char* to_string(Align a) { return a == Align::Start ? "start" : a == Align::Center ? "center" : "end"; }

Mapping parse_mapping(const std::string& t) {
  if (t == "static") return Mapping::Static;
  if (t == "dynamic") return Mapping::Dynamic;
  throw InputError("mapping must be 'static' or 'dynamic', got '" + t + "'");
}

Align parse_align(const std::string& t) {
  if (t == "start") return Align::Start;
  if (t == "center" || t == "centre") return Align::Center;
  if (t == "end") return Align::End;
  throw InputError("align must be 'start', 'center' or 'end', got '" + t + "'");
}

MappedText layout_text(const MeshGeometry& geom, const PlacementCurve& curve, const GlyphRun& run,
                       const LayoutOptions& opt, LayoutTimings* timings) {
  const auto t_total = Clock::now();
  LayoutTimings tm;
  if (run.glyphs.empty()) throw InputError("there is no text to lay out");
  if (opt.samples < 1) throw InputError("samples per outline segment must be at least 1, got " + std::to_string(opt.samples));
  if (!opt.fit && !(opt.size > 0)) throw InputError("text size must be positive, got " + format_number(opt.size));
  if (!(opt.start >= 0)) throw InputError("start must be >= 0, got " + format_number(opt.start));
  if (curve.segment_count() < 1 || !(curve.length > 0)) throw InputError("the placement curve has no length");
  if (!(opt.line_spacing > 0)) throw InputError("line spacing must be positive, got " + format_number(opt.line_spacing));
  const double L = curve.length;
  const int n = static_cast<int>(run.glyphs.size());
  const CurveDevelopment dev = develop_curve(geom, curve);

  // The lines: a run shaped from text without newlines (or made by hand) is one line.
  std::vector<TextLine> lines = run.lines;
  if (lines.empty()) lines.push_back({0, n, run.width, run.right_to_left});
  int covered = 0;
  for (const TextLine& l : lines) {
    GEOTEXT_ASSERT(l.first_glyph == covered && l.glyph_count >= 0, "layout_text: lines must cover the glyphs in order");
    covered += l.glyph_count;
  }
  GEOTEXT_ASSERT(covered == n, "layout_text: lines must cover every glyph");
  // Line i's baseline lies i line heights below the curve (against nu), on the curve's parallel.
  const double line_height = (run.line_height > 0 ? run.line_height : run.ascender - run.descender) * opt.line_spacing;
  const int line_count = static_cast<int>(lines.size());
  std::vector<double> line_width(line_count, 0.0), line_y(line_count, 0.0);
  std::vector<GlyphState> gs(n);
  for (int li = 0; li < line_count; ++li) {
    const TextLine& l = lines[li];
    line_y[li] = -li * line_height;
    line_width[li] = l.glyph_count ? l.width + (l.glyph_count - 1) * opt.spacing : 0.0;
    for (int i = 0; i < l.glyph_count; ++i) {
      const int k = l.first_glyph + i;
      GlyphState& g = gs[k];
      g.sk = make_glyph_skeleton(run.glyphs[k]);
      for (Vec2& p : g.sk.em) p.y += line_y[li];
      g.sk.min.y += line_y[li];
      g.sk.max.y += line_y[li];
      g.line = li;
      g.line_x = run.glyphs[k].pen.x + i * opt.spacing;
      line_width[li] = std::max(line_width[li], g.line_x + run.glyphs[k].advance.x);
    }
  }
  const double width_em = *std::max_element(line_width.begin(), line_width.end());
  if (!(width_em > 0)) throw InputError("the text has no width (every glyph has zero advance)");

  // Further lines lie on parallels of the curve, measured by its turning (develop_curve.h):
  // over [a, b] a parallel is (b - a) - y * scale * (turning(b) - turning(a)) long.
  const CurveTurning turning = line_count > 1 ? curve_turning(dev) : CurveTurning{};
  double scale = opt.size;
  if (opt.fit) {
    const double avail = curve.closed ? L : L - opt.start;
    if (!(avail > 0))
      throw InputError("start " + format_number(opt.start) + " is beyond the curve's end (length " + format_number(L) + ")");
    scale = avail / width_em;
    // A further line on the outside of a bend has more room, inside less: each line fits
    // its own parallel, w * scale <= avail - y * scale * turning.
    if (line_count > 1) {
      const double turn = curve.closed ? dev.loop_turn : turning_at(turning, L) - turning_at(turning, opt.start);
      for (int li = 1; li < line_count; ++li) {
        const double need = line_width[li] + line_y[li] * turn;
        if (need > 0) scale = std::min(scale, avail / need);
      }
    }
  }
  std::vector<CurveParallel> parallels(line_count);
  for (int li = 1; li < line_count; ++li) parallels[li] = {&turning, line_y[li] * scale};

  // Where each line starts along its own baseline (line 0: the curve), aligned in its
  // reading order; every line must fit on its parallel.
  std::vector<double> line_start(line_count, 0.0);
  double s0 = 0.0, text_len = 0.0;
  for (int li = 0; li < line_count; ++li) {
    const double len = line_width[li] * scale;
    Align align = opt.align;
    // One line reads as the run does (its flag may be set by hand); several, each its own way.
    const bool rtl = line_count == 1 ? run.right_to_left : lines[li].right_to_left;
    if (rtl && align != Align::Center) align = align == Align::Start ? Align::End : Align::Start;
    if (li == 0) {
      text_len = len;
      s0 = align == Align::Start ? opt.start
           : align == Align::End ? L - opt.start - len
                                 : 0.5 * (L - len) + opt.start;
      if (opt.fit)  // the text spans [start, end]; with several lines the widest one does
        s0 = line_count == 1 || curve.closed || align == Align::Start ? opt.start
             : align == Align::End                    ? L - len
                                                      : 0.5 * (opt.start + L - len);
      const double slack = 1e-9 * std::max(L, len);
      if (len > L + slack || (!curve.closed && (s0 < -slack || s0 + len > L + slack))) {
        const double missing = curve.closed ? len - L : std::max(-s0, 0.0) + std::max(s0 + len - L, 0.0);
        throw InputError("the text needs " + format_number(len) + " of curve but the curve is " + format_number(L) + " long" +
                         (opt.start > 0 ? " (start " + format_number(opt.start) + ")" : std::string()) + ": " +
                         format_number(missing) + " of curve is missing; lengthen the curve, lower the size, or use --fit");
      }
      line_start[0] = s0;
      continue;
    }
    const CurveParallel& par = parallels[li];
    const double lo = parallel_arc(par, 0.0), hi = parallel_arc(par, L);  // closed: one loop
    // As line 0: `start` in from the aligned end; with fit, the lines share [start, end].
    const double a = opt.fit ? parallel_arc(par, opt.start) : lo, shift = opt.fit ? 0.0 : opt.start;
    const double start = align == Align::Start ? a + shift
                         : align == Align::End ? hi - shift - len
                                               : 0.5 * (a + hi - len) + shift;
    const double slack = 1e-9 * std::max(hi - lo, len);
    if (len > hi - lo + slack || (!curve.closed && (start < lo - slack || start + len > hi + slack))) {
      const double missing = curve.closed ? len - (hi - lo) : std::max(lo - start, 0.0) + std::max(start + len - hi, 0.0);
      throw InputError("line " + std::to_string(li + 1) + " of the text needs " + format_number(len) +
                       " along its baseline but that parallel of the curve is " + format_number(hi - lo) +
                       " long: " + format_number(missing) +
                       " is missing; lengthen the curve, lower the size or the line spacing, or use --fit");
    }
    line_start[li] = start;
  }
  const double slack = 1e-9 * std::max(L, text_len);

  MappedText out;
  out.scale = scale;
  out.curve_length = L;
  out.start_s = s0;
  out.text_length = text_len;
  out.missing = run.missing;
  for (const auto& m : run.missing) out.warnings.push_back("the font has no glyph for '" + m + "'");

  // Flat-layout box trims: where two glyphs' ink boxes already overlap on a straight line
  // (kerning, overhangs), their boxes meet at the midpoint, so only a change caused by the
  // surface counts as a collision and a straight line on a plane never shifts anything.
  for (int j = 0; j < n; ++j)
    for (int k = j + 1; k < n; ++k) {
      const auto &a = gs[j], &b = gs[k];
      if (a.sk.empty() || b.sk.empty() || a.line != b.line) continue;  // other lines' pens are not comparable
      const double ahi = a.line_x + a.sk.max.x, blo = b.line_x + b.sk.min.x;
      const bool x_overlap = ahi > blo && b.line_x + b.sk.max.x > a.line_x + a.sk.min.x;
      const bool y_overlap = a.sk.max.y > b.sk.min.y && b.sk.max.y > a.sk.min.y;
      if (!x_overlap || !y_overlap) continue;
      const double mid = 0.5 * (ahi + blo);
      gs[j].trim_hi = std::min(gs[j].trim_hi, mid - a.line_x);
      gs[k].trim_lo = std::max(gs[k].trim_lo, mid - b.line_x);
    }

  auto map_at = [&](GlyphState& g, double s) {
    g.map = map_glyph(geom, curve, dev, g.sk, opt.mapping, scale, s, g.parallel);
    tm.traces += g.map.traces;
    g.s = s;
    g.box = make_glyph_box(dev, g.map, opt.mapping, s, scale, g.sk.min, g.sk.max, g.trim_lo, g.trim_hi,
                           g.parallel);
  };
  auto folds = [&](const GlyphState& g) {
    if (g.sk.empty()) return false;
    if (g.map.max_h_kappa >= 1.0) return true;
    return count_crossings(chart_outline(g.sk, g.map.chart, opt.samples)) > g.em_crossings;
  };
  // Outlines that cross on the surface although they do not in the font: the mapping folds
  // there (count_surface_crossings). Fonts with overlapping contours are not tested, nor a
  // glyph cut off by the mesh boundary (its outline runs along the boundary, which is no
  // image of the glyph: hit_boundary reports it).
  auto surface_folds = [&](GlyphState& g, int k) {
    if (g.sk.empty() || g.em_crossings > 0 || g.map.hit_boundary || g.map.trace_stopped) return false;
    g.outlines = MappedGlyph{};
    build_outlines(geom, g, opt, k, g.outlines);
    g.outlines_s = g.s;
    return count_surface_crossings(geom, g.outlines.contours) > 0 ||
           count_surface_turnbacks(geom, g.outlines.contours, kSurfaceTurnback, kTurnbackChord * scale) >
               g.em_turnbacks;
  };
  auto folded = [&](GlyphState& g, int k) {
    return (opt.mapping == Mapping::Dynamic && folds(g)) || surface_folds(g, k);
  };
  BoxTestContext box_test{geom, curve, dev, opt.path, 1e-7 * scale};
  // Whether g's box overlaps an earlier glyph's, with its clearance: eps less the deepest
  // overlap met (+infinity when no earlier box is near enough to compare). Nearest first: a
  // glyph that collides almost always meets the one just before it, and the answer is the
  // same in any order.
  auto collides = [&](const GlyphState& g, int k) {
    ShiftProbe p{false, std::numeric_limits<double>::infinity()};
    for (int j = k - 1; j >= 0; --j) {
      const double depth = glyph_boxes_overlap_depth(box_test, gs[j].box, g.box);
      p.clearance = std::min(p.clearance, box_test.eps - depth);
      if (depth > box_test.eps) {
        p.bad = true;
        break;
      }
    }
    return p;
  };

  double carry = 0.0;
  std::vector<std::string> outline_warnings;  // after every placement warning, as they were
  out.glyphs.resize(n);
  for (int k = 0; k < n; ++k) {
    GlyphState& g = gs[k];
    MappedGlyph& mg = out.glyphs[k];
    const ShapedGlyph& sg = run.glyphs[k];
    mg.text = sg.text;
    mg.glyph_id = sg.glyph_id;
    mg.line = g.line;
    if (k > 0 && g.line != gs[k - 1].line) carry = 0.0;  // each line keeps its own spacing
    if (g.line == 0) {
      g.base_s = s0 + g.line_x * scale;
    } else {
      g.parallel = &parallels[g.line];
      g.base_s = parallel_inverse(*g.parallel, line_start[g.line] + g.line_x * scale);
    }
    if (!g.sk.empty()) {
      std::vector<Vec2> em_scaled(g.sk.em.size());
      for (size_t i = 0; i < em_scaled.size(); ++i) em_scaled[i] = g.sk.em[i] * scale;
      const auto em_outline = chart_outline(g.sk, em_scaled, opt.samples);
      g.em_crossings = count_crossings(em_outline);
      g.em_turnbacks = count_turnbacks(em_outline, kFontTurnback, kTurnbackChord * scale);
    }
    auto t0 = Clock::now();
    map_at(g, g.base_s + carry);
    tm.mapping_ms += ms_since(t0);
    const double advance = std::max(sg.advance.x, g.sk.max.x - g.sk.min.x) * scale;
    const double step = 0.05 * std::max(advance, 0.2 * scale);
    const double tol = 1e-4 * scale;
    auto limit_from = [&](double s) { return curve.closed ? L : std::max(L - s, 0.0) + 2 * advance; };
    const std::string name = "glyph '" + sg.text + "' (index " + std::to_string(k) + ")";

    if (opt.mapping == Mapping::Dynamic && opt.avoid_self_intersection) {
      t0 = Clock::now();
      if (folds(g)) {
        ++tm.self_intersections;
        const double s_here = g.s;
        GlyphState trial = g;
        auto bad = [&](double d) {
          map_at(trial, s_here + d);
          return ShiftProbe::only(folds(trial));
        };
        if (auto d = search_shift(bad, step, limit_from(s_here), tol)) {
          mg.self_intersection_shift = *d;
          carry += *d;
          map_at(g, s_here + *d);
          out.warnings.push_back(name + " moved " + format_number(*d) + " along the curve to avoid a self-intersection");
        } else {
          mg.self_intersecting = true;
          map_at(g, s_here);
          out.warnings.push_back(name + " self-intersects and no shift along the curve resolves it; lower the size");
        }
      }
      tm.self_intersection_ms += ms_since(t0);
    }
    if (opt.avoid_self_intersection && !mg.self_intersecting) {
      t0 = Clock::now();
      if (surface_folds(g, k)) {
        ++tm.self_intersections;
        const double s_here = g.s;
        GlyphState trial = g;
        auto bad = [&](double d) {
          map_at(trial, s_here + d);
          // A place past the boundary or where a trace stops is no better.
          const bool lost = trial.map.hit_boundary || trial.map.trace_stopped;
          return ShiftProbe::only(lost || folded(trial, k));
        };
        if (auto d = search_shift(bad, step, limit_from(s_here), tol)) {
          mg.self_intersection_shift += *d;
          carry += *d;
          map_at(g, s_here + *d);
          out.warnings.push_back(name + " moved " + format_number(*d) +
                                 " along the curve where its outline does not cross itself on the surface");
        } else {
          mg.self_intersecting = true;
          map_at(g, s_here);
          out.warnings.push_back(name + "'s outline crosses itself on the surface (the relief folds the mapping) "
                                 "and no shift along the curve resolves it; lower the size or move the curve "
                                 "to a smoother part");
        }
      }
      tm.self_intersection_ms += ms_since(t0);
    }

    if (opt.avoid_collisions) {
      t0 = Clock::now();
      if (const ShiftProbe here = collides(g, k); here.bad) {
        ++tm.collisions;
        const double s_here = g.s;
        GlyphState trial = g;
        // The first place that clears the glyphs before; where the glyph folds there, the
        // first that clears them and does not fold, when one exists within reach.
        const bool fold_test = opt.avoid_self_intersection && !mg.self_intersecting;
        auto clear = [&](double d) {
          map_at(trial, s_here + d);
          return collides(trial, k);
        };
        auto clear_and_flat = [&](double d) { return ShiftProbe::only(clear(d).bad || folded(trial, k)); };
        std::optional<double> d = search_shift(clear, step, limit_from(s_here), tol, here.clearance);
        bool folds_there = false;
        if (d && fold_test) {
          map_at(g, s_here + *d);
          if (folded(g, k)) {
            if (auto flat = search_shift(clear_and_flat, step, limit_from(s_here), tol))
              d = flat;
            else
              folds_there = true;
          }
        }
        if (d) {
          mg.collision_shift = *d;
          carry += *d;
          if (g.s != s_here + *d) map_at(g, s_here + *d);
          out.warnings.push_back(name + " moved " + format_number(*d) + " along the curve to clear the glyph before it");
          if (folds_there)
            out.warnings.push_back(name + " self-intersects at the place that clears its neighbour");
        } else {
          mg.colliding = true;
          map_at(g, s_here);
          out.warnings.push_back(name + " overlaps an earlier glyph and no shift along the curve clears it");
        }
      }
      tm.collision_ms += ms_since(t0);
    }
    if (mg.self_intersection_shift > 0 || mg.collision_shift > 0) ++tm.shifted_glyphs;
    if (!curve.closed && g.s + advance > L + slack)
      out.warnings.push_back(name + " was pushed past the curve's end; it continues along the geodesic");

    const CurveFrame& o = g.map.origin.frame;
    mg.origin = o.point;
    mg.origin_position = o.position;
    mg.T = o.T;
    mg.N = o.N;
    mg.n = o.n;
    mg.start_s = g.s;
    mg.shift = g.s - g.base_s;
    mg.box = g.box.world;
    mg.control_points = g.map.points;
    mg.hit_boundary = g.map.hit_boundary;
    if (mg.hit_boundary)
      out.warnings.push_back(name + " reaches the mesh boundary; its outline stops at the boundary");
    mg.trace_stopped = g.map.trace_stopped;
    if (mg.trace_stopped)
      out.warnings.push_back(name + " could not be mapped: a straightest geodesic stopped inside the mesh "
                             "(a degenerate face it cannot cross); its outline is misplaced");
    tm.control_points += static_cast<int>(g.map.points.size());

    // The outlines at the final place: those of the last fold test when it was made there.
    t0 = Clock::now();
    if (g.outlines_s == g.s) {
      mg.contours = std::move(g.outlines.contours);
      mg.outline_failed = g.outlines.outline_failed;
    } else {
      build_outlines(geom, g, opt, k, mg);
    }
    if (mg.outline_failed)
      outline_warnings.push_back("glyph '" + mg.text + "' (index " + std::to_string(k) +
                                 "): some outline paths could not be found on the surface");
    for (const auto& c : mg.contours) tm.outline_points += static_cast<int>(c.path.points.size());
    tm.contours += static_cast<int>(mg.contours.size());
    tm.curves_ms += ms_since(t0);
    if (opt.on_glyph_placed) opt.on_glyph_placed(out, k);
  }
  out.warnings.insert(out.warnings.end(), outline_warnings.begin(), outline_warnings.end());
  tm.glyphs = n;
  tm.traces += box_test.traces;
  tm.total_ms = ms_since(t_total);
  if (timings) *timings = tm;
  return out;
}

}  // namespace geotext
