// `geotext fonts`: the listing, its JSON form and its help.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/test_support.h"

namespace geotext {
namespace {

using test::run_geotext;

TEST(CliFonts, ListsFamiliesAndMarksTheDefault) {
  const auto r = run_geotext("fonts");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Liberation Sans (default): Bold, Bold Italic, Italic, Regular"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("DejaVu Sans"), std::string::npos);
}

TEST(CliFonts, JsonParses) {
  const auto r = run_geotext("fonts --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("default"), "Liberation Sans");
  bool found = false;
  for (const auto& fam : j.at("families")) {
    ASSERT_TRUE(fam.at("styles").is_array());
    ASSERT_FALSE(fam.at("faces").empty());
    for (const auto& face : fam.at("faces")) {
      EXPECT_TRUE(face.at("file").is_string());
      EXPECT_TRUE(face.at("index").is_number_integer());
      EXPECT_TRUE(face.at("style").is_string());
    }
    if (fam.at("family") == "Liberation Sans") {
      found = true;
      EXPECT_EQ(fam.at("styles").size(), 4u);
    }
  }
  EXPECT_TRUE(found);
}

TEST(CliFonts, VariableFontsListTheirAxesAndNamedInstances) {
  const auto r = run_geotext("fonts --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json* inter = nullptr;
  for (const auto& fam : j.at("families"))
    if (fam.at("family") == "Inter") inter = &fam;
  if (!inter) GTEST_SKIP() << "the variable font Inter is not installed (Debian: fonts-inter-variable)";
  ASSERT_TRUE(inter->contains("variable")) << inter->dump();
  bool weight = false, bold = false;
  for (const auto& v : inter->at("variable"))
    for (const auto& a : v.at("axes"))
      if (a.at("tag") == "wght") {
        weight = true;
        EXPECT_EQ(a.at("min"), 100.0);
        EXPECT_EQ(a.at("default"), 400.0);
        EXPECT_EQ(a.at("max"), 900.0);
        EXPECT_EQ(a.at("name"), "Weight");
        for (const auto& n : v.at("named_instances"))
          if (n.at("name") == "Bold") bold = n.at("coordinates").at("wght") == 700.0;
      }
  EXPECT_TRUE(weight && bold) << inter->dump();
  int instances = 0;  // the named styles are instances (the default one may be listed as 0)
  for (const auto& face : inter->at("faces")) instances += face.at("instance").get<int>() > 0;
  EXPECT_GE(instances, 8) << inter->dump();
  for (const auto& style : inter->at("styles")) EXPECT_NE(style, "") << "the variable face is not a style";
  const auto text = run_geotext("fonts");
  EXPECT_NE(text.out.find("variable: wght 100..900"), std::string::npos) << text.out;
  // Static families stay as they were: no "variable" key, instance 0.
  for (const auto& fam : j.at("families"))
    if (fam.at("family") == "Liberation Sans") {
      EXPECT_FALSE(fam.contains("variable"));
      for (const auto& face : fam.at("faces")) EXPECT_EQ(face.at("instance"), 0);
    }
}

TEST(CliFonts, OutlineFollowsTheVariation) {
  const auto light = run_geotext("outline --text H --font Inter --variation wght=200 --json");
  if (light.exit_code != 0) GTEST_SKIP() << "the variable font Inter is not installed: " << light.err;
  const auto heavy = run_geotext("outline --text H --font Inter --variation wght=800 --json");
  ASSERT_EQ(heavy.exit_code, 0) << heavy.err;
  const nlohmann::json a = nlohmann::json::parse(light.out), b = nlohmann::json::parse(heavy.out);
  EXPECT_EQ(a["font"]["variations"]["wght"], 200.0);
  EXPECT_EQ(b["font"]["variations"]["wght"], 800.0);
  EXPECT_GT(b["width"].get<double>(), a["width"].get<double>());
  EXPECT_NE(a["glyphs"][0]["contours"], b["glyphs"][0]["contours"]);
  const auto bad = run_geotext("outline --text H --font Inter --variation wght:800");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("expected AXIS=VALUE"), std::string::npos) << bad.err;
  const auto flat = run_geotext("outline --text H --font 'Liberation Sans' --variation wght=700");
  EXPECT_EQ(flat.exit_code, 1);
  EXPECT_NE(flat.err.find("is not a variable font"), std::string::npos) << flat.err;
}

TEST(CliFonts, HelpAndUnknownOption) {
  const auto help = run_geotext("fonts --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--json"), std::string::npos);
  const auto bad = run_geotext("fonts --bogus");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--bogus"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace geotext
