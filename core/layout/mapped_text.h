// Text laid out on the surface: per glyph its frame, mapped control points, closed surface
// outlines with their winding sign, its oriented box and the shift applied
// (docs/ARCHITECTURE.md, "The data"). Produced by core/layout, consumed by core/cut and
// core/patch, drawn by the editor.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/base/types.h"
#include "core/geodesic/surface_point.h"

namespace geotext {

// One closed outline on the surface. path.closed is true and the last point connects back to
// the first; consecutive points share a face, so every edge crossing is explicit.
struct MappedContour {
  SurfacePath path;
  int winding = +1;  // +1 outer (counter-clockwise seen from outside, text on the N side), -1 hole
  int glyph = -1;    // index into MappedText::glyphs
};

struct MappedGlyph {
  std::string text;                 // UTF-8 of the cluster this glyph renders
  SurfacePoint origin;              // D(s_k): where the glyph's pen origin lands
  Vec3 origin_position{0.0};        // world position of origin
  Vec3 T{1, 0, 0}, N{0, 1, 0}, n{0, 0, 1};  // frame at the origin (world, unit)
  double start_s = 0.0;             // arc length of the origin along the curve, after shifts
  double shift = 0.0;               // arc length added by self-intersection and collision avoidance
  std::array<Vec3, 4> box{};        // oriented box corners (world), counter-clockwise about n
  std::vector<SurfacePoint> control_points;  // every mapped outline control point
  std::vector<MappedContour> contours;       // closed outlines of this glyph
  // Added by core/layout: how the glyph got where it is, and what went wrong.
  unsigned glyph_id = 0;                 // glyph index in the font
  int line = 0;                          // the text line it is on (0: on the curve)
  double self_intersection_shift = 0.0;  // this glyph's own shift for self-intersection (dynamic)
  double collision_shift = 0.0;          // this glyph's own shift for collisions
  bool hit_boundary = false;             // some trace of this glyph stopped at a mesh boundary
  bool trace_stopped = false;            // some trace stopped inside the mesh (a degenerate face it cannot cross)
  bool self_intersecting = false;        // a self-intersection remained (no shift resolved it)
  bool colliding = false;                // a collision remained (no shift resolved it)
  bool outline_failed = false;           // some outline path could not be found (contour partial)
};

struct MappedText {
  std::vector<MappedGlyph> glyphs;
  double scale = 1.0;                 // world units per em
  double curve_length = 0.0;          // arc length of the placement curve
  std::vector<std::string> warnings;  // human-readable: glyphs shifted, boundary reached, ...
  std::vector<std::string> missing;   // characters the font had no glyph for (UTF-8)
  double start_s = 0.0;               // arc length of the text's pen origin before shifts
  double text_length = 0.0;           // arc length the text spans before shifts
  // Every contour of every glyph, in glyph order, for the cutting stage.
  std::vector<const MappedContour*> all_contours() const {
    std::vector<const MappedContour*> out;
    for (const auto& g : glyphs)
      for (const auto& c : g.contours) out.push_back(&c);
    return out;
  }
};

// "'e' (glyph 1)" in messages; "glyph 1" without the text or out of range.
inline std::string glyph_label(const MappedText* text, int glyph) {
  if (text && glyph >= 0 && glyph < static_cast<int>(text->glyphs.size()))
    return "'" + text->glyphs[glyph].text + "' (glyph " + std::to_string(glyph) + ")";
  return "glyph " + std::to_string(glyph);
}

}  // namespace geotext
