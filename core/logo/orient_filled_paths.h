// Fill rules of SVG mapped onto the pipeline's one rule. The cut stage fills a glyph by the
// nonzero winding number over all its contours (core/cut/label_winding.h), so each filled
// SVG element's contours are oriented here so that the sum over all elements is nonzero
// exactly where some element fills (docs/ARCHITECTURE.md, "Logos").
#pragma once

#include <string>
#include <vector>

#include "core/font/glyph_run.h"

namespace geotext {

enum class FillRule { NonZero, EvenOdd };

// One filled element's outline, already in the logo's final frame.
struct FilledPath {
  std::vector<Contour> contours;
  FillRule rule = FillRule::NonZero;
};

// All paths' contours, oriented so that the winding number is >= 0 everywhere and > 0
// where some path fills, and the paths therefore union:
// - evenodd: by nesting depth within the path (even depth CCW, odd depth CW), which equals
//   evenodd for contours that do not cross; a self-crossing evenodd path is approximated;
// - nonzero: the path's own relative directions kept, the whole path reversed when its
//   total signed area is negative, so a path whose windings share one sign fills >= 0.
// Contours of zero area are dropped. Sets each contour's winding and signed_area.
std::vector<Contour> orient_filled_paths(std::vector<FilledPath> paths);

}  // namespace geotext
