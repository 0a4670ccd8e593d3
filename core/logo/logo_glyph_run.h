// A logo as shaped text: one glyph whose outline is the logo, so that layout, cut and
// offset treat it like a letter (docs/ARCHITECTURE.md, "Logos").
#pragma once

#include <string>

#include "core/font/glyph_run.h"
#include "core/logo/read_svg_logo.h"

namespace geotext {

// The logo scaled to a height of 1 em (so an item's size is the logo's height in mesh
// units), its tight bounding box's bottom-left at the glyph origin on the baseline, advance
// its width. Ascender 1, descender 0: the logo stands on the curve. `name` (the file name) is
// the glyph's text and the run's font_file, for messages and reports.
GlyphRun make_logo_run(const SvgLogo& logo, const std::string& name);

}  // namespace geotext
