// Text on the surface (GeoText paper, Symmetry 2025, §3.2–§4): places a shaped
// GlyphRun along a PlacementCurve with real typography, maps every outline control point by
// the paper's static (one frame per glyph, straightest geodesic of (x, y)·scale) or dynamic
// (x picks the arc length, y is traced along ±N there) mapping, rebuilds each outline
// segment as a geodesic line / Bézier, shifts glyphs along the curve to remove dynamic
// self-intersections (§4.1) and inter-glyph collisions (§4.2, exact separating-axis test on
// oriented boxes), and returns the MappedText the cutting stage consumes. Both tests run in
// charts true to the surface (the curve's development, develop_curve.h; the log map at a
// glyph origin, glyph_box.h), so a glyph wrapped round a thin part of the mesh is neither.
#pragma once

#include <functional>
#include <string>

#include "core/curve/placement_curve.h"
#include "core/font/glyph_run.h"
#include "core/layout/mapped_text.h"

namespace geotext {

enum class Mapping { Static, Dynamic };
enum class Align { Start, Center, End };

struct LayoutOptions {
  double size = 1.0;                 // em height in mesh units (ignored with fit)
  bool fit = false;                  // choose the size so the text spans [start, curve end]
  Mapping mapping = Mapping::Static;
  double start = 0.0;                // arc-length offset (mesh units) from the aligned end, >= 0
  Align align = Align::Start;        // in reading order: for a right-to-left run, start is the curve's end
  double spacing = 0.0;              // extra advance between consecutive glyphs, em units
  // Lines of a multi-line run (GlyphRun::lines) are this many font line heights apart; line
  // i's baseline is the curve's parallel i line heights below it (against N), and each line
  // is aligned along its own baseline.
  double line_spacing = 1.0;
  int samples = 4;                   // de Casteljau samples per quadratic / cubic outline segment
  // Shift a glyph along the curve where it folds: for the dynamic mapping the paper's test in
  // the curve's development (§4.1); for both, outlines that cross on the surface or turn
  // back on themselves although they do not in the font (the relief folds the mapping;
  // count_surface_crossings, count_surface_turnbacks).
  bool avoid_self_intersection = true;
  bool avoid_collisions = true;         // paper §4.2
  PathOptions path;                  // for every shortest path / glerp of the outlines
  // Called once per glyph, in order, as soon as its place and outlines are final (the layout
  // only ever moves the glyph it is placing): `text` holds that glyph and every one before it
  // as they will be returned; the glyphs after it are not placed yet. core/patch's
  // GroupsAhead builds glyph groups from it while the layout goes on.
  std::function<void(const MappedText& text, int glyph)> on_glyph_placed;
};

// Per-stage wall-clock milliseconds and counts of one layout_text call.
struct LayoutTimings {
  double mapping_ms = 0.0;            // mapping control points (first placement)
  double curves_ms = 0.0;             // geodesic lines / Béziers of the outlines
  double self_intersection_ms = 0.0;  // detection and shift search (dynamic)
  double collision_ms = 0.0;          // box tests and shift search
  double total_ms = 0.0;
  int glyphs = 0;                     // glyphs laid out (blank ones included)
  int contours = 0;
  int control_points = 0;             // mapped outline control points
  int outline_points = 0;             // surface points of all contours
  int traces = 0;                     // straightest geodesics traced (searches included)
  int self_intersections = 0;         // glyphs found self-intersecting at their first place
  int collisions = 0;                 // glyphs found colliding with an earlier one
  int shifted_glyphs = 0;             // glyphs with a nonzero own shift
};

// Lays `run` out along `curve`. Throws InputError for an empty run, a non-positive size,
// samples < 1, a start beyond the curve, or text longer than the curve (the message says how
// much curve is missing). A trace reaching a mesh boundary, missing glyphs, and shifts that
// could not resolve a self-intersection or collision are data: glyph flags and warnings.
MappedText layout_text(const MeshGeometry& geom, const PlacementCurve& curve, const GlyphRun& run,
                       const LayoutOptions& options, LayoutTimings* timings = nullptr);

// "static" / "dynamic", "start" / "center" / "end"; the parsers throw InputError otherwise.
const char* to_string(Mapping m);
const char* to_string(Align a);
Mapping parse_mapping(const std::string& text);
Align parse_align(const std::string& text);

}  // namespace geotext
