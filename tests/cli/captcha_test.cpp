// `geotext captcha` on the bunny: valid PNGs of the asked size, pairwise different, each
// showing its word (against the same view drawn with --no-text), answers.json naming the
// files and reproduced by the same seed; bad input and a missing OpenGL are clear errors
// that write nothing. Needs an OpenGL 3.3 context (Mesa's EGL, else xvfb-run); skips
// without one.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/export/save_mesh.h"
#include "core/mesh/make_shapes.h"
#include "tests/support/png_image.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {
namespace fs = std::filesystem;

bool have_xvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using test::Image;
using test::read_png;

// Pixels whose colour differs by more than 24 levels in some channel.
int differing_pixels(const Image& a, const Image& b) {
  int n = 0;
  for (size_t i = 0; i + 2 < a.px.size() && i + 2 < b.px.size(); i += 3)
    n += std::abs(a.px[i] - b.px[i]) > 24 || std::abs(a.px[i + 1] - b.px[i + 1]) > 24 ||
         std::abs(a.px[i + 2] - b.px[i + 2]) > 24;
  return n;
}

std::string bunny() { return (test::assets_dir() / "bunny.ply").string(); }

// In a sanitizer build, leak checking is off for the processes that make a GL context:
// Mesa's drivers leak a few bytes whose stacks LSan cannot attribute to them.
const std::string kNoLeakCheck = "ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\" ";
const std::string kXvfb = "xvfb-run -a -s '-screen 0 640x480x24' ";

test::CommandResult run_shell(const std::string& prefix, const std::string& args) {
  const fs::path dir = test::make_temp_dir("captcha_run");
  const std::string cmd = kNoLeakCheck + prefix + "'" + GEOTEXT_BINARY + "' " + args + " >'" +
                          (dir / "out").string() + "' 2>'" + (dir / "err").string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  test::CommandResult r;
  r.exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  return r;
}

// How to run geotext with a GL context here: directly (EGL; an empty prefix), else under
// xvfb-run; nullopt when neither works (the tests then skip).
const std::optional<std::string>& gl_prefix() {
  static const std::optional<std::string> prefix = []() -> std::optional<std::string> {
    const fs::path dir = test::make_temp_dir("captcha_probe");
    const std::string args = "captcha --mesh " + bunny() + " --count 1 --size 64x64 --out " +
                             (dir / "out").string();
    if (run_shell("", args).exit_code == 0) return "";
    if (have_xvfb() && run_shell(kXvfb, args).exit_code == 0) return kXvfb;
    return std::nullopt;
  }();
  return prefix;
}

test::CommandResult run_with_gl(const std::string& args) { return run_shell(*gl_prefix(), args); }

#define NEED_GL()                                                                   \
  do {                                                                              \
    if (!GEOTEXT_WITH_EDITOR) GTEST_SKIP() << "built without the editor";           \
    if (!gl_prefix())                                                               \
      GTEST_SKIP() << "no OpenGL 3.3 context: no EGL and no xvfb-run";              \
  } while (0)

// A batch of three on the bunny (`extra` flags added), made once per test process.
struct Batch {
  fs::path dir;
  test::CommandResult run;
};
Batch make_batch(const std::string& name, const std::string& extra) {
  Batch b;
  b.dir = test::make_temp_dir("captcha") / name;
  b.run = run_with_gl("captcha --mesh " + bunny() + " --count 3 --size 240x160 --seed 11 --out " +
                      b.dir.string() + extra);
  return b;
}
const Batch& with_text() {
  static const Batch b = make_batch("text", "");
  return b;
}
const Batch& without_text() {
  static const Batch b = make_batch("plain", " --no-text");
  return b;
}
const Batch& same_seed_again() {
  static const Batch b = make_batch("again", "");
  return b;
}

