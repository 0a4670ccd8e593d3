// Shaped text as plain data: glyph outlines in em units (em square = 1) and pen positions
// from HarfBuzz. Produced by core/font, consumed by core/layout (docs/ARCHITECTURE.md, "The
// data").
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/types.h"

namespace geotext {

enum class SegmentKind { Line, Quadratic, Cubic };

// One outline segment. p[0] is the start point; the end point is p[1] (Line), p[2]
// (Quadratic) or p[3] (Cubic); the points between are the off-curve control points.
// Every implied on-curve point of TrueType is explicit here.
struct Segment {
  SegmentKind kind = SegmentKind::Line;
  std::array<Vec2, 4> p{};
  int point_count() const { return kind == SegmentKind::Line ? 2 : kind == SegmentKind::Quadratic ? 3 : 4; }
  const Vec2& end() const { return p[point_count() - 1]; }
};

// A closed contour: segments[i].end() == segments[i+1].p[0], and the last ends at the first's start.
struct Contour {
  std::vector<Segment> segments;
  int winding = +1;     // +1: counter-clockwise (outer), -1: clockwise (hole), from the geometry
  double signed_area = 0.0;  // em^2, positive for CCW
};

struct GlyphOutline {
  std::vector<Contour> contours;
  Vec2 min{0.0}, max{0.0};  // bounding box of all control points, em units
};

struct ShapedGlyph {
  uint32_t glyph_id = 0;   // glyph index in the font
  uint32_t cluster = 0;    // byte offset of the source cluster in the UTF-8 text
  std::string text;        // the UTF-8 characters this glyph renders (several for a ligature)
  Vec2 pen{0.0};           // glyph origin in em units along the line (x grows in reading order on screen, left to right)
  Vec2 advance{0.0};       // em units
  GlyphOutline outline;    // in em units relative to the glyph origin
  int line = 0;            // the line of the text it is on (GlyphRun::lines)
};

// One line of a text with newlines: its glyphs are glyphs[first_glyph, first_glyph + count),
// pens measured from the line's own start (x = 0), in the line's visual order.
struct TextLine {
  int first_glyph = 0;
  int glyph_count = 0;
  double width = 0.0;          // total advance, em units
  bool right_to_left = false;  // the line's paragraph direction
};

struct GlyphRun {
  std::vector<ShapedGlyph> glyphs;  // line by line, each line in visual order, left to right
  std::vector<TextLine> lines;      // one per line of the text (one for text without newlines)
  double width = 0.0;               // total advance of the widest line, em units
  double ascender = 0.0;            // em units, > 0
  double descender = 0.0;           // em units, < 0 (0 for a logo, which stands on the baseline)
  double line_height = 0.0;         // the font's baseline-to-baseline distance, em units
  bool right_to_left = false;       // the first line's direction as shaped
  std::string font_family;          // as resolved
  std::string font_file;            // the file that was loaded
  std::vector<std::string> missing; // characters the font has no glyph for (UTF-8)
};

}  // namespace geotext
