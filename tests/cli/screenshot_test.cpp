// `geotext --screenshot` under Xvfb: a project with embossed text on a sphere renders to a
// PNG whose text pixels have the text colour and whose model pixels are shaded. Skips when
// xvfb-run is not installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>


#include "core/export/save_mesh.h"
#include "core/geodesic/surface_query.h"
#include "core/mesh/make_shapes.h"
#include "core/project/project.h"
#include "tests/support/png_image.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {
namespace fs = std::filesystem;

bool have_xvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// The editor under xvfb-run. In a sanitizer build, leak checking is off for this process
// only: Mesa's GL driver leaks a few bytes whose stacks LSan cannot attribute to it.
std::string xvfb_editor() {
  return "ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\" xvfb-run -a -s '-screen 0 1024x768x24' " +
         std::string(GEOTEXT_BINARY);
}

using test::Image;
using test::read_png;

fs::path sphere_project(const fs::path& dir, double offset) {
  Mesh sphere = make_icosphere({.radius = 1.0, .subdivisions = 4});
  save_mesh(dir / "sphere.ply", sphere);
  SurfaceQuery q(sphere);
  Project p;
  p.mesh = dir / "sphere.ply";
  ProjectItem it;
  it.text = "GEO";
  it.size = 0.45;
  it.offset = offset;
  // An arc across the front of the sphere (+z faces the default camera side).
  for (double a : {-0.7, 0.0, 0.7}) {
    SnapResult s = q.closest_point({std::sin(a), -0.15, std::cos(a)});
    ProjectCurvePoint c;
    c.face = s.point.face;
    c.bary = s.point.bary;
    c.position = s.position;
    it.curve.push_back(c);
  }
  p.items.push_back(it);
  save_project(dir / "project.json", p);
  return dir / "project.json";
}

