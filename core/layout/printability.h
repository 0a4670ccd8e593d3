// Printability of mapped text (docs/CLI.md, "--min-feature"): strokes and gaps narrower than
// a printer's smallest feature, and embossing lower than its minimum height. Each glyph's
// outlines (and its right-hand neighbour's, for the gap between them) are laid flat in the
// glyph's tangent plane at its origin, rasterised at a twelfth of the feature size, and
// opened and closed by a disc of that diameter with exact Euclidean distance transforms
// (Felzenszwalb & Huttenlocher, "Distance transforms of sampled functions", 2012): what the
// disc cannot reach inside the glyph is a stroke too thin, what it cannot reach between the
// outlines is a gap too narrow. A sharp corner also escapes the disc, but only over a sliver;
// a finding needs an area of at least a fifth of the disc's width squared.
#pragma once

#include <string>
#include <vector>

#include "core/base/types.h"
#include "core/geodesic/mesh_geometry.h"
#include "core/layout/mapped_text.h"

namespace geotext {

struct PrintabilityOptions {
  double min_feature = 0.0;  // mesh units; 0: strokes and gaps are not checked
  double min_height = 0.0;   // mesh units; an embossing (offset > 0) lower than this is a finding
  double offset = 0.0;       // the item's signed offset
  std::string unit = "";     // after every number in messages (" mm"), or nothing
};

struct PrintFinding {
  std::string kind;   // "stroke", "gap" or "height"
  int glyph = -1;     // MappedText::glyphs index; -1 for "height" (the whole item)
  int other = -1;     // "gap" between two glyphs: the right-hand one, else -1
  double width = 0;   // the narrowest width found there (height: the offset), mesh units
  Vec3 where{0.0};    // a world point of the finding (in the glyph's tangent plane)
  std::string message;  // one sentence naming the glyph, the width and the minimum
};

// Findings in glyph order. Glyphs without contours are skipped.
std::vector<PrintFinding> check_printability(const MeshGeometry& geom, const MappedText& text,
                                             const PrintabilityOptions& options);

}  // namespace geotext
