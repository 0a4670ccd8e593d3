// A logo read from an SVG file: the filled shapes (path, rect, circle, ellipse, polygon,
// polyline, line) of the document, transforms applied, as outline contours that fill under
// the nonzero rule what the SVG fills (docs/ARCHITECTURE.md, "Logos"). Parsing is svgpp's
// over libxml2; strokes, colours, text, <use>, clipping, masks and style sheets are ignored.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/font/glyph_run.h"

namespace geotext {

// The filled outline of a logo in SVG user units with y up (the SVG's y negated), oriented
// per orient_filled_paths (orient_filled_paths.h).
struct SvgLogo {
  std::vector<Contour> contours;  // closed; winding and signed_area set from the geometry
  Vec2 min{0.0}, max{0.0};        // tight bounding box of the outline (curve extrema, not
                                  // control points: an arc's lowest point is the logo's bottom)
  int filled_shapes = 0;          // elements that contributed contours
};

// Reads and flattens nothing: Bézier segments stay quadratic or cubic, arcs become cubics.
// Throws IoError for a file that cannot be read or is not well-formed XML, and InputError
// naming the file and the element for bad SVG ("logo.svg: <path> 3 (line 7): bad path data
// at 'Q 1'") or a document without filled shapes.
SvgLogo read_svg_logo(const std::filesystem::path& file);

// The same from SVG text in memory; `what` names it in messages (usually the file name).
SvgLogo parse_svg_logo(const std::string& svg_text, const std::string& what);

}  // namespace geotext
