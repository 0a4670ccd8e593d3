// `geotext outline`: the shaped run as text, JSON and SVG, and its errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/font_reference.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

using test::run_geotext;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(CliOutline, JsonHasContoursSegmentsAndPens) {
  const auto r = run_geotext("outline --text 'OL AV' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("text"), "OL AV");
  EXPECT_EQ(j.at("font").at("family"), "Liberation Sans");
  EXPECT_EQ(j.at("right_to_left"), false);
  const auto& glyphs = j.at("glyphs");
  ASSERT_EQ(glyphs.size(), 5u);
  const auto& o = glyphs[0];
  EXPECT_EQ(o.at("text"), "O");
  ASSERT_EQ(o.at("contours").size(), 2u);
  EXPECT_EQ(o.at("contours")[0].at("winding").get<int>(), -o.at("contours")[1].at("winding").get<int>());
  for (const auto& c : o.at("contours"))
    for (const auto& s : c.at("segments")) {
      EXPECT_EQ(s.at("kind"), "quadratic");
      EXPECT_EQ(s.at("points").size(), 3u);
    }
  const auto& l = glyphs[1];
  ASSERT_EQ(l.at("contours").size(), 1u);
  EXPECT_EQ(l.at("contours")[0].at("segments").size(), 6u);
  EXPECT_EQ(l.at("contours")[0].at("winding"), 1);
  EXPECT_DOUBLE_EQ(l.at("pen")[0].get<double>(), o.at("advance")[0].get<double>());
  // Kerning: HarfBuzz folds the A-V kern into A's advance, so V starts earlier than it
  // does with kerning switched off.
  const auto plain = run_geotext("outline --text 'OL AV' --no-kerning --json");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto plain_glyphs = nlohmann::json::parse(plain.out).at("glyphs");
  ASSERT_EQ(plain_glyphs.size(), 5u);
  EXPECT_LT(glyphs[4].at("pen")[0].get<double>(), plain_glyphs[4].at("pen")[0].get<double>());
  EXPECT_GT(j.at("width").get<double>(), 0.0);
  EXPECT_TRUE(j.at("missing").empty());
}

TEST(CliOutline, NewlinesMakeLines) {
  const auto r = run_geotext("outline --text \"$(printf 'AV\\nTo')\" --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["lines"].size(), 2u);
  EXPECT_EQ(j["lines"][1]["first_glyph"], 2);
  EXPECT_EQ(j["lines"][1]["glyph_count"], 2);
  ASSERT_EQ(j["glyphs"].size(), 4u);
  EXPECT_EQ(j["glyphs"][2]["text"], "T");
  EXPECT_EQ(j["glyphs"][2]["line"], 1);
  EXPECT_EQ(j["glyphs"][2]["cluster"], 3);
  EXPECT_EQ(j["glyphs"][2]["pen"][0], 0.0);  // each line starts at x = 0
  EXPECT_GT(j["line_height"].get<double>(), 1.0);
}

TEST(CliOutline, CffFontGivesCubicsInJson) {
  const auto r = run_geotext("outline --text O --font /usr/share/fonts/opentype/urw-base35/NimbusRoman-Regular.otf --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  int cubics = 0;
  for (const auto& c : j.at("glyphs")[0].at("contours"))
    for (const auto& s : c.at("segments"))
      if (s.at("kind") == "cubic") {
        ++cubics;
        EXPECT_EQ(s.at("points").size(), 4u);
      }
  EXPECT_GT(cubics, 0);
}

// Every point of `--json`, TrueType's implied on-curve points included, is the font's own
// point (read by fontTools) over units_per_em, to the last bit: the JSON numbers round-trip.
TEST(CliOutline, JsonPointsAreTheFontsPointsExactly) {
  for (const char* font : {"Liberation Sans", "/usr/share/fonts/opentype/urw-base35/NimbusSans-Regular.otf"}) {
    SCOPED_TRACE(font);
    const auto r = run_geotext(std::string("outline --text GeoTextSg --font '") + font + "' --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    std::vector<uint32_t> ids;
    for (const auto& g : j.at("glyphs")) ids.push_back(g.at("glyph_id").get<uint32_t>());
    std::string why;
    const auto ref = test::read_font_reference(j.at("font").at("file").get<std::string>(),
                                               j.at("font").at("face_index").get<int>(), ids, why);
    if (!ref) GTEST_SKIP() << why;
    EXPECT_EQ(j.at("font").at("units_per_em").get<int>(), ref->units_per_em);
    for (const auto& g : j.at("glyphs")) {
      std::vector<std::vector<Segment>> got;
      for (const auto& c : g.at("contours")) {
        got.emplace_back();
        for (const auto& js : c.at("segments")) {
          Segment s;
          const std::string kind = js.at("kind");
          s.kind = kind == "line" ? SegmentKind::Line : kind == "quadratic" ? SegmentKind::Quadratic : SegmentKind::Cubic;
          ASSERT_EQ(js.at("points").size(), static_cast<size_t>(s.point_count()));
          for (int k = 0; k < s.point_count(); ++k)
            s.p[size_t(k)] = Vec2(js.at("points")[k][0].get<double>(), js.at("points")[k][1].get<double>());
          got.back().push_back(s);
        }
      }
      std::string detail;
      EXPECT_EQ(test::outline_mismatch(got, ref->glyphs.at(g.at("glyph_id").get<uint32_t>()), ref->units_per_em, &detail), 0.0)
          << "glyph '" << g.at("text").get<std::string>() << "' " << detail;
    }
  }
}

TEST(CliOutline, SvgIsWrittenWithRealPathCommands) {
  const auto dir = test::make_temp_dir("outline");
  const auto svg = dir / "text.svg";
  const auto r = run_geotext("outline --text 'GeoB' --svg '" + svg.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string s = slurp(svg);
  EXPECT_NE(s.find("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\""), std::string::npos);
  EXPECT_NE(s.find("fill-rule=\"nonzero\""), std::string::npos);
  EXPECT_NE(s.find(" Q"), std::string::npos);  // TrueType quadratics drawn as quadratics
  EXPECT_NE(s.find("</svg>"), std::string::npos);
  EXPECT_EQ(std::count(s.begin(), s.end(), '<') - std::count(s.begin(), s.end(), '>'), 0);
  int paths = 0;
  for (size_t at = 0; (at = s.find("<path", at)) != std::string::npos; ++at) ++paths;
  EXPECT_EQ(paths, 4);
  // Nothing but the SVG is left behind (no temp file).
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);

  const auto cff = run_geotext("outline --text O --font 'Nimbus Roman' --svg '" + svg.string() + "'");
  ASSERT_EQ(cff.exit_code, 0) << cff.err;
  EXPECT_NE(slurp(svg).find(" C"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(CliOutline, SvgIntoMissingDirectoryFailsCleanly) {
  const auto r = run_geotext("outline --text A --svg /nonexistent-dir/x.svg");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent-dir/x.svg"), std::string::npos) << r.err;
}

TEST(CliOutline, RightToLeftText) {
  const auto r = run_geotext("outline --text 'שלום' --font 'DejaVu Sans' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("right_to_left"), true);
  EXPECT_EQ(j.at("glyphs")[0].at("text"), "ם");
}

TEST(CliOutline, TextSummary) {
  const auto r = run_geotext("outline --text fi --font 'DejaVu Sans'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1 glyphs"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'fi'"), std::string::npos) << r.out;
  const auto apart = run_geotext("outline --text fi --font 'DejaVu Sans' --no-ligatures");
  EXPECT_NE(apart.out.find("2 glyphs"), std::string::npos) << apart.out;
}

TEST(CliOutline, ErrorsExitOneWithAMessage) {
  auto r = run_geotext("outline --text A --font 'No Such Font Family'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is not installed; closest match is"), std::string::npos) << r.err;
  r = run_geotext("outline --text A --font /no/such/font.ttf");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/no/such/font.ttf"), std::string::npos) << r.err;
  r = run_geotext("outline --text 'a\u2603'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("U+2603"), std::string::npos) << r.err;
  r = run_geotext("outline --text 'a\u2603' --allow-missing --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("missing")[0], "\u2603");
  r = run_geotext("outline --text \"$(printf 'a\\377')\"");  // /bin/sh has no $'..'; printf does octal
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("invalid UTF-8"), std::string::npos) << r.err;
  r = run_geotext("outline");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--text"), std::string::npos) << r.err;
  r = run_geotext("outline --text A --json --svg x.svg");
  EXPECT_EQ(r.exit_code, 1);
  r = run_geotext("outline --text A --direction up");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--direction"), std::string::npos) << r.err;
  r = run_geotext("outline --text A --frobnicate");
  EXPECT_EQ(r.exit_code, 1);
}

TEST(CliOutline, Help) {
  const auto r = run_geotext("outline --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--svg"), std::string::npos);
  EXPECT_NE(r.out.find("--allow-missing"), std::string::npos);
}

// Mixed directions from the command line: the glyphs come in visual order ("Cafe ", "42",
// then the Arabic word right to left), and --direction ltr keeps the text as one run.
TEST(CliOutline, MixedDirectionsComeInVisualOrder) {
  const auto r = run_geotext("outline --text 'Cafe شاي 42' --font 'DejaVu Sans' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("right_to_left"), false);
  std::string visual;
  for (const auto& g : j.at("glyphs")) visual += g.at("text").get<std::string>();
  EXPECT_EQ(visual, "Cafe 42 ياش");
  const auto one = run_geotext("outline --text 'Cafe شاي 42' --font 'DejaVu Sans' --direction ltr --json");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const nlohmann::json k = nlohmann::json::parse(one.out);
  std::string logical;
  for (const auto& g : k.at("glyphs")) logical += g.at("text").get<std::string>();
  EXPECT_EQ(logical, "Cafe شاي 42");
}

}  // namespace
}  // namespace geotext
