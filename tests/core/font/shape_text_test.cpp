// HarfBuzz shaping: kerning, ligatures, right-to-left scripts with joining, clusters, and
// the reporting of characters a font lacks.
#include "core/font/shape_text.h"

#include <gtest/gtest.h>
#include <hb.h>

#include <string>
#include <vector>

#include "core/base/errors.h"

namespace geotext {
namespace {

const char* kNimbusOtf = "/usr/share/fonts/opentype/urw-base35/NimbusRoman-Regular.otf";

TEST(ShapeText, KerningPullsAVTogether) {
  const Font f = load_font("Liberation Sans");
  const GlyphRun run = shape_text(f, "AV");
  ASSERT_EQ(run.glyphs.size(), 2u);
  const double a = f.glyph_advance(f.glyph_index(U'A')), v = f.glyph_advance(f.glyph_index(U'V'));
  EXPECT_LT(run.width, a + v - 0.01);
  EXPECT_LT(run.glyphs[1].pen.x, a);
  EXPECT_DOUBLE_EQ(run.glyphs[0].pen.x, 0.0);

  ShapeOptions no_kern;
  no_kern.kerning = false;
  const GlyphRun plain = shape_text(f, "AV", no_kern);
  EXPECT_NEAR(plain.width, a + v, 1e-12);
  EXPECT_NEAR(plain.glyphs[1].pen.x, a, 1e-12);
}

TEST(ShapeText, PensAdvanceAndClustersCoverTheText) {
  const Font f = load_font("Liberation Sans");
  const GlyphRun run = shape_text(f, "Hello, wörld");
  EXPECT_FALSE(run.right_to_left);
  EXPECT_EQ(run.font_family, "Liberation Sans");
  EXPECT_EQ(run.font_file, f.file());
  ASSERT_EQ(run.glyphs.size(), 12u);
  std::string joined;
  double x = 0.0;
  for (const ShapedGlyph& g : run.glyphs) {
    joined += g.text;
    EXPECT_NEAR(g.pen.x, x, 1e-12);
    x += g.advance.x;
  }
  EXPECT_EQ(joined, "Hello, wörld");
  EXPECT_NEAR(run.width, x, 1e-12);
  EXPECT_EQ(run.glyphs[8].text, "ö");
  EXPECT_EQ(run.glyphs[8].cluster, 8u);
  EXPECT_TRUE(run.glyphs[5].outline.contours.size() == 1u);  // ','
  EXPECT_TRUE(run.glyphs[6].outline.contours.empty());       // ' '
  EXPECT_TRUE(run.missing.empty());
}

TEST(ShapeText, FiLigatureInFontsThatHaveIt) {
  // DejaVu Sans (TrueType) and Nimbus Roman (CFF) both map "fi" to one ligature glyph;
  // Liberation Sans has no "fi" ligature in GSUB and keeps two glyphs.
  for (const char* spec : {"DejaVu Sans", kNimbusOtf}) {
    const Font f = load_font(spec);
    const GlyphRun run = shape_text(f, "fi");
    ASSERT_EQ(run.glyphs.size(), 1u) << spec;
    EXPECT_EQ(run.glyphs[0].text, "fi");
    EXPECT_NE(run.glyphs[0].glyph_id, f.glyph_index(U'f'));
    EXPECT_FALSE(run.glyphs[0].outline.contours.empty());
    ShapeOptions no_liga;
    no_liga.ligatures = false;
    const GlyphRun apart = shape_text(f, "fi", no_liga);
    ASSERT_EQ(apart.glyphs.size(), 2u) << spec;
    EXPECT_EQ(apart.glyphs[0].text, "f");
    EXPECT_EQ(apart.glyphs[1].text, "i");
  }
}

TEST(ShapeText, ArabicIsRightToLeftAndJoined) {
  const Font f = load_font("DejaVu Sans");
  // Three behs: final, medial and initial forms, none of them the isolated glyph.
  const GlyphRun run = shape_text(f, "ببب");
  EXPECT_TRUE(run.right_to_left);
  ASSERT_EQ(run.glyphs.size(), 3u);
  const uint32_t isolated = shape_text(f, "ب").glyphs.at(0).glyph_id;
  EXPECT_EQ(isolated, f.glyph_index(U'\u0628'));
  for (const ShapedGlyph& g : run.glyphs) EXPECT_NE(g.glyph_id, isolated);
  EXPECT_NE(run.glyphs[0].glyph_id, run.glyphs[1].glyph_id);
  EXPECT_NE(run.glyphs[1].glyph_id, run.glyphs[2].glyph_id);
  // Visual order: the leftmost glyph is the last character (the final form), at pen 0.
  EXPECT_EQ(run.glyphs[0].cluster, 4u);
  EXPECT_EQ(run.glyphs[2].cluster, 0u);
  EXPECT_DOUBLE_EQ(run.glyphs[0].pen.x, 0.0);
  EXPECT_GT(run.glyphs[2].pen.x, run.glyphs[1].pen.x);

  // "سلام": lam + alef become one ligature glyph whose text holds both letters.
  const GlyphRun salam = shape_text(f, "سلام");
  EXPECT_TRUE(salam.right_to_left);
  std::string reversed;
  for (auto it = salam.glyphs.rbegin(); it != salam.glyphs.rend(); ++it) reversed += it->text;
  EXPECT_EQ(reversed, "سلام");
  EXPECT_EQ(salam.glyphs.size(), 3u);
}

TEST(ShapeText, HebrewIsRightToLeft) {
  const Font f = load_font("DejaVu Sans");
  const GlyphRun run = shape_text(f, "שלום");
  EXPECT_TRUE(run.right_to_left);
  ASSERT_EQ(run.glyphs.size(), 4u);
  EXPECT_EQ(run.glyphs.front().text, "ם");
  EXPECT_EQ(run.glyphs.back().text, "ש");
  EXPECT_TRUE(run.missing.empty());
}

TEST(ShapeText, ExplicitDirection) {
  const Font f = load_font("Liberation Sans");
  ShapeOptions rtl;
  rtl.direction = TextDirection::RightToLeft;
  const GlyphRun run = shape_text(f, "ab", rtl);
  EXPECT_TRUE(run.right_to_left);
  ASSERT_EQ(run.glyphs.size(), 2u);
  EXPECT_EQ(run.glyphs[0].text, "b");
}

TEST(ShapeText, MissingGlyphIsAnErrorNamingCharacterAndFont) {
  const Font f = load_font("Liberation Sans");
  try {
    shape_text(f, "a\u2603b");
    FAIL() << "a snowman is not in Liberation Sans";
  } catch (const FontError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("glyph '\u2603' (U+2603) is not in 'Liberation Sans'"), std::string::npos) << m;
  }
  ShapeOptions allow;
  allow.allow_missing = true;
  const GlyphRun run = shape_text(f, "a\u2603b\u2603\U0001F600", allow);
  ASSERT_EQ(run.missing.size(), 2u);
  EXPECT_EQ(run.missing[0], "\u2603");
  EXPECT_EQ(run.missing[1], "\U0001F600");
  ASSERT_EQ(run.glyphs.size(), 5u);
  EXPECT_EQ(run.glyphs[1].glyph_id, 0u);
  EXPECT_EQ(run.glyphs[1].text, "\u2603");
  EXPECT_TRUE(run.glyphs[1].outline.contours.empty());
  EXPECT_GT(run.glyphs[1].advance.x, 0.0);  // the gap stays, nothing is silently dropped
}

TEST(ShapeText, ControlAndSpaceCharactersAreNotMissing) {
  const Font f = load_font("Liberation Sans");
  const GlyphRun run = shape_text(f, "a b\tc\u00A0d");
  EXPECT_TRUE(run.missing.empty());
  EXPECT_EQ(run.glyphs.size(), 7u);
}

TEST(ShapeText, InvalidUtf8IsAnInputErrorWithTheByteOffset) {
  const Font f = load_font("Liberation Sans");
  try {
    shape_text(f, "ab\xC3(");
    FAIL();
  } catch (const FontError&) {
    FAIL() << "bad text is not a font problem";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at byte 2"), std::string::npos) << e.what();
  }
}

TEST(ShapeText, EmptyTextAndBadOptions) {
  const Font f = load_font("Liberation Sans");
  const GlyphRun run = shape_text(f, "");
  EXPECT_TRUE(run.glyphs.empty());
  EXPECT_EQ(run.width, 0.0);
  ShapeOptions bad;
  bad.features = {"=="};
  EXPECT_THROW(shape_text(f, "a", bad), InputError);
  ShapeOptions bad_script;
  bad_script.script = "Zzzz1";
  EXPECT_THROW(shape_text(f, "a", bad_script), InputError);
}

TEST(ShapeText, OutlinesCanBeSkipped) {
  const Font f = load_font("Liberation Sans");
  ShapeOptions opt;
  opt.outlines = false;
  const GlyphRun run = shape_text(f, "OB", opt);
  ASSERT_EQ(run.glyphs.size(), 2u);
  EXPECT_TRUE(run.glyphs[0].outline.contours.empty());
  EXPECT_GT(run.glyphs[0].advance.x, 0.0);
}

// HarfBuzz alone on one run of text, with the font file opened again: the glyph ids the
// mixed-direction shaping must give for that run.
std::vector<uint32_t> harfbuzz_glyphs(const std::string& font_file, const std::string& text,
                                      hb_direction_t direction) {
  hb_blob_t* blob = hb_blob_create_from_file(font_file.c_str());
  hb_face_t* face = hb_face_create(blob, 0);
  hb_font_t* font = hb_font_create(face);
  hb_buffer_t* buf = hb_buffer_create();
  hb_buffer_add_utf8(buf, text.data(), int(text.size()), 0, int(text.size()));
  hb_buffer_set_direction(buf, direction);
  hb_buffer_guess_segment_properties(buf);
  hb_shape(font, buf, nullptr, 0);
  unsigned n = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf, &n);
  std::vector<uint32_t> ids;
  for (unsigned i = 0; i < n; ++i) ids.push_back(info[i].codepoint);
  hb_buffer_destroy(buf);
  hb_font_destroy(font);
  hb_face_destroy(face);
  hb_blob_destroy(blob);
  return ids;
}

