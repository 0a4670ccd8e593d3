// make_logo_run: the logo as one glyph 1 em high, standing on the baseline at the origin.
#include "core/logo/logo_glyph_run.h"

#include <gtest/gtest.h>

#include "core/font/normalize_orientation.h"

namespace geotext {
namespace {

TEST(LogoGlyphRun, ScalesToOneEmHighWithTheBoxAtTheOrigin) {
  // A 6 x 3 rect at (10, 20): 2 em wide, 1 em high, area 2 em^2.
  const SvgLogo logo = parse_svg_logo(
      R"svg(<svg xmlns="http://www.w3.org/2000/svg"><rect x="10" y="20" width="6" height="3"/></svg>)svg",
      "box.svg");
  const GlyphRun run = make_logo_run(logo, "box.svg");
  ASSERT_EQ(run.glyphs.size(), 1u);
  const ShapedGlyph& g = run.glyphs[0];
  EXPECT_EQ(g.text, "box.svg");
  EXPECT_DOUBLE_EQ(run.width, 2.0);
  EXPECT_DOUBLE_EQ(g.advance.x, 2.0);
  EXPECT_DOUBLE_EQ(g.pen.x, 0.0);
  EXPECT_DOUBLE_EQ(run.ascender, 1.0);
  EXPECT_DOUBLE_EQ(run.descender, 0.0);
  EXPECT_NEAR(g.outline.min.x, 0.0, 1e-12);
  EXPECT_NEAR(g.outline.min.y, 0.0, 1e-12);
  EXPECT_NEAR(g.outline.max.x, 2.0, 1e-12);
  EXPECT_NEAR(g.outline.max.y, 1.0, 1e-12);
  ASSERT_EQ(g.outline.contours.size(), 1u);
  const Contour& c = g.outline.contours[0];
  EXPECT_NEAR(c.signed_area, 2.0, 1e-12);
  EXPECT_NEAR(contour_signed_area(c), 2.0, 1e-12);  // the stored area matches the geometry
  EXPECT_EQ(c.winding, +1);
  for (const Segment& s : c.segments)
    for (int k = 0; k < s.point_count(); ++k) {
      EXPECT_GE(s.p[k].y, -1e-12);
      EXPECT_LE(s.p[k].y, 1.0 + 1e-12);
    }
}

}  // namespace
}  // namespace geotext
