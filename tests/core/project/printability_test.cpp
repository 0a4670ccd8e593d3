// Printability on a flat 100 x 100 mm plate against the font's own geometry: the stem of an
// 'l' (a rectangle in Liberation Sans) is found at its width when thinner than the minimum
// feature, the gap between two tightly spaced l's at theirs, "Hello" 2 mm high is reported
// and 10 mm high is not, and an embossing lower than the minimum height is.
#include "core/layout/printability.h"

#include <gtest/gtest.h>

#include "core/font/shape_text.h"
#include "core/mesh/make_shapes.h"
#include "core/project/item_stages.h"
#include "core/project/pipeline.h"

namespace geotext {
namespace {

const PipelineMesh& plate() {
  static auto m = make_pipeline_mesh(make_plane({.size_x = 100, .size_y = 100, .res_x = 50, .res_y = 50}));
  return *m;
}

// `text` at em height `size` (mm) along the x axis through the middle of the plate.
MappedText laid_out(const std::string& text, double size, double spacing = 0) {
  ProjectItem item;
  item.text = text;
  item.size = size;
  item.spacing = spacing;
  for (double x : {-30.0, 0.0, 30.0}) {
    ProjectCurvePoint p;
    p.position = {x, 0, 0};
    item.curve.push_back(p);
  }
  FontCache fonts;
  const auto front = update_item_front(plate(), item, fonts, {});
  EXPECT_TRUE(front->complete()) << front->error;
  return *front->text;
}

std::vector<PrintFinding> findings(const MappedText& text, double min_feature) {
  return check_printability(plate().geometry, text, {.min_feature = min_feature, .unit = " mm"});
}

TEST(Printability, AThinStemIsFoundAtItsWidth) {
  FontCache fonts;
  const GlyphRun run = shape_text(fonts.get(""), "l");
  const GlyphOutline& l = run.glyphs[0].outline;
  const double size = 2.0, stem = (l.max.x - l.min.x) * size;  // about 0.18 mm
  ASSERT_LT(stem, 0.4);
  const auto f = findings(laid_out("l", size), 0.4);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, "stroke");
  EXPECT_EQ(f[0].glyph, 0);
  EXPECT_NEAR(f[0].width, stem, 1.5 * 0.4 / 12);  // a pixel and a half of the raster
  EXPECT_NE(f[0].message.find("'l' (glyph 0) has a stroke"), std::string::npos) << f[0].message;
  EXPECT_NE(f[0].message.find("narrower than the minimum feature 0.4 mm"), std::string::npos);
  EXPECT_NEAR(f[0].where.z, 0.0, 1e-9);
  // A minimum below the stem finds nothing.
  EXPECT_TRUE(findings(laid_out("l", size), 0.8 * stem).empty());
}

TEST(Printability, TheGapBetweenTwoCloseLettersIsFoundAtItsWidth) {
  FontCache fonts;
  const double size = 10.0, spacing = -0.12;  // em
  const GlyphRun run = shape_text(fonts.get(""), "ll");  // the layout adds the spacing
  ASSERT_EQ(run.glyphs.size(), 2u);
  const double gap = ((run.glyphs[1].pen.x + spacing + run.glyphs[1].outline.min.x) -
                      (run.glyphs[0].pen.x + run.glyphs[0].outline.max.x)) * size;
  ASSERT_GT(gap, 0.05);
  ASSERT_LT(gap, 0.4);
  const auto f = findings(laid_out("ll", size, spacing), 0.4);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, "gap");
  EXPECT_EQ(f[0].glyph, 0);
  EXPECT_EQ(f[0].other, 1);
  EXPECT_NEAR(f[0].width, gap, 1.5 * 0.4 / 12);
  EXPECT_NE(f[0].message.find("the gap between 'l' (glyph 0) and 'l' (glyph 1)"), std::string::npos)
      << f[0].message;
  EXPECT_TRUE(findings(laid_out("ll", size), 0.4).empty());  // normal spacing: wide apart
}

TEST(Printability, HelloTwoMillimetresHighIsThinAndTenIsNot) {
  const auto small = findings(laid_out("Hello", 2.0), 0.4);
  std::vector<int> glyphs;
  for (const PrintFinding& f : small) {
    if (f.kind == "stroke") glyphs.push_back(f.glyph);
    EXPECT_LT(f.width, 0.4) << f.message;
  }
  EXPECT_EQ(glyphs, (std::vector<int>{0, 1, 2, 3, 4}));
  const auto large = findings(laid_out("Hello", 10.0), 0.4);
  for (const PrintFinding& f : large) ADD_FAILURE() << f.message;
}

TEST(Printability, AnEmbossingLowerThanTheMinimumHeight) {
  const MappedText t = laid_out("Hi", 10.0);
  auto height = [&](double offset) {
    return check_printability(plate().geometry, t, {.min_height = 0.4, .offset = offset, .unit = " mm"});
  };
  const auto low = height(0.3);
  ASSERT_EQ(low.size(), 1u);
  EXPECT_EQ(low[0].kind, "height");
  EXPECT_EQ(low[0].glyph, -1);
  EXPECT_EQ(low[0].message, "the embossing is 0.3 mm high, lower than the minimum height 0.4 mm");
  EXPECT_TRUE(height(0.5).empty());
  EXPECT_TRUE(height(-0.1).empty());  // an engraving has no height to print
}

}  // namespace
}  // namespace geotext
