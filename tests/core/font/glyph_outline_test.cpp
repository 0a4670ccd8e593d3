// Glyph outlines from real fonts: contour counts, segment kinds, closure and orientation,
// in em units; every point equal to the font's own, read independently by fontTools.
#include <gtest/gtest.h>

#include "core/base/errors.h"

#include "core/font/font.h"
#include "core/font/normalize_orientation.h"
#include "tests/support/font_reference.h"

namespace geotext {
namespace {

const char* kNimbusOtf = "/usr/share/fonts/opentype/urw-base35/NimbusRoman-Regular.otf";

GlyphOutline outline_of(const Font& f, char32_t c) { return f.glyph_outline(f.glyph_index(c)); }

int count(const GlyphOutline& o, SegmentKind k) {
  int n = 0;
  for (const Contour& c : o.contours)
    for (const Segment& s : c.segments) n += s.kind == k ? 1 : 0;
  return n;
}

// Closed, connected, no zero-length segment, winding agreeing with the signed area.
void expect_well_formed(const GlyphOutline& o) {
  for (const Contour& c : o.contours) {
    ASSERT_FALSE(c.segments.empty());
    for (size_t i = 0; i < c.segments.size(); ++i) {
      const Segment& s = c.segments[i];
      const Segment& next = c.segments[(i + 1) % c.segments.size()];
      EXPECT_EQ(s.end(), next.p[0]) << "segment " << i << " does not meet the next one";
      bool all_same = true;
      for (int k = 1; k < s.point_count(); ++k) all_same = all_same && s.p[size_t(k)] == s.p[0];
      EXPECT_FALSE(all_same) << "zero-length segment " << i;
      for (int k = 0; k < s.point_count(); ++k) {
        EXPECT_GE(s.p[size_t(k)].x, o.min.x);
        EXPECT_LE(s.p[size_t(k)].y, o.max.y);
      }
    }
    EXPECT_NEAR(c.signed_area, contour_signed_area(c), 1e-12);
    EXPECT_EQ(c.winding, c.signed_area > 0 ? +1 : -1);
  }
}

TEST(GlyphOutline, OHasTwoOppositeContoursOfCurvesOnly) {
  const GlyphOutline o = outline_of(load_font("Liberation Sans"), U'O');
  expect_well_formed(o);
  ASSERT_EQ(o.contours.size(), 2u);
  EXPECT_EQ(o.contours[0].winding, -o.contours[1].winding);
  EXPECT_EQ(count(o, SegmentKind::Line), 0);
  EXPECT_EQ(count(o, SegmentKind::Cubic), 0);
  EXPECT_GT(count(o, SegmentKind::Quadratic), 8);
  // The outer contour (CCW) is the larger one; the whole fill is the ring between them.
  const Contour& outer = o.contours[0].winding > 0 ? o.contours[0] : o.contours[1];
  const Contour& hole = o.contours[0].winding > 0 ? o.contours[1] : o.contours[0];
  EXPECT_GT(outer.signed_area, -hole.signed_area);
  EXPECT_GT(hole.signed_area, -outer.signed_area);
}

TEST(GlyphOutline, LIsOneContourOfSixLines) {
  const GlyphOutline o = outline_of(load_font("Liberation Sans"), U'L');
  expect_well_formed(o);
  ASSERT_EQ(o.contours.size(), 1u);
  EXPECT_EQ(o.contours[0].segments.size(), 6u);  // 6 on-curve points, 6 straight edges
  EXPECT_EQ(count(o, SegmentKind::Line), 6);
  EXPECT_EQ(o.contours[0].winding, +1);
  // Em units: Liberation's cap height is 1409/2048 em, and 'L' sits on the baseline.
  EXPECT_NEAR(o.max.y, 1409.0 / 2048.0, 1e-12);
  EXPECT_NEAR(o.min.y, 0.0, 1e-12);
}

TEST(GlyphOutline, BHasOneOuterAndTwoHoles) {
  const GlyphOutline o = outline_of(load_font("Liberation Sans"), U'B');
  expect_well_formed(o);
  ASSERT_EQ(o.contours.size(), 3u);
  int outer = 0, holes = 0;
  for (const Contour& c : o.contours) (c.winding > 0 ? outer : holes)++;
  EXPECT_EQ(outer, 1);
  EXPECT_EQ(holes, 2);
}

TEST(GlyphOutline, CffFontYieldsCubics) {
  const Font f = load_font(kNimbusOtf);
  const GlyphOutline o = outline_of(f, U'O');
  expect_well_formed(o);
  ASSERT_EQ(o.contours.size(), 2u);
  EXPECT_GT(count(o, SegmentKind::Cubic), 3);
  EXPECT_EQ(count(o, SegmentKind::Quadratic), 0);
  EXPECT_EQ(o.contours[0].winding, -o.contours[1].winding);
}

TEST(GlyphOutline, EveryPrintableAsciiGlyphIsWellFormed) {
  for (const char* spec : {"Liberation Sans", "DejaVu Sans:bold", kNimbusOtf}) {
    const Font f = load_font(spec);
    for (char32_t c = 0x21; c < 0x7F; ++c) {
      SCOPED_TRACE(std::string(spec) + " '" + char(c) + "'");
      const GlyphOutline o = outline_of(f, c);
      EXPECT_FALSE(o.contours.empty());
      expect_well_formed(o);
      // Nonzero fill of a letter covers a positive area.
      double area = 0.0;
      for (const Contour& k : o.contours) area += k.signed_area;
      EXPECT_GT(area, 0.0);
    }
  }
}

std::vector<std::vector<Segment>> segments_of(const GlyphOutline& o) {
  std::vector<std::vector<Segment>> out;
  for (const Contour& c : o.contours) out.push_back(c.segments);
  return out;
}

// Every segment, implied TrueType on-curve points included, equals the font's own points
// divided by units_per_EM: read by fontTools, exact arithmetic on both sides, so the
// difference is zero, not small.
void expect_outlines_equal_the_font(const Font& f, const std::u32string& text) {
  std::vector<uint32_t> ids;
  for (char32_t c : text) ids.push_back(f.glyph_index(c));
  std::string why;
  const auto ref = test::read_font_reference(f.file(), f.face_index(), ids, why);
  if (!ref) GTEST_SKIP() << why;
  ASSERT_EQ(ref->units_per_em, f.units_per_em());
  for (uint32_t id : ids) {
    std::string detail;
    const GlyphOutline o = f.glyph_outline(id);
    EXPECT_EQ(test::outline_mismatch(segments_of(o), ref->glyphs.at(id), ref->units_per_em, &detail), 0.0)
        << f.family() << " glyph " << id << ": " << detail;
  }
}

TEST(GlyphOutline, TrueTypeOutlinesEqualTheFontsPointsExactly) {
  expect_outlines_equal_the_font(load_font("Liberation Sans"), U"GeoText");
  expect_outlines_equal_the_font(load_font("DejaVu Sans:bold"), U"GeoText&@8%");
}

TEST(GlyphOutline, CffOutlinesEqualTheFontsPointsExactly) {
  expect_outlines_equal_the_font(load_font("/usr/share/fonts/opentype/urw-base35/NimbusSans-Regular.otf"), U"Sg");
  expect_outlines_equal_the_font(load_font(kNimbusOtf), U"GeoText");
}

// Liberation Sans 'o' has the off-curve points (328, -20) and (86, 269) in a row
// (fontTools: ttx -t glyf); the on-curve point between them is their exact midpoint,
// (207, 124.5) font units, which integer decomposition would round to (207, 124).
TEST(GlyphOutline, ImpliedOnCurvePointIsTheExactMidpoint) {
  const GlyphOutline o = outline_of(load_font("Liberation Sans"), U'o');
  const Vec2 want(207.0 / 2048.0, 124.5 / 2048.0);
  int found = 0;
  for (const Contour& c : o.contours)
    for (const Segment& s : c.segments) found += (s.p[0] == want) + (s.end() == want);
  EXPECT_EQ(found, 2) << "the implied point ends one quadratic and starts the next";
}

TEST(GlyphOutline, SpaceIsEmptyAndBadGlyphIdThrows) {
  const Font f = load_font("Liberation Sans");
  const GlyphOutline space = outline_of(f, U' ');
  EXPECT_TRUE(space.contours.empty());
  EXPECT_THROW(f.glyph_outline(1000000), FontError);
}

}  // namespace
}  // namespace geotext