TEST(Captcha, WritesThreeDistinctPngsOfTheSize) {
  NEED_GL();
  const Batch& b = with_text();
  ASSERT_EQ(b.run.exit_code, 0) << b.run.err;
  std::vector<Image> images;
  for (int i = 0; i < 3; ++i) {
    const fs::path png = b.dir / ("captcha_00" + std::to_string(i) + ".png");
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_EQ(slurp(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << png;
    images.push_back(read_png(png));
    EXPECT_EQ(images.back().w, 240) << png;
    EXPECT_EQ(images.back().h, 160) << png;
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      EXPECT_GT(differing_pixels(images[i], images[j]), 240 * 160 / 20) << i << " vs " << j;
}

TEST(Captcha, EachImageShowsItsText) {
  NEED_GL();
  const Batch& a = with_text();
  const Batch& b = without_text();
  ASSERT_EQ(a.run.exit_code, 0) << a.run.err;
  ASSERT_EQ(b.run.exit_code, 0) << b.run.err;
  for (int i = 0; i < 3; ++i) {
    const std::string name = "captcha_00" + std::to_string(i) + ".png";
    const Image with = read_png(a.dir / name), without = read_png(b.dir / name);
    ASSERT_EQ(with.w, without.w);
    // The text covers a good part of the image; everything else is the same view.
    const int changed = differing_pixels(with, without);
    EXPECT_GT(changed, 240 * 160 / 50) << name;
    EXPECT_LT(changed, 240 * 160 / 2) << name;
  }
  const auto plain = nlohmann::json::parse(slurp(b.dir / "answers.json"));
  EXPECT_FALSE(plain["text_rendered"].get<bool>());
}

TEST(Captcha, AnswersNameTheFilesAndTheSameSeedReproducesThem) {
  NEED_GL();
  const Batch& a = with_text();
  const Batch& b = same_seed_again();
  ASSERT_EQ(a.run.exit_code, 0) << a.run.err;
  ASSERT_EQ(b.run.exit_code, 0) << b.run.err;
  const std::string text = slurp(a.dir / "answers.json");
  EXPECT_EQ(slurp(b.dir / "answers.json"), text);
  const auto answers = nlohmann::json::parse(text);
  EXPECT_EQ(answers["count"], 3);
  EXPECT_EQ(answers["seed"], 11);
  EXPECT_EQ(answers["size"], nlohmann::json::array({240, 160}));
  EXPECT_TRUE(answers["text_rendered"].get<bool>());
  ASSERT_EQ(answers["images"].size(), 3u);
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(a.dir)) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 3);
  for (const auto& [file, image] : answers["images"].items()) {
    EXPECT_TRUE(fs::exists(a.dir / file)) << file;
    EXPECT_FALSE(image["text"].get<std::string>().empty());
    EXPECT_EQ(image["placement"]["curve"].size(), 3u);
    const std::string mode = image["placement"]["mode"];
    EXPECT_TRUE(mode == "emboss" || mode == "engrave") << mode;
    EXPECT_EQ(mode == "emboss", image["placement"]["offset"].get<double>() > 0);
    EXPECT_LE(image["view"]["max_view_angle_deg"].get<double>(),
              answers["limits"]["max_view_angle_deg"].get<double>());
    EXPECT_EQ(image["view"]["eye"].size(), 3u);
    EXPECT_EQ(image["material"]["text_color"].size(), 3u);
    EXPECT_EQ(image["light"]["key_offset"].size(), 3u);
  }
  // The images themselves are the same too.
  for (int i = 0; i < 3; ++i) {
    const std::string name = "captcha_00" + std::to_string(i) + ".png";
    EXPECT_EQ(differing_pixels(read_png(a.dir / name), read_png(b.dir / name)), 0) << name;
  }
}

// A plate facing straight down offers no front-facing region: exit 1 naming the mesh, and
// no folder left behind.
TEST(Captcha, AMeshWithoutAFrontFacingRegionWritesNothing) {
  NEED_GL();
  const fs::path dir = test::make_temp_dir("captcha_down");
  const Mesh plane = make_plane({.size_x = 4, .size_y = 4, .res_x = 8, .res_y = 8});
  std::vector<Vec3> points;
  for (auto v : plane.vertices()) {
    const Vec3 p = to_glm(plane.point(v));
    points.push_back({p.x, 0.0, p.y});  // normal +z turned to -y
  }
  std::vector<std::array<int, 3>> triangles;
  for (auto f : plane.faces()) triangles.push_back(face_corners(plane, f));
  save_mesh(dir / "down.ply", mesh_from_triangles(points, triangles));
  const auto r = run_with_gl("captcha --mesh " + (dir / "down.ply").string() + " --count 2 --out " +
                             (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("geotext captcha: no usable front-facing region"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("down.ply"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Captcha, ABadWordListIsAnErrorNamingItAndWritesNothing) {
  if (!GEOTEXT_WITH_EDITOR) GTEST_SKIP() << "built without the editor";
  const fs::path dir = test::make_temp_dir("captcha_words_cli");
  std::ofstream(dir / "words.txt") << "fine\ntwo words\n";
  for (const std::string& list : {(dir / "words.txt").string(), (dir / "none.txt").string()}) {
    const auto r = test::run_geotext("captcha --mesh " + bunny() + " --count 1 --words " + list +
                                     " --out " + (dir / "out").string());
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("geotext captcha: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(list), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << r.err;
  }
}

TEST(Captcha, BadFlagsAreInputErrors) {
  if (!GEOTEXT_WITH_EDITOR) GTEST_SKIP() << "built without the editor";
  const std::string base = "captcha --mesh " + bunny() + " --out /tmp/never_written_captcha ";
  struct Case { std::string flags, message; };
  for (const Case& c : {Case{"--size 12x4", "--size must be WxH"},
                        Case{"--size 400", "--size must be WxH"},
                        Case{"--seed -3", "--seed must be a whole number"},
                        Case{"--seed 99999999999999999999", "--seed must be a whole number"},
                        Case{"--count 0", "--count must be from 1"},
                        Case{"--gl vulkan", "--gl must be auto, egl or glfw"},
                        Case{"--colour red", "--colour"}}) {
    const auto r = test::run_geotext(base + c.flags);
    EXPECT_EQ(r.exit_code, 1) << c.flags;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.flags << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists("/tmp/never_written_captcha"));
}

// With no display for GLFW (and EGL not asked for), the verb says what it lacks and how to
// get it, exits 1 and leaves no folder behind.
TEST(Captcha, NoOpenGlIsAClearErrorAndWritesNothing) {
  if (!GEOTEXT_WITH_EDITOR) GTEST_SKIP() << "built without the editor";
  const fs::path dir = test::make_temp_dir("captcha_nogl");
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY '" + std::string(GEOTEXT_BINARY) +
                          "' captcha --mesh " + bunny() + " --count 2 --gl glfw --out " +
                          (dir / "out").string() + " 2>'" + (dir / "err.txt").string() + "'";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = slurp(dir / "err.txt");
  EXPECT_NE(err.find("geotext captcha: no OpenGL 3.3 context: GLFW: "), std::string::npos) << err;
  EXPECT_NE(err.find("run under xvfb-run"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out")) << err;
}

// The fallback: a hidden GLFW window on an X server.
TEST(Captcha, TheGlfwFallbackRendersUnderXvfb) {
  if (!GEOTEXT_WITH_EDITOR) GTEST_SKIP() << "built without the editor";
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = test::make_temp_dir("captcha_glfw");
  const auto r = run_shell(kXvfb, "captcha --mesh " + bunny() +
                                     " --count 1 --size 160x120 --gl glfw --out " +
                                     (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("GLFW hidden window"), std::string::npos) << r.out;
  const Image img = read_png(dir / "out" / "captcha_000.png");
  EXPECT_EQ(img.w, 160);
  EXPECT_EQ(img.h, 120);
  EXPECT_TRUE(fs::exists(dir / "out" / "answers.json"));
}

TEST(Captcha, ACliOnlyBuildSaysItNeedsTheEditor) {
  if (GEOTEXT_WITH_EDITOR) GTEST_SKIP() << "built with the editor";
  const auto r = test::run_geotext("captcha --mesh " + bunny() + " --out /tmp/x");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("GEOTEXT_BUILD_EDITOR=OFF"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace geotext
