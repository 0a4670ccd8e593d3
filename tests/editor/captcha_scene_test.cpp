// Random CAPTCHA scenes without GL: a seed decides them, every scene drawn keeps its view
// within the limits, a surface that faces only downward offers none, and the colours keep
// the text apart from the model. Also the random stream's fixed definition.
#include "editor/app/captcha_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/make_shapes.h"
#include "core/project/pipeline.h"

namespace geotext::editor {
namespace {

constexpr double kPi = 3.14159265358979323846;

double angle_deg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180 / kPi;
}

// A sphere of radius 2: every region is front-facing from somewhere.
const PipelineMesh& sphere() {
  static auto mesh = make_pipeline_mesh(make_icosphere({.radius = 2.0, .subdivisions = 4}));
  return *mesh;
}

std::optional<CaptchaScene> draw(uint64_t seed, const PipelineMesh& mesh, std::string* why = nullptr) {
  CaptchaRng rng(seed);
  const CaptchaSurface surface = make_captcha_surface(mesh.geometry);
  return draw_captcha_scene(mesh, surface, rng, "maple", "Liberation Sans:bold", 2.8,
                            CaptchaLimits{}, 400, 240, why);
}

TEST(CaptchaRandom, TheStreamIsTheStandardsMt19937_64WithOurOwnDistributions) {
  CaptchaRng rng;  // default seed 5489: the standard fixes its 10000th output
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ull);
  CaptchaRng a(5489);
  EXPECT_EQ(uniform01(a), static_cast<double>(14514284786278117030ull >> 11) * 0x1.0p-53);
  CaptchaRng b(7);
  for (int i = 0; i < 1000; ++i) {
    const double u = uniform(b, -2.0, 3.0);
    EXPECT_GE(u, -2.0);
    EXPECT_LT(u, 3.0);
    EXPECT_LT(uniform_index(b, 7), 7u);
  }
  EXPECT_NE(mix_seed(1, 0), mix_seed(1, 1));
  EXPECT_NE(mix_seed(1, 0), mix_seed(2, 0));
}

TEST(CaptchaScene, TheSameSeedDrawsTheSameSceneAndOtherSeedsOthers) {
  std::optional<CaptchaScene> first;
  uint64_t seed = 1;
  for (; seed < 200 && !first; ++seed) first = draw(seed, sphere());
  ASSERT_TRUE(first) << "no scene on a sphere in 200 seeds";
  const auto again = draw(seed - 1, sphere());
  ASSERT_TRUE(again);
  ASSERT_EQ(again->item.curve.size(), first->item.curve.size());
  for (size_t i = 0; i < first->item.curve.size(); ++i)
    EXPECT_EQ(again->item.curve[i].position, first->item.curve[i].position);
  EXPECT_EQ(again->camera.yaw, first->camera.yaw);
  EXPECT_EQ(again->camera.distance, first->camera.distance);
  EXPECT_EQ(again->item.offset, first->item.offset);
  EXPECT_EQ(again->look.text_color, first->look.text_color);

  int other = 0, differ = 0;
  for (uint64_t s = seed; s < seed + 100; ++s)
    if (auto o = draw(s, sphere())) {
      ++other;
      differ += o->item.curve[1].position != first->item.curve[1].position;
    }
  EXPECT_GT(other, 5);
  EXPECT_EQ(differ, other);
}

TEST(CaptchaScene, EveryDrawnViewIsWithinTheLimits) {
  const CaptchaLimits limits;
  int drawn = 0, dynamic = 0, engraved = 0;
  for (uint64_t seed = 1; seed <= 150; ++seed) {
    const auto scene = draw(seed, sphere());
    if (!scene) continue;
    ++drawn;
    dynamic += scene->item.mapping == Mapping::Dynamic;
    engraved += scene->item.offset < 0;
    const Vec3 eye = camera_eye(scene->camera);
    EXPECT_LE(std::abs(scene->camera.pitch) * 180 / kPi, limits.max_pitch_deg + 1e-9);
    for (const ProjectCurvePoint& p : scene->item.curve) {
      // The sphere's normal is the position's direction.
      EXPECT_LE(angle_deg(eye - p.position, p.position), limits.max_view_angle_deg + 1.0) << seed;
    }
    // The text runs from screen left to screen right.
    const Vec3 a = project_to_screen(scene->camera, scene->item.curve.front().position, 400, 240);
    const Vec3 b = project_to_screen(scene->camera, scene->item.curve.back().position, 400, 240);
    EXPECT_LT(a.x, b.x) << seed;
    EXPECT_GT(scene->item.size, 0.0);
    EXPECT_NE(scene->item.offset, 0.0);
  }
  EXPECT_GT(drawn, 20);
  EXPECT_GT(dynamic, 0);  // both mappings and both modes occur
  EXPECT_LT(dynamic, drawn);
  EXPECT_GT(engraved, 0);
  EXPECT_LT(engraved, drawn);
}

TEST(CaptchaScene, ASurfaceFacingDownOffersNoFrontFacingRegion) {
  // A plate whose normal is -Y: a camera would have to look up from below the horizon.
  const Mesh plane = make_plane({.size_x = 4, .size_y = 4, .res_x = 8, .res_y = 8});
  std::vector<Vec3> points;
  for (auto v : plane.vertices()) {
    const Vec3 p = to_glm(plane.point(v));
    points.push_back({p.x, 0.0, p.y});  // (x, y, 0) with normal +z to (x, 0, y), normal -y
  }
  std::vector<std::array<int, 3>> triangles;
  for (auto f : plane.faces()) {
    auto c = face_corners(plane, f);
    triangles.push_back({c[0], c[1], c[2]});
  }
  const auto down = make_pipeline_mesh(mesh_from_triangles(points, triangles));
  ASSERT_LT(down->geometry.frames[0].n.y, -0.99);
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    std::string why;
    EXPECT_FALSE(draw(seed, *down, &why));
    EXPECT_EQ(why, "the surface faces too far up or down");
  }
}

TEST(CaptchaScene, TheTextColourStandsApartFromTheModel) {
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    CaptchaRng rng(seed);
    const CaptchaLook look = draw_captcha_look(rng);
    const glm::dvec3 d = look.text_color - look.base_color;
    EXPECT_GT(glm::length(d), 0.2) << seed;
    for (double c : {look.background.x, look.base_color.y, look.text_color.z, look.light_color.x}) {
      EXPECT_GE(c, 0.0);
      EXPECT_LE(c, 1.0);
    }
  }
}

}  // namespace
}  // namespace geotext::editor