TEST(Screenshot, EmbossedTextHasTheTextColourAndTheModelIsShaded) {
  if (!GEOTEXT_WITH_EDITOR) GTEST_SKIP() << "built without the editor";
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  fs::path dir = test::make_temp_dir("screenshot");
  fs::path project = sphere_project(dir, 0.04);
  fs::path png = dir / "shot.png";
  std::string cmd = xvfb_editor() +
                    " --screenshot " + png.string() + " --size 480x360 " + project.string() +
                    " > " + (dir / "log.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << std::ifstream(dir / "log.txt").rdbuf();
  Image img = read_png(png);
  ASSERT_EQ(img.w, 480);
  ASSERT_EQ(img.h, 360);

  int text = 0, model = 0, background = 0;
  std::set<int> model_levels;
  for (size_t i = 0; i < img.px.size(); i += 3) {
    int R = img.px[i], G = img.px[i + 1], B = img.px[i + 2];
    if (R > 90 && R > G * 1.35 && G > B * 1.6) {
      ++text;  // orange: the text colour, shaded
    } else if (std::abs(R - G) < 16 && std::abs(G - B) < 22 && R > 60) {
      ++model;  // grey-blue model, lit
      model_levels.insert(R / 8);
    } else if (R < 55 && G < 55 && B < 60) {
      ++background;
    }
  }
  const int total = img.w * img.h;
  EXPECT_GT(text, total / 200) << "too few text-coloured pixels";
  EXPECT_GT(model, total / 10) << "the model is missing";
  EXPECT_GT(background, total / 20) << "no background around the model";
  // Shading: the sphere's lit pixels span many brightness levels.
  EXPECT_GE(model_levels.size(), 8u);
}

TEST(Screenshot, WithoutTextThereAreNoTextPixels) {
  if (!GEOTEXT_WITH_EDITOR) GTEST_SKIP() << "built without the editor";
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  fs::path dir = test::make_temp_dir("screenshot_plain");
  Mesh sphere = make_icosphere({.radius = 1.0, .subdivisions = 3});
  save_mesh(dir / "sphere.obj", sphere);
  fs::path png = dir / "plain.png";
  std::string cmd = xvfb_editor() +
                    " --screenshot " + png.string() + " --size 320x240 " +
                    (dir / "sphere.obj").string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  Image img = read_png(png);
  ASSERT_EQ(img.w, 320);
  int text = 0;
  for (size_t i = 0; i < img.px.size(); i += 3)
    if (img.px[i] > 90 && img.px[i] > img.px[i + 1] * 1.35 && img.px[i + 1] > img.px[i + 2] * 1.6)
      ++text;
  EXPECT_EQ(text, 0);
}

// A mesh whose own faces cross (two overlapping spheres) shows the faces of the crossing in
// the warning colour once the base check is done; one sphere alone shows none.
TEST(Screenshot, TheBasesOwnIntersectingFacesAreRed) {
  if (!GEOTEXT_WITH_EDITOR) GTEST_SKIP() << "built without the editor";
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  fs::path dir = test::make_temp_dir("screenshot_crossing");
  const Mesh one = make_icosphere({.radius = 1.0, .subdivisions = 3});
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  for (double x : {-0.5, 0.5}) {
    const int first = static_cast<int>(points.size());
    for (auto v : one.vertices()) points.push_back(to_glm(one.point(v)) + Vec3(x, 0, 0));
    for (auto f : one.faces()) {
      auto c = face_corners(one, f);
      triangles.push_back({c[0] + first, c[1] + first, c[2] + first});
    }
  }
  save_mesh(dir / "two.ply", mesh_from_triangles(points, triangles));
  save_mesh(dir / "one.ply", one);
  auto red_pixels = [&](const std::string& mesh) {
    const fs::path png = dir / (mesh + ".png");
    const std::string cmd = xvfb_editor() + " --screenshot " + png.string() + " --size 320x240 " +
                            (dir / mesh).string() + " > /dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << mesh;
    const Image img = read_png(png);
    int red = 0;
    for (size_t i = 0; i < img.px.size(); i += 3)
      red += img.px[i] > 80 && img.px[i] > 3 * img.px[i + 1] && img.px[i] > 3 * img.px[i + 2];
    return red;
  };
  EXPECT_GT(red_pixels("two.ply"), 200);
  EXPECT_EQ(red_pixels("one.ply"), 0);
  fs::remove_all(dir);
}

int luminance(const Image& img, int x, int y) {
  const unsigned char* p = &img.px[3 * (static_cast<size_t>(y) * img.w + x)];
  return (p[0] * 299 + p[1] * 587 + p[2] * 114) / 1000;
}

// Pixels of the model at least two pixels away from the background (the silhouette's
// anti-aliased blend left out), by the background colour of the top-left corner.
std::vector<bool> model_interior(const Image& img) {
  const int bg = luminance(img, 0, 0);
  std::vector<bool> model(img.px.size() / 3);
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x) model[y * img.w + x] = std::abs(luminance(img, x, y) - bg) > 4;
  std::vector<bool> inner(model.size(), false);
  for (int y = 2; y < img.h - 2; ++y)
    for (int x = 2; x < img.w - 2; ++x) {
      bool all = true;
      for (int dy = -2; dy <= 2 && all; ++dy)
        for (int dx = -2; dx <= 2 && all; ++dx) all = model[(y + dy) * img.w + x + dx];
      inner[y * img.w + x] = all;
    }
  return inner;
}

