// `geotext emboss` end to end: every output format, the report, outlines and project files,
// text-only, and the bad inputs (each one message, exit 1, no output left).
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/export/save_mesh.h"
#include "core/mesh/load_mesh.h"
#include "core/mesh/make_shapes.h"
#include "core/mesh/mesh_info.h"
#include "core/project/project.h"
#include "tests/support/crossing_boxes.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

namespace fs = std::filesystem;
using test::run_geotext;

// A closed 4 x 4 x 1 box (top face z = 0.5) saved as PLY in a fresh folder.
struct BoxDir {
  fs::path dir = test::make_temp_dir("emboss");
  fs::path mesh = dir / "box.ply";
  BoxDir() { save_mesh(mesh, make_box({.size = {4, 4, 1}, .subdivisions = 8})); }
  ~BoxDir() { fs::remove_all(dir); }
  std::string q(const std::string& name) const { return "'" + (dir / name).string() + "'"; }
  // Every regular file in the folder but the inputs.
  std::set<std::string> outputs(const std::set<std::string>& inputs = {"box.ply"}) const {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(dir))
      if (!inputs.count(e.path().filename().string())) out.insert(e.path().filename().string());
    return out;
  }
};

const char* kCurve = "--curve '-1.8,0,0.5;0,0.2,0.5;1.8,0,0.5'";

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(Emboss, WritesEveryFormatWithTheReportedFaces) {
  BoxDir box;
  for (const char* ext : {"glb", "gltf", "obj", "ply", "stl", "off"}) {
    SCOPED_TRACE(ext);
    std::string out = std::string("out.") + ext, rep = std::string("r_") + ext + ".json";
    auto r = run_geotext("emboss --mesh " + box.q("box.ply") + " --text GeoText " + kCurve +
                         " --size 0.6 --offset 0.05 --out " + box.q(out) + " --report " +
                         box.q(rep));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    nlohmann::json report = read_json(box.dir / rep);
    EXPECT_EQ(report["output"]["closed"], true);
    EXPECT_EQ(report["output"]["manifold"], true);
    LoadedMesh back = load_mesh(box.dir / out);
    EXPECT_EQ(static_cast<int>(back.mesh.n_faces()), report["counts"]["output_faces"].get<int>());
    MeshInfo info = compute_mesh_info(back.mesh, &back.report);
    EXPECT_TRUE(info.closed);
    EXPECT_EQ(info.non_manifold_vertices, 0);
    ASSERT_TRUE(info.volume.has_value());
    EXPECT_GT(*info.volume, 16.0);  // the box plus embossed text
  }
}

TEST(Emboss, ReportOutlinesAndProjectFiles) {
  BoxDir box;
  auto r = run_geotext("emboss --mesh " + box.q("box.ply") + " --text LO " + kCurve +
                       " --size 0.8 --offset -0.04 --mapping dynamic --align center"
                       " --out " + box.q("out.glb") + " --report " + box.q("r.json") +
                       " --outlines " + box.q("o.json") + " --save-project " + box.q("p.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 glyphs"), std::string::npos) << r.out;
  nlohmann::json rep = read_json(box.dir / "r.json");
  for (const char* k : {"outline_mapping", "curve_generation", "text_generation",
                        "self_intersection", "collision", "total", "load", "export"})
    EXPECT_TRUE(rep["times_ms"].contains(k)) << k;
  EXPECT_EQ(rep["counts"]["glyphs"], 2);
  EXPECT_GT(rep["counts"]["faces_cut"].get<int>(), 0);
  EXPECT_GT(rep["counts"]["text_faces"].get<int>(), 0);
  EXPECT_GT(rep["counts"]["boundary_vertices"].get<int>(), 0);
  EXPECT_EQ(rep["items"][0]["mapping"], "dynamic");
  EXPECT_LT(rep["items"][0]["volume_change"].get<double>(), 0.0);  // engraved
  ASSERT_EQ(rep["items"][0]["curve_points"].size(), 3u);
  EXPECT_NEAR(rep["items"][0]["curve_points"][1]["distance"].get<double>(), 0.0, 1e-12);
  EXPECT_EQ(rep["outputs"].size(), 4u);

  nlohmann::json outlines = read_json(box.dir / "o.json");
  ASSERT_EQ(outlines["items"].size(), 1u);
  const auto& glyphs = outlines["items"][0]["glyphs"];
  ASSERT_EQ(glyphs.size(), 2u);
  EXPECT_EQ(glyphs[1]["text"], "O");
  ASSERT_EQ(glyphs[1]["contours"].size(), 2u);
  EXPECT_EQ(glyphs[1]["contours"][0]["winding"].get<int>() * glyphs[1]["contours"][1]["winding"].get<int>(), -1);
  for (const char* k : {"origin", "frame", "start", "shift", "box"})
    EXPECT_TRUE(glyphs[0].contains(k)) << k;

  Project p = load_project(box.dir / "p.json");
  EXPECT_EQ(read_json(box.dir / "p.json")["mesh"], "box.ply");
  ASSERT_EQ(p.items.size(), 1u);
  EXPECT_EQ(p.items[0].text, "LO");
  EXPECT_EQ(p.items[0].mapping, Mapping::Dynamic);
  EXPECT_EQ(p.items[0].align, Align::Center);
  EXPECT_DOUBLE_EQ(p.items[0].offset, -0.04);
  ASSERT_EQ(p.items[0].curve.size(), 3u);
  EXPECT_GE(p.items[0].curve[0].face, 0);
}

