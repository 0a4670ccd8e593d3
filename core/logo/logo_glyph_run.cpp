// A logo as a one-glyph run; see logo_glyph_run.h.
#include "core/logo/logo_glyph_run.h"

#include <limits>

#include "core/base/errors.h"

namespace geotext {

GlyphRun make_logo_run(const SvgLogo& logo, const std::string& name) {
  const Vec2 extent = logo.max - logo.min;
  // Contours with area have a positive height; a caller handing an empty logo is a bug.
  GEOTEXT_ASSERT(!logo.contours.empty() && extent.y > 0.0, "a logo without a filled shape");
  const double scale = 1.0 / extent.y;
  ShapedGlyph g;
  g.text = name;
  g.advance = Vec2(extent.x * scale, 0.0);
  // The outline's box is of the control points, as for a font's glyph (glyph_run.h); the
  // logo's own box, which places and scales it, is the tight one.
  g.outline.min = Vec2(std::numeric_limits<double>::infinity());
  g.outline.max = -g.outline.min;
  for (Contour c : logo.contours) {
    for (Segment& s : c.segments)
      for (int k = 0; k < s.point_count(); ++k) {
        s.p[k] = (s.p[k] - logo.min) * scale;
        g.outline.min = glm::min(g.outline.min, s.p[k]);
        g.outline.max = glm::max(g.outline.max, s.p[k]);
      }
    c.signed_area *= scale * scale;
    g.outline.contours.push_back(std::move(c));
  }

  GlyphRun run;
  run.glyphs.push_back(std::move(g));
  run.width = extent.x * scale;
  run.ascender = 1.0;
  run.descender = 0.0;
  run.font_file = name;
  return run;
}

}  // namespace geotext
