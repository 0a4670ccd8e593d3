#include "core/project/project.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <sstream>

#include "core/base/errors.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

json sample_doc() {
  return json::parse(R"({
    "version": 1, "mesh": "meshes/bunny.ply", "editor_camera": {"fov": 45},
    "items": [ { "text": "GeoText", "font": "Liberation Sans", "size": 0.5,
                 "mapping": "dynamic", "offset": -0.05, "text_only": true, "spacing": 0.1,
                 "start": 0.25, "align": "center", "samples": 6, "colour": "#ff0000",
                 "fit": true, "closed": true, "normal_mode": "average",
                 "curve": [ { "face": 12, "bary": [0.2, 0.3, 0.5], "position": [1, 2, 3],
                              "pinned": true },
                            { "position": [4, 5, 6] } ] } ] })");
}

// Parses `doc` and returns the InputError message ("" if it loaded).
std::string parse_error(const json& doc) {
  try {
    parse_project(doc, "/base", "p.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Project, ParsesEveryField) {
  Project p = parse_project(sample_doc(), "/base/dir", "p.json");
  EXPECT_EQ(p.version, 1);
  EXPECT_EQ(p.mesh, fs::path("/base/dir/meshes/bunny.ply"));
  ASSERT_EQ(p.items.size(), 1u);
  const ProjectItem& it = p.items[0];
  EXPECT_EQ(it.text, "GeoText");
  EXPECT_EQ(it.font, "Liberation Sans");
  EXPECT_DOUBLE_EQ(it.size, 0.5);
  EXPECT_EQ(it.mapping, Mapping::Dynamic);
  EXPECT_DOUBLE_EQ(it.offset, -0.05);
  EXPECT_TRUE(it.text_only);
  EXPECT_DOUBLE_EQ(it.spacing, 0.1);
  EXPECT_DOUBLE_EQ(it.start, 0.25);
  EXPECT_EQ(it.align, Align::Center);
  EXPECT_EQ(it.samples, 6);
  EXPECT_TRUE(it.fit);
  EXPECT_TRUE(it.closed);
  EXPECT_EQ(it.normal_mode, OffsetNormals::GlyphAverage);
  ASSERT_EQ(it.curve.size(), 2u);
  EXPECT_EQ(it.curve[0].face, 12);
  EXPECT_EQ(it.curve[0].bary, Vec3(0.2, 0.3, 0.5));
  EXPECT_EQ(it.curve[0].position, Vec3(1, 2, 3));
  EXPECT_EQ(it.curve[1].face, -1);  // no face/bary: snapped from position later
  EXPECT_EQ(it.curve[1].position, Vec3(4, 5, 6));
}

TEST(Project, DefaultsForOptionalFields) {
  json doc = json::parse(R"({"version": 1, "mesh": "m.ply",
      "items": [{"text": "A", "curve": [{"position": [0, 0, 0]}]}]})");
  Project p = parse_project(doc, "/b", "p.json");
  const ProjectItem& it = p.items[0];
  EXPECT_EQ(it.font, "");
  EXPECT_DOUBLE_EQ(it.size, 1.0);
  EXPECT_EQ(it.mapping, Mapping::Static);
  EXPECT_DOUBLE_EQ(it.offset, 0.1);
  EXPECT_FALSE(it.text_only);
  EXPECT_FALSE(it.fit);
  EXPECT_FALSE(it.closed);
  EXPECT_EQ(it.align, Align::Start);
  EXPECT_EQ(it.samples, 4);
  EXPECT_EQ(it.normal_mode, OffsetNormals::Smooth);
  EXPECT_EQ(p.unit, LengthUnit::Millimeter);  // files from before units read as mm
}

TEST(Project, LogoVariationsAndLineSpacingAreReadAndWritten) {
  json doc = sample_doc();
  doc["items"][0]["text"] = "";
  doc["items"][0]["svg"] = "logos/mark.svg";
  doc["items"][0]["variations"] = {{"wght", 700}, {"wdth", 80.5}};
  doc["items"][0]["line_spacing"] = 1.25;
  Project p = parse_project(doc, "/base/dir", "p.json");
  const ProjectItem& it = p.items[0];
  EXPECT_EQ(it.svg, fs::path("/base/dir/logos/mark.svg"));
  EXPECT_EQ(it.text, "");  // a logo needs no text
  ASSERT_EQ(it.variations.size(), 2u);
  EXPECT_EQ(it.variations[0], (FontVariation{"wdth", 80.5}));  // JSON object order: by tag
  EXPECT_EQ(it.variations[1], (FontVariation{"wght", 700}));
  EXPECT_DOUBLE_EQ(it.line_spacing, 1.25);

  json out = project_to_json(p, "/base");
  EXPECT_EQ(out["items"][0]["svg"], "dir/logos/mark.svg");  // relative to the new folder
  EXPECT_EQ(out["items"][0]["variations"]["wght"], 700.0);
  EXPECT_EQ(out["items"][0]["line_spacing"], 1.25);
  Project again = parse_project(out, "/base", "p.json");
  EXPECT_EQ(again.items[0].svg, it.svg);
  EXPECT_EQ(again.items[0].variations, it.variations);

  // A text item writes neither key; defaults are the font's own instance and single spacing.
  Project plain = parse_project(sample_doc(), "/base", "p.json");
  EXPECT_TRUE(plain.items[0].svg.empty());
  EXPECT_TRUE(plain.items[0].variations.empty());
  EXPECT_DOUBLE_EQ(plain.items[0].line_spacing, 1.0);
  json plain_out = project_to_json(plain, "/base");
  EXPECT_FALSE(plain_out["items"][0].contains("svg"));
  EXPECT_FALSE(plain_out["items"][0].contains("variations"));
}

TEST(Project, TheUnitIsReadAndWritten) {
  json doc = sample_doc();
  doc["unit"] = "in";
  Project p = parse_project(doc, "/base", "p.json");
  EXPECT_EQ(p.unit, LengthUnit::Inch);
  EXPECT_EQ(project_to_json(p, "/base")["unit"], "in");
  p.unit = LengthUnit::Centimeter;
  EXPECT_EQ(parse_project(project_to_json(p, "/base"), "/base", "p.json").unit, LengthUnit::Centimeter);
}

TEST(Project, RoundTripKeepsUnknownKeysAndValues) {
  auto dir = test::make_temp_dir("project_rt");
  Project p = parse_project(sample_doc(), dir, "p.json");
  save_project(dir / "p.json", p);
  json saved = json::parse(read_text(dir / "p.json"));
  EXPECT_EQ(saved["mesh"], "meshes/bunny.ply");  // relative to the project file again
  EXPECT_EQ(saved["editor_camera"]["fov"], 45);
  EXPECT_EQ(saved["items"][0]["colour"], "#ff0000");
  EXPECT_EQ(saved["items"][0]["curve"][0]["pinned"], true);
  EXPECT_FALSE(saved["items"][0]["curve"][1].contains("face"));

  Project q = load_project(dir / "p.json");
  EXPECT_EQ(q.mesh, p.mesh);
  ASSERT_EQ(q.items.size(), 1u);
  EXPECT_EQ(q.items[0].text, p.items[0].text);
  EXPECT_EQ(q.items[0].mapping, p.items[0].mapping);
  EXPECT_EQ(q.items[0].curve[0].bary, p.items[0].curve[0].bary);
  // Saving what was loaded gives the identical document.
  EXPECT_EQ(project_to_json(q, dir), saved);
  fs::remove_all(dir);
}

TEST(Project, EditedValuesWinOverTheRawObject) {
  Project p = parse_project(sample_doc(), "/b", "p.json");
  p.items[0].size = 2.0;
  p.items[0].mapping = Mapping::Static;
  p.items[0].curve[0].face = -1;  // re-snapped point without a face
  json out = project_to_json(p, "/b");
  EXPECT_EQ(out["items"][0]["size"], 2.0);
  EXPECT_EQ(out["items"][0]["mapping"], "static");
  EXPECT_FALSE(out["items"][0]["curve"][0].contains("bary"));
  EXPECT_EQ(out["items"][0]["curve"][0]["pinned"], true);
}

TEST(Project, MeshPathIsRelativeToWhereTheProjectIsSaved) {
  auto dir = test::make_temp_dir("project_rel");
  Project p;
  p.mesh = dir / "models" / "m.ply";
  fs::create_directories(dir / "sub");
  save_project(dir / "sub" / "p.json", p);
  EXPECT_EQ(json::parse(read_text(dir / "sub" / "p.json"))["mesh"], "../models/m.ply");
  EXPECT_EQ(load_project(dir / "sub" / "p.json").mesh, p.mesh);
  fs::remove_all(dir);
}

TEST(Project, NewerVersionIsRefused) {
  json doc = sample_doc();
  doc["version"] = 2;
  std::string msg = parse_error(doc);
  EXPECT_NE(msg.find("version 2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("update geotext"), std::string::npos) << msg;
}

TEST(Project, WrongFieldsAreNamed) {
  struct Case {
    const char* pointer;  // JSON pointer of the field to break
    json value;
    const char* expected;
  };
  const Case cases[] = {
      {"/items/0/size", -1, "items[0].size must be a positive number"},
      {"/items/0/size", "big", "items[0].size must be a positive number"},
      {"/items/0/offset", "x", "items[0].offset must be a finite number"},
      {"/items/0/mapping", "wavy", "items[0].mapping must be \"static\" or \"dynamic\""},
      {"/items/0/align", 3, "items[0].align must be \"start\", \"center\" or \"end\""},
      {"/items/0/normal_mode", "face", "items[0].normal_mode must be"},
      {"/items/0/samples", 0, "items[0].samples must be an integer >= 1"},
      {"/items/0/samples", 2.5, "items[0].samples must be an integer >= 1"},
      {"/items/0/text_only", "yes", "items[0].text_only must be true or false"},
      {"/items/0/text", "", "items[0].text must not be empty"},
      {"/items/0/curve", 5, "items[0].curve must be an array of points"},
      {"/items/0/curve/0/bary", json::array({1, 0}), "items[0].curve[0].bary must be three"},
      {"/items/0/curve/0/face", -3, "items[0].curve[0].face must be an integer >= 0"},
      {"/items/0/curve/1/position", json::array({1, "a", 3}),
       "items[0].curve[1].position must be [x, y, z]"},
      {"/items/0/font", 7, "items[0].font must be a string"},
      {"/items/0/svg", 3, "items[0].svg must be a string"},
      {"/items/0/variations", 700, "items[0].variations must be an object of axis tags"},
      {"/items/0/variations", json{{"weight", 700}}, "has axis 'weight': axis tags are four"},
      {"/items/0/variations", json{{"wght", "bold"}}, "items[0].variations.wght must be a finite"},
      {"/items/0/line_spacing", 0, "items[0].line_spacing must be a positive number"},
      {"/items", json::object(), "items must be an array"},
      {"/mesh", "", "mesh must be a non-empty path"},
      {"/version", "1", "version must be a positive integer"},
      {"/unit", "furlong", "unit must be a length unit: mm, cm, m, in, ft or um (got 'furlong')"},
      {"/unit", 25.4, "unit must be a length unit"},
  };
  for (const auto& c : cases) {
    json doc = sample_doc();
    doc[json::json_pointer(c.pointer)] = c.value;
    std::string msg = parse_error(doc);
    EXPECT_NE(msg.find(c.expected), std::string::npos)
        << c.pointer << ": got '" << msg << "'";
    EXPECT_EQ(msg.rfind("p.json: ", 0), 0u) << msg;  // names the file
  }
}

TEST(Project, MissingFieldsAreNamed) {
  const std::pair<const char*, const char*> cases[] = {
      {"/items/0/text", "items[0].text is missing"},
      {"/items/0/curve", "items[0].curve is missing"},
      {"/items/0/curve/0/position", "items[0].curve[0].position is missing"},
      {"/mesh", "mesh is missing"},
      {"/version", "version is missing"},
  };
  for (const auto& [pointer, expected] : cases) {
    json doc = sample_doc();
    json::json_pointer ptr(pointer);
    doc[ptr.parent_pointer()].erase(ptr.back());
    std::string msg = parse_error(doc);
    EXPECT_NE(msg.find(expected), std::string::npos) << pointer << ": got '" << msg << "'";
  }
  // bary without face is incomplete, not silently ignored.
  json doc = sample_doc();
  doc["items"][0]["curve"][0].erase("face");
  EXPECT_NE(parse_error(doc).find("items[0].curve[0].face is missing"), std::string::npos);
}

TEST(Project, BadFilesAreIoErrors) {
  auto dir = test::make_temp_dir("project_bad");
  EXPECT_THROW(load_project(dir / "absent.json"), IoError);
  EXPECT_THROW(load_project(dir), IoError);
  write_text(dir / "broken.json", "{\"version\": 1, ");
  try {
    load_project(dir / "broken.json");
    ADD_FAILURE() << "broken JSON loaded";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos);
  }
  write_text(dir / "array.json", "[1, 2]");
  EXPECT_THROW(load_project(dir / "array.json"), InputError);
  fs::remove_all(dir);
}

TEST(Project, FailedSaveLeavesNothingAndKeepsTheOldFile) {
  auto dir = test::make_temp_dir("project_save");
  Project p = parse_project(sample_doc(), dir, "p.json");
  EXPECT_THROW(save_project(dir / "missing_dir" / "p.json", p), IoError);
  EXPECT_THROW(save_project(dir, p), IoError);  // a directory is not a file
  write_text(dir / "keep.json", "old");
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  bool writable_anyway = ::access(dir.c_str(), W_OK) == 0;  // running as root
  if (!writable_anyway) {
    EXPECT_THROW(save_project(dir / "keep.json", p), IoError);
    EXPECT_EQ(read_text(dir / "keep.json"), "old");
  }
  fs::permissions(dir, fs::perms::owner_all);
  size_t files = 0;
  for (auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);  // only keep.json: no temporary left behind
  fs::remove_all(dir);
}

}  // namespace
}  // namespace geotext