std::vector<uint32_t> ids_of(const GlyphRun& run) {
  std::vector<uint32_t> ids;
  for (const ShapedGlyph& g : run.glyphs) ids.push_back(g.glyph_id);
  return ids;
}

std::vector<uint32_t> joined(std::initializer_list<std::vector<uint32_t>> parts) {
  std::vector<uint32_t> all;
  for (const auto& p : parts) all.insert(all.end(), p.begin(), p.end());
  return all;
}

// "Cafe شاي 42" by UAX #9: a left-to-right paragraph (its first strong letter is Latin);
// the Arabic letters are level 1, the space after them too (between right-to-left letters and
// numbers), and "42" becomes an Arabic number at level 2. Reordered: "Cafe ", "42", then the
// Arabic word with its space, right to left. Each run must be HarfBuzz's own shaping of it.
TEST(ShapeText, MixedDirectionsShapeEachRunInVisualOrder) {
  const Font f = load_font("DejaVu Sans");
  const GlyphRun run = shape_text(f, "Cafe شاي 42");
  EXPECT_FALSE(run.right_to_left);
  const auto want = joined({harfbuzz_glyphs(f.file(), "Cafe ", HB_DIRECTION_LTR),
                            harfbuzz_glyphs(f.file(), "42", HB_DIRECTION_LTR),
                            harfbuzz_glyphs(f.file(), "شاي ", HB_DIRECTION_RTL)});
  EXPECT_EQ(ids_of(run), want);
  std::string visual;
  for (const ShapedGlyph& g : run.glyphs) visual += g.text;
  EXPECT_EQ(visual, "Cafe 42 ياش");  // each glyph's own text, read left to right on the page
  // The Arabic word stays joined: its middle letter is not the isolated form.
  const uint32_t isolated_alef = shape_text(f, "ا").glyphs.at(0).glyph_id;
  bool found_alef = false;
  for (const ShapedGlyph& g : run.glyphs)
    if (g.text == "ا") {
      found_alef = true;
      EXPECT_NE(g.glyph_id, isolated_alef);
    }
  EXPECT_TRUE(found_alef);
  // Pens advance left to right over the whole line.
  for (size_t i = 1; i < run.glyphs.size(); ++i) EXPECT_GT(run.glyphs[i].pen.x, run.glyphs[i - 1].pen.x);
  EXPECT_NEAR(run.width, run.glyphs.back().pen.x + run.glyphs.back().advance.x, 1e-12);
}

// A right-to-left paragraph (first strong letter Hebrew) with a Latin word: the Latin word is
// level 2, so it stands to the left of the Hebrew word and its space, and reads left to right.
TEST(ShapeText, RightToLeftParagraphWithALatinWord) {
  const Font f = load_font("DejaVu Sans");
  const GlyphRun run = shape_text(f, "שלום abc");
  EXPECT_TRUE(run.right_to_left);
  EXPECT_EQ(ids_of(run), joined({harfbuzz_glyphs(f.file(), "abc", HB_DIRECTION_LTR),
                                 harfbuzz_glyphs(f.file(), "שלום ", HB_DIRECTION_RTL)}));
  // An explicit direction still shapes the whole text as one run, as asked.
  ShapeOptions ltr;
  ltr.direction = TextDirection::LeftToRight;
  EXPECT_EQ(ids_of(shape_text(f, "שלום abc", ltr)),
            harfbuzz_glyphs(f.file(), "שלום abc", HB_DIRECTION_LTR));
}

}  // namespace
}  // namespace geotext
