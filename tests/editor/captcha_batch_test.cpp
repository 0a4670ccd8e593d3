// Planning a CAPTCHA batch on the bunny without GL: the same seed plans the identical
// batch, another seed another one, a smaller batch is the first images of a larger one, and
// every image's built text is in frame and faces the eye within the limits.
#include "editor/app/captcha_batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/base/errors.h"
#include "core/mesh/make_shapes.h"
#include "editor/app/captcha_words.h"
#include "tests/support/test_support.h"

namespace geotext::editor {
namespace {

constexpr double kPi = 3.14159265358979323846;

const PipelineMesh& bunny() {
  static auto mesh = load_pipeline_mesh(test::assets_dir() / "bunny.ply", false);
  return *mesh;
}

CaptchaOptions options(int count, uint64_t seed) {
  CaptchaOptions o;
  o.count = count;
  o.seed = seed;
  o.width = 240;
  o.height = 160;
  o.words = builtin_captcha_words();
  return o;
}

nlohmann::json plan(int count, uint64_t seed) {
  FontCache fonts;
  const CaptchaOptions o = options(count, seed);
  return captcha_answers_json(plan_captcha_batch(bunny(), o, fonts), o, "bunny.ply", "built-in", true);
}

TEST(CaptchaBatch, TheSameSeedPlansTheSameBatch) {
  const nlohmann::json a = plan(3, 42), b = plan(3, 42);
  EXPECT_EQ(a.dump(), b.dump());
  ASSERT_EQ(a["images"].size(), 3u);
  std::set<std::string> words;
  for (const auto& [file, image] : a["images"].items()) words.insert(image["text"].get<std::string>());
  EXPECT_EQ(words.size(), 3u) << "words repeat within a batch";
  // A batch of two is the first two images of the batch of three.
  const nlohmann::json first_two = plan(2, 42);
  for (const char* file : {"captcha_000.png", "captcha_001.png"})
    EXPECT_EQ(first_two["images"][file].dump(), a["images"][file].dump()) << file;
}

TEST(CaptchaBatch, AnotherSeedPlansAnotherBatch) {
  const nlohmann::json a = plan(2, 1), b = plan(2, 2);
  for (const char* file : {"captcha_000.png", "captcha_001.png"}) {
    EXPECT_NE(a["images"][file]["placement"]["curve"], b["images"][file]["placement"]["curve"]);
    EXPECT_NE(a["images"][file]["view"]["eye"], b["images"][file]["view"]["eye"]);
  }
}

// Checked on the built patch itself (not on the glyph boxes the planner checks): every text
// vertex projects inside the image, and at its closest surface point the direction to the
// eye is within the view-angle limit of the normal (a few degrees for the walls' corners,
// which stand off the surface by the offset).
TEST(CaptchaBatch, TheBuiltTextIsInFrameAndFacesTheEye) {
  FontCache fonts;
  const CaptchaOptions o = options(3, 7);
  const CaptchaBatch batch = plan_captcha_batch(bunny(), o, fonts);
  ASSERT_EQ(batch.images.size(), 3u);
  const MeshGeometry& geom = bunny().geometry;
  for (const CaptchaImage& img : batch.images) {
    EXPECT_LE(img.max_view_angle_deg, o.limits.max_view_angle_deg);
    const Camera& cam = img.scene.camera;
    const Vec3 eye = camera_eye(cam);
    const TextPatch& patch = img.patch;
    int text_vertices = 0;
    double worst = 0;
    for (size_t f = 0; f < patch.faces.size(); ++f) {
      if (!patch.face_is_text[f]) continue;
      for (int v : patch.faces[f]) {
        const Vec3 p = v < patch.base_vertex_count ? geom.positions[v]
                                                   : patch.vertices[v - patch.base_vertex_count];
        const Vec3 s = project_to_screen(cam, p, o.width, o.height);
        EXPECT_GT(s.x, 0);
        EXPECT_LT(s.x, o.width);
        EXPECT_GT(s.y, 0);
        EXPECT_LT(s.y, o.height);
        const SnapResult on = bunny().query.closest_point(p);
        const Vec3 n = smooth_normal(geom, on.point);
        const double a = std::acos(std::clamp(glm::dot(glm::normalize(eye - on.position), n), -1.0, 1.0));
        worst = std::max(worst, a * 180 / kPi);
        ++text_vertices;
      }
    }
    EXPECT_GT(text_vertices, 100) << img.file;
    EXPECT_LE(worst, o.limits.max_view_angle_deg + 8) << img.file;
    // Text width on screen within the drawn fraction's range (glyph boxes, approximately).
    EXPECT_GE(img.scene.width_fraction, o.limits.min_width);
    EXPECT_LE(img.scene.width_fraction, o.limits.max_width);
  }
}

TEST(CaptchaBatch, AMeshWithoutAFrontFacingRegionIsAClearError) {
  // A plate facing straight down.
  const Mesh plane = make_plane({.size_x = 4, .size_y = 4, .res_x = 8, .res_y = 8});
  std::vector<Vec3> points;
  for (auto v : plane.vertices()) {
    const Vec3 p = to_glm(plane.point(v));
    points.push_back({p.x, 0.0, p.y});
  }
  std::vector<std::array<int, 3>> triangles;
  for (auto f : plane.faces()) triangles.push_back(face_corners(plane, f));
  const auto down = make_pipeline_mesh(mesh_from_triangles(points, triangles), "down.ply");
  FontCache fonts;
  try {
    plan_captcha_batch(*down, options(1, 1), fonts);
    FAIL() << "planned a batch on a plate facing down";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no usable front-facing region"), std::string::npos) << m;
    EXPECT_NE(m.find("down.ply"), std::string::npos) << m;
    EXPECT_NE(m.find("faces too far up or down"), std::string::npos) << m;
  }
}

TEST(CaptchaBatch, BadOptionsAreInputErrors) {
  FontCache fonts;
  CaptchaOptions o = options(0, 1);
  EXPECT_THROW(plan_captcha_batch(bunny(), o, fonts), InputError);
  o = options(1, 1);
  o.words.clear();
  EXPECT_THROW(plan_captcha_batch(bunny(), o, fonts), InputError);
  o = options(1, 1);
  o.fonts = {"No Such Font Family:bold"};
  EXPECT_THROW(plan_captcha_batch(bunny(), o, fonts), FontError);
}

}  // namespace
}  // namespace geotext::editor