// The crease angle decides how the box's 90-degree edges shade: at the default 40 degrees
// each side is flat and its edges are steps; at 180 (every edge smooth, as the viewer shaded
// before crease normals) the normals are averaged across the edges and the shading runs on
// across them. The edges are where the sharp image steps; the same pixels of the round
// image, from the same view, are compared across them.
TEST(Screenshot, ABoxsEdgesShadeSharpAtTheCreaseAngleAndRoundWithout) {
  if (!GEOTEXT_WITH_EDITOR) GTEST_SKIP() << "built without the editor";
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  fs::path dir = test::make_temp_dir("screenshot_crease");
  save_mesh(dir / "box.ply", make_box({.size = {1, 1, 1}, .subdivisions = 4}));
  auto shot = [&](const std::string& crease) {
    const fs::path png = dir / ("crease" + crease + ".png");
    const std::string cmd = xvfb_editor() + " --screenshot " + png.string() +
                            " --size 320x240 --crease " + crease + " " +
                            (dir / "box.ply").string() + " > /dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << crease;
    return read_png(png);
  };
  const Image sharp = shot("40"), round = shot("180");
  ASSERT_EQ(sharp.w, 320);
  ASSERT_EQ(round.w, 320);
  const std::vector<bool> inner = model_interior(sharp);
  const int w = sharp.w;
  double across_sharp = 0, across_round = 0;
  int edges = 0;
  for (int y = 0; y < sharp.h; ++y)
    for (int x = 3; x + 3 < w; ++x) {
      if (!inner[y * w + x - 3] || !inner[y * w + x + 3]) continue;
      if (std::abs(luminance(sharp, x + 1, y) - luminance(sharp, x, y)) < 12) continue;
      ++edges;
      across_sharp += std::abs(luminance(sharp, x + 3, y) - luminance(sharp, x - 2, y));
      across_round += std::abs(luminance(round, x + 3, y) - luminance(round, x - 2, y));
    }
  ASSERT_GT(edges, 50) << "no edge between two sides of the box found";
  across_sharp /= edges;
  across_round /= edges;
  EXPECT_GT(across_sharp, 15) << "the box's edges are not shaded sharp";
  EXPECT_LT(across_round, across_sharp / 3)
      << "without creases the shading should run on across the edges: " << across_round
      << " vs " << across_sharp << " levels";
  fs::remove_all(dir);
}

// The view is drawn with 4x multisampling: along the slanted silhouette of a plate most
// pixels are blends of the plate and the background, not one or the other.
TEST(Screenshot, TheSilhouetteIsAntiAliased) {
  if (!GEOTEXT_WITH_EDITOR) GTEST_SKIP() << "built without the editor";
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  fs::path dir = test::make_temp_dir("screenshot_aa");
  save_mesh(dir / "plate.ply", make_box({.size = {2, 2, 0.05}, .subdivisions = 2}));
  const fs::path png = dir / "plate.png";
  const std::string cmd = xvfb_editor() + " --screenshot " + png.string() + " --size 320x240 " +
                          (dir / "plate.ply").string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Image img = read_png(png);
  ASSERT_EQ(img.w, 320);
  const int bg = luminance(img, 0, 0);
  const std::vector<bool> inner = model_interior(img);
  // Each row's first pixel that is not background, against the plate two pixels further in.
  int edges = 0, blended = 0;
  for (int y = 0; y < img.h; ++y)
    for (int x = 1; x + 3 < img.w; ++x) {
      if (std::abs(luminance(img, x, y) - bg) <= 4) continue;
      if (inner[y * img.w + x + 2]) {
        const int plate = luminance(img, x + 2, y), l = luminance(img, x, y);
        if (std::abs(plate - bg) > 40) {
          ++edges;
          const double t = double(l - bg) / (plate - bg);  // 0 background .. 1 plate
          blended += t > 0.1 && t < 0.9;
        }
      }
      break;
    }
  ASSERT_GT(edges, 40) << "no silhouette found";
  EXPECT_GT(blended, edges / 4) << blended << " of " << edges << " silhouette pixels blended";
  fs::remove_all(dir);
}

TEST(Screenshot, BadSizeIsAnInputError) {
  if (!GEOTEXT_WITH_EDITOR) GTEST_SKIP() << "built without the editor";
  auto r = test::run_geotext("--screenshot /tmp/x.png --size 12by4");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
  for (const char* bad : {"200", "-1", "forty", ""}) {
    r = test::run_geotext(std::string("--screenshot /tmp/x.png --crease '") + bad + "'");
    EXPECT_EQ(r.exit_code, 1) << bad;
    EXPECT_NE(r.err.find("--crease must be an angle in degrees from 0 to 180"), std::string::npos)
        << r.err;
  }
}

// A CLI-only build says what it is instead of failing obscurely.
TEST(Screenshot, ACliOnlyBuildSaysItHasNoEditor) {
  if (GEOTEXT_WITH_EDITOR) GTEST_SKIP() << "built with the editor";
  auto r = test::run_geotext("--screenshot /tmp/x.png");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("GEOTEXT_BUILD_EDITOR=OFF"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace geotext