TEST(Emboss, TextOnlyWritesAClosedTextSolidAlone) {
  BoxDir box;
  auto r = run_geotext("emboss --mesh " + box.q("box.ply") + " --text L " + kCurve +
                       " --size 0.8 --offset 0.05 --text-only --out " + box.q("t.obj"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  LoadedMesh back = load_mesh(box.dir / "t.obj");
  MeshInfo info = compute_mesh_info(back.mesh, &back.report);
  EXPECT_TRUE(info.closed);
  EXPECT_EQ(info.components, 1);
  ASSERT_TRUE(info.volume.has_value());
  EXPECT_GT(*info.volume, 0.0);
  EXPECT_LT(info.bbox.extent().x, 1.0);  // the letter, not the 4-unit box
}

TEST(Emboss, HelpDescribesEveryOption) {
  auto r = run_geotext("emboss --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* opt : {"--mesh", "--text", "--curve", "--font", "--size", "--fit", "--mapping",
                          "--offset", "--text-only", "--start", "--align", "--spacing",
                          "--samples", "--normal-mode", "--closed", "--out", "--outlines",
                          "--report", "--save-project", "--allow-intersections", "--svg"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

// Runs emboss with every output requested and expects exit 1, one line naming `expected`
// on stderr, and no file left besides the inputs.
void expect_refused(const BoxDir& box, const std::string& args, const std::string& expected,
                    const std::set<std::string>& inputs = {"box.ply"}) {
  auto r = run_geotext("emboss " + args + " --report " + box.q("r.json") + " --outlines " +
                       box.q("o.json") + " --save-project " + box.q("p.json"));
  EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << "expected '" << expected << "' in: " << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_TRUE(box.outputs(inputs).empty()) << args << ": left " << *box.outputs(inputs).begin();
}

// A logo instead of text: the bundled sample, written with a project that keeps it (relative
// to the project file) and that `geotext build` rebuilds to the same mesh.
TEST(EmbossLogo, SvgIsEmbossedSavedAndRebuilt) {
  BoxDir box;
  const std::string logo = std::string(GEOTEXT_SOURCE_DIR) + "/assets/logo.svg";
  auto r = run_geotext("emboss --mesh " + box.q("box.ply") + " --svg '" + logo + "' " + kCurve +
                       " --size 0.8 --offset 0.05 --out " + box.q("out.off") + " --report " +
                       box.q("r.json") + " --save-project " + box.q("p.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rep = read_json(box.dir / "r.json");
  ASSERT_EQ(rep["items"].size(), 1u);
  EXPECT_EQ(rep["items"][0]["svg"], logo);
  EXPECT_EQ(rep["items"][0]["text"], "");
  EXPECT_TRUE(rep["valid_solid"].get<bool>());
  const nlohmann::json proj = read_json(box.dir / "p.json");
  const std::string saved = proj["items"][0]["svg"];
  EXPECT_EQ(fs::weakly_canonical(box.dir / saved), fs::weakly_canonical(logo));
  const Project loaded = load_project(box.dir / "p.json");
  EXPECT_EQ(fs::weakly_canonical(loaded.items.at(0).svg), fs::weakly_canonical(logo));

  auto b = run_geotext("build " + box.q("p.json") + " --out " + box.q("b.off"));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const MeshInfo first = compute_mesh_info(load_mesh(box.dir / "out.off").mesh);
  const MeshInfo again = compute_mesh_info(load_mesh(box.dir / "b.off").mesh);
  EXPECT_EQ(first.faces, again.faces);
  EXPECT_GT(first.faces, compute_mesh_info(load_mesh(box.mesh).mesh).faces);  // the logo was cut in
}

TEST(EmbossLogo, TextAndSvgTogetherOrNeitherAreRefused) {
  BoxDir box;
  const std::string logo = std::string(GEOTEXT_SOURCE_DIR) + "/assets/logo.svg";
  expect_refused(box, "--mesh " + box.q("box.ply") + " --text L --svg '" + logo + "' " + kCurve +
                          " --out " + box.q("out.glb"),
                 "either --text or --svg");
  expect_refused(box, "--mesh " + box.q("box.ply") + " " + kCurve + " --out " + box.q("out.glb"),
                 "--svg LOGO.svg");
}

TEST(EmbossLogo, BadSvgIsNamedWithTheElement) {
  BoxDir box;
  {
    std::ofstream o(box.dir / "bad.svg");
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\">\n<rect width=\"1\" height=\"1\"/>\n"
         "<path d=\"M 0 0 L 1 0 L 1 1 Q 1\"/>\n</svg>\n";
    std::ofstream e(box.dir / "empty.svg");
    e << "<svg xmlns=\"http://www.w3.org/2000/svg\"><rect width=\"1\" height=\"1\" fill=\"none\"/></svg>";
  }
  const std::set<std::string> inputs = {"box.ply", "bad.svg", "empty.svg"};
  expect_refused(box, "--mesh " + box.q("box.ply") + " --svg " + box.q("bad.svg") + " " + kCurve +
                          " --out " + box.q("out.glb"),
                 "bad.svg: <path> 1 (line 3): bad path data at 'Q 1'", inputs);
  expect_refused(box, "--mesh " + box.q("box.ply") + " --svg " + box.q("empty.svg") + " " + kCurve +
                          " --out " + box.q("out.glb"),
                 "empty.svg has no filled shapes", inputs);
  expect_refused(box, "--mesh " + box.q("box.ply") + " --svg " + box.q("none.svg") + " " + kCurve +
                          " --out " + box.q("out.glb"),
                 "none.svg", inputs);
}

TEST(EmbossBadInput, CurveOffTheSurface) {
  BoxDir box;
  expect_refused(box, "--mesh " + box.q("box.ply") + " --text L --curve '-1,0,0.5;1,0,3'" +
                          " --out " + box.q("out.glb"),
                 "--curve point 2 (1, 0, 3) is 2.5 from the surface");
}

TEST(EmbossBadInput, TextRunningOffAnOpenBoundary) {
  BoxDir box;
  save_mesh(box.dir / "plane.obj", make_plane({.size_x = 4, .size_y = 4, .res_x = 16, .res_y = 16}));
  expect_refused(box, "--mesh " + box.q("plane.obj") +
                          " --text GeoText --curve '-1.9,-1.95,0;1.9,-1.95,0' --size 1"
                          " --out " + box.q("out.glb"),
                 "boundary", {"box.ply", "plane.obj"});
}

TEST(EmbossBadInput, NonManifoldRegionUnderTheText) {
  BoxDir box;
  // A 4 x 4 plane whose OBJ starts with a fin on an interior edge under the text: the edge
  // then has three faces, so the loader drops one of the plane's faces and leaves a hole.
  Mesh plane = make_plane({.size_x = 4, .size_y = 4, .res_x = 16, .res_y = 16});
  std::ostringstream obj;
  for (auto v : plane.vertices()) {
    auto p = plane.point(v);
    obj << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  obj << "v 0 0 1\n";
  // The plane edge nearest the origin-side of the glyph: two vertices of the face under (0.1, 0.4).
  int fin_a = -1, fin_b = -1;
  for (auto f : plane.faces()) {
    auto c = face_corners(plane, f);
    Vec3 centre = (point(plane, c[0]) + point(plane, c[1]) + point(plane, c[2])) / 3.0;
    if (glm::length(centre - Vec3(0.1, 0.4, 0)) < 0.15) {
      fin_a = c[0];
      fin_b = c[1];
      break;
    }
  }
  ASSERT_GE(fin_a, 0);
  obj << "f " << fin_a + 1 << " " << fin_b + 1 << " " << plane.n_vertices() + 1 << "\n";
  for (auto f : plane.faces()) {
    auto c = face_corners(plane, f);
    obj << "f " << c[0] + 1 << " " << c[1] + 1 << " " << c[2] + 1 << "\n";
  }
  std::ofstream(box.dir / "fin.obj") << obj.str();
  expect_refused(box, "--mesh " + box.q("fin.obj") + " --font 'DejaVu Sans' --text '\u2588'" +
                          " --curve '-1,0,0;1,0,0' --size 1.5 --offset 0.05 --out " + box.q("out.glb"),
                 "not manifold", {"box.ply", "fin.obj"});
}

TEST(EmbossBadInput, NaNAndAbsurdOffsets) {
  BoxDir box;
  const std::string base = "--mesh " + box.q("box.ply") + " --text L " + kCurve + " --size 0.8";
  expect_refused(box, base + " --offset nan --out " + box.q("out.glb"), "--offset expects a finite number");
  expect_refused(box, base + " --offset 1e9 --out " + box.q("out.glb"),
                 "offset 1e+09 is larger than the mesh's bounding-box diagonal");
  expect_refused(box, base + " --offset -100 --out " + box.q("out.glb"),
                 "offset -100 is larger than the mesh's bounding-box diagonal");
}

TEST(EmbossBadInput, UnwritableOutputPaths) {
  BoxDir box;
  const std::string base = "--mesh " + box.q("box.ply") + " --text L " + kCurve + " --size 0.8";
  expect_refused(box, base + " --out " + box.q("missing/out.glb"), "does not exist");
  fs::create_directory(box.dir / "sub");
  expect_refused(box, base + " --out " + box.q("sub"), "unknown mesh format", {"box.ply", "sub"});
  expect_refused(box, base + " --out " + box.q("out.xyz"), "unknown mesh format", {"box.ply", "sub"});
  // A report that can only fail once the mesh is written: nothing may remain.
  auto r = run_geotext("emboss " + base + " --out " + box.q("out.glb") + " --outlines " +
                       box.q("o.json") + " --report /proc/self/r.json");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("r.json"), std::string::npos) << r.err;
  EXPECT_TRUE(box.outputs({"box.ply", "sub"}).empty()) << *box.outputs({"box.ply", "sub"}).begin();
}

TEST(EmbossBadInput, OptionMistakes) {
  BoxDir box;
  const std::string base = "--mesh " + box.q("box.ply") + " --text L " + kCurve;
  expect_refused(box, base + " --size 1 --fit", "either --size or --fit");
  expect_refused(box, base + " --fit", "--fit needs an explicit --offset");
  expect_refused(box, base + " --mapping wavy", "mapping must be 'static' or 'dynamic'");
  expect_refused(box, base + " --normal-mode face", "normal mode must be 'smooth', 'vertex' or 'average'");
  expect_refused(box, "--mesh " + box.q("box.ply") + " --text L --curve '0,0,0.5'",
                 "at least two points");
  expect_refused(box, "--mesh " + box.q("nothing.ply") + " --text L " + kCurve, "nothing.ply");
  expect_refused(box, base + " --size 0.8 --text-only --offset 0 --out " + box.q("t.stl"),
                 "offset");
}

// An engraving deeper than the box is thick (1) pierces its bottom: refused with the glyph,
// what it meets and the largest valid depth (which must lie between 0 and the thickness),
// nothing written; --allow-intersections writes it with the warning and says so.
TEST(Emboss, InvalidSolidIsRefusedUnlessAllowed) {
  BoxDir box;
  const std::string base = "emboss --mesh " + box.q("box.ply") + " --text L " + kCurve +
                           " --size 1.2 --offset -1.5";
  auto r = run_geotext(base + " --out " + box.q("out.ply") + " --report " + box.q("r.json"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("'L' (glyph 0) meets the far side of a thin part"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the largest engrave offset valid there is -"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--allow-intersections"), std::string::npos) << r.err;
  EXPECT_TRUE(box.outputs().empty()) << *box.outputs().begin();

  r = run_geotext(base + " --allow-intersections --out " + box.q("out.ply") + " --report " +
                  box.q("r.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("SELF-INTERSECTING"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("warning: items[0]: the engraved text is not a valid solid"), std::string::npos) << r.err;
  const auto rep = read_json(box.dir / "r.json");
  const auto& item = rep["items"][0];
  EXPECT_FALSE(rep["valid_solid"].get<bool>());
  EXPECT_FALSE(item["valid_solid"].get<bool>());
  EXPECT_GT(item["self_intersection_pairs"].get<int>(), 0);
  const double best = item["max_valid_offset"].get<double>();
  EXPECT_LT(best, 0.0);
  EXPECT_GT(best, -1.5);
  EXPECT_FALSE(item["collisions"].empty());

  // Just above the largest valid depth the same text is a valid solid.
  r = run_geotext("emboss --mesh " + box.q("box.ply") + " --text L " + kCurve + " --size 1.2 --offset " +
                  std::to_string(0.99 * best) + " --out " + box.q("ok.ply") + " --report " + box.q("ok.json"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("no self-intersection (exact check)"), std::string::npos) << r.out;
  EXPECT_TRUE(read_json(box.dir / "ok.json")["items"][0]["valid_solid"].get<bool>());
}

// A mesh whose own faces cross (a cube through the box's side, far from the text): the text
// is fine, but the output would not be a valid solid, so nothing is written unless allowed;
// `info` counts the same pairs.
TEST(Emboss, ASelfIntersectingMeshIsRefusedUnlessAllowed) {
  BoxDir box;
  save_mesh(box.dir / "crossing.ply", test::box_with_a_cube_through_its_side());
  const std::set<std::string> inputs = {"box.ply", "crossing.ply"};
  auto info = run_geotext("info --json " + box.q("crossing.ply"));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const int pairs = nlohmann::json::parse(info.out)["self_intersection_pairs"].get<int>();
  EXPECT_GT(pairs, 0);
  EXPECT_EQ(nlohmann::json::parse(run_geotext("info --json " + box.q("box.ply")).out)
                ["self_intersection_pairs"],
            0);

  const std::string base = "emboss --mesh " + box.q("crossing.ply") + " --text L " + kCurve +
                           " --size 1.2 --offset 0.1 --out " + box.q("out.ply") + " --report " +
                           box.q("r.json");
  auto r = run_geotext(base);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("the input mesh (crossing.ply) is not a valid solid: " +
                       std::to_string(pairs) + " pairs of its own faces intersect"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("repair the mesh first; nothing was written (--allow-intersections"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(box.outputs(inputs).empty()) << *box.outputs(inputs).begin();

  r = run_geotext(base + " --allow-intersections");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("SELF-INTERSECTING"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("warning: the input mesh (crossing.ply) is not a valid solid"),
            std::string::npos)
      << r.err;
  const auto rep = read_json(box.dir / "r.json");
  EXPECT_FALSE(rep["valid_solid"].get<bool>());
  EXPECT_TRUE(rep["items"][0]["valid_solid"].get<bool>());
  EXPECT_EQ(rep["mesh"]["self_intersection_pairs"], pairs);
  EXPECT_TRUE(fs::exists(box.dir / "out.ply"));
}

}  // namespace
}  // namespace geotext
