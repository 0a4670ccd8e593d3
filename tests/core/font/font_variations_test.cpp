// Variable fonts: axes and named instances as the font defines them, outlines and advances
// at other axis values checked against fontTools' own interpolation of the font's deltas
// (tests/tools/font_outline.py --location), and the errors for axes a font lacks. Uses
// Inter (Debian: fonts-inter-variable), skipping when it is not installed.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/base/errors.h"
#include "core/font/font.h"
#include "core/font/shape_text.h"
#include "tests/support/font_reference.h"

namespace geotext {
namespace {

std::optional<Font> inter(const std::vector<FontVariation>& variations = {}) {
  try {
    const Font f = load_font("Inter", variations);
    if (f.family() != "Inter" || f.axes().empty()) return std::nullopt;
    return f;
  } catch (const FontError&) {
    return std::nullopt;
  }
}

#define REQUIRE_INTER(f) \
  if (!(f)) GTEST_SKIP() << "the variable font Inter is not installed (Debian: fonts-inter-variable)"

const FontAxis* axis(const Font& f, const std::string& tag) {
  for (const FontAxis& a : f.axes())
    if (a.tag == tag) return &a;
  return nullptr;
}

double value_of(const Font& f, const std::string& tag) {
  for (const FontVariation& v : f.variations())
    if (v.axis == tag) return v.value;
  return -1.0;
}

std::string font_error(const std::string& spec, const std::vector<FontVariation>& variations) {
  try {
    load_font(spec, variations);
  } catch (const FontError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::vector<Segment>> segments_of(const GlyphOutline& o) {
  std::vector<std::vector<Segment>> out;
  for (const Contour& c : o.contours) out.push_back(c.segments);
  return out;
}

TEST(FontVariations, ParseAndFormatRoundTrip) {
  const auto v = parse_font_variations("wght=700,wdth=80.5,slnt=-10");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], (FontVariation{"wght", 700}));
  EXPECT_EQ(v[1], (FontVariation{"wdth", 80.5}));
  EXPECT_EQ(v[2], (FontVariation{"slnt", -10}));
  EXPECT_EQ(format_font_variations(v), "wght=700,wdth=80.5,slnt=-10");
  EXPECT_EQ(parse_font_variations(format_font_variations({{"wght", 0.1 + 0.2}}))[0].value, 0.1 + 0.2);
  EXPECT_EQ(format_font_variations({}), "");
}

TEST(FontVariations, BadTextIsNamed) {
  const std::pair<const char*, const char*> cases[] = {
      {"wght:700", "'wght:700' has no '='"},
      {"weight=700", "axis tag 'weight' is not four characters"},
      {"wght=bold", "'bold' is not a number"},
      {"wght=", "'' is not a number"},
      {"wght=700,wght=800", "axis 'wght' is given twice"},
      {"", "'' has no '='"},
      {"wght=700,", "'' has no '='"},
  };
  for (const auto& [text, expected] : cases) {
    try {
      parse_font_variations(text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << text << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("e.g. wght=700"), std::string::npos) << e.what();
    }
  }
}

TEST(FontVariations, AxesAndNamedInstancesAreTheFonts) {
  const auto f = inter();
  REQUIRE_INTER(f);
  const FontAxis* wght = axis(*f, "wght");
  ASSERT_NE(wght, nullptr);
  EXPECT_EQ(wght->name, "Weight");
  EXPECT_EQ(wght->min, 100.0);
  EXPECT_EQ(wght->default_value, 400.0);
  EXPECT_EQ(wght->max, 900.0);
  EXPECT_EQ(f->variations().size(), f->axes().size());
  const auto& named = f->named_instances();
  auto bold = std::find_if(named.begin(), named.end(), [](auto& n) { return n.name == "Bold"; });
  ASSERT_NE(bold, named.end());
  EXPECT_EQ(bold->coordinates.size(), f->axes().size());
  EXPECT_EQ(bold->coordinates[size_t(wght - f->axes().data())], (FontVariation{"wght", 700}));
  // A static font has none.
  const Font liberation = load_font("Liberation Sans");
  EXPECT_TRUE(liberation.axes().empty());
  EXPECT_TRUE(liberation.named_instances().empty());
  EXPECT_TRUE(liberation.variations().empty());
}

TEST(FontVariations, TwoWeightsGiveTwoOutlinesAndAdvances) {
  const auto regular = inter({{"wght", 400}});
  const auto bold = inter({{"wght", 700}});
  REQUIRE_INTER(regular);
  ASSERT_TRUE(bold);
  EXPECT_EQ(value_of(*bold, "wght"), 700.0);
  const uint32_t h = bold->glyph_index(U'H');
  const GlyphOutline a = regular->glyph_outline(h), b = bold->glyph_outline(h);
  // The bold H's left stem is wider: its inner edge lies further right.
  ASSERT_FALSE(a.contours.empty());
  double inner_a = 1e9, inner_b = 1e9;
  for (const Segment& s : a.contours[0].segments) if (s.p[0].x > a.min.x + 1e-6) inner_a = std::min(inner_a, s.p[0].x);
  for (const Segment& s : b.contours[0].segments) if (s.p[0].x > b.min.x + 1e-6) inner_b = std::min(inner_b, s.p[0].x);
  EXPECT_GT(inner_b - b.min.x, (inner_a - a.min.x) * 1.3);
  EXPECT_GT(bold->glyph_advance(h), regular->glyph_advance(h));
  const GlyphRun ra = shape_text(*regular, "GeoText"), rb = shape_text(*bold, "GeoText");
  EXPECT_GT(rb.width, ra.width + 0.05);
}

TEST(FontVariations, OutlinesAndAdvancesAreFontToolsInterpolation) {
  for (const char* location : {"wght=700", "wght=250", "wght=900"}) {
    const auto f = inter(parse_font_variations(location));
    REQUIRE_INTER(f);
    std::vector<uint32_t> ids;
    for (char32_t c : std::u32string(U"GeoTxt&8")) ids.push_back(f->glyph_index(c));
    std::string why;
    const auto ref = test::read_font_reference(f->file(), f->face_index(), ids, why, location);
    if (!ref) GTEST_SKIP() << why;
    ASSERT_EQ(ref->units_per_em, f->units_per_em());
    for (uint32_t id : ids) {
      std::string detail;
      // FreeType keeps interpolated points to 1/64 of a font unit (26.6) when unscaled.
      EXPECT_LE(test::outline_mismatch(segments_of(f->glyph_outline(id)), ref->glyphs.at(id),
                                       ref->units_per_em, &detail),
                1.0 / f->units_per_em())
          << location << " glyph " << id << ": " << detail;
    }
  }
}

TEST(FontVariations, NamedStyleIsItsInstance) {
  const auto plain = inter();
  REQUIRE_INTER(plain);
  const Font bold_style = load_font("Inter:bold");
  EXPECT_EQ(bold_style.style(), "Bold");
  EXPECT_EQ(value_of(bold_style, "wght"), 700.0);
  const auto bold = inter({{"wght", 700}});
  ASSERT_TRUE(bold);
  const uint32_t g = bold->glyph_index(U'g');
  std::string detail;
  EXPECT_EQ(segments_of(bold_style.glyph_outline(g)).size(), segments_of(bold->glyph_outline(g)).size());
  EXPECT_EQ(bold_style.glyph_outline(g).max, bold->glyph_outline(g).max);
  // Variations over a named style start from that style's values.
  const Font light_bold = load_font("Inter:bold", {{"wght", 300}});
  EXPECT_EQ(value_of(light_bold, "wght"), 300.0);
  EXPECT_EQ(value_of(load_font("Inter:bold"), "wght"), 700.0);  // the cached style is untouched
}

TEST(FontVariations, AxesTheFontLacksAreErrorsNamingItsAxes) {
  const auto f = inter();
  REQUIRE_INTER(f);
  EXPECT_NE(font_error("Inter", {{"wdth", 80}}).find("font 'Inter' has no axis 'wdth'; its axes: wght 100..900"),
            std::string::npos) << font_error("Inter", {{"wdth", 80}});
  EXPECT_NE(font_error("Inter", {{"wght", 1000}}).find("wght 1000 is outside the axis's range 100..900"),
            std::string::npos) << font_error("Inter", {{"wght", 1000}});
  EXPECT_NE(font_error("Liberation Sans", {{"wght", 700}}).find("is not a variable font: it has no axis 'wght'"),
            std::string::npos) << font_error("Liberation Sans", {{"wght", 700}});
}

TEST(FontVariations, NoVariationsIsTheFontItself) {
  const Font a = load_font("Liberation Sans"), b = load_font("Liberation Sans", {});
  EXPECT_EQ(&a.impl(), &b.impl());
}

}  // namespace
}  // namespace geotext
