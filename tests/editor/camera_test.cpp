// Camera math: cursor rays, projection round trips, zoom toward the cursor keeps the
// point under it, standard views and framing.
#include "editor/app/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace geotext::editor {
namespace {

TEST(Camera, CentreRayHitsTheTarget) {
  Camera c;
  c.target = {1, 2, 3};
  c.distance = 5;
  c.yaw = 0.4;
  c.pitch = 0.3;
  for (bool ortho : {false, true}) {
    c.ortho = ortho;
    Ray r = cursor_ray(c, 400, 300, 800, 600);
    Vec3 to_target = c.target - r.origin;
    Vec3 off = to_target - glm::dot(to_target, r.dir) * r.dir;
    EXPECT_LT(glm::length(off), 1e-9);
  }
}

TEST(Camera, ProjectionInvertsTheCursorRay) {
  Camera c;
  c.distance = 4;
  c.yaw = -0.7;
  c.pitch = 0.2;
  for (bool ortho : {false, true}) {
    c.ortho = ortho;
    Ray r = cursor_ray(c, 120, 470, 800, 600);
    Vec3 p = r.origin + r.dir * (ortho ? 6.0 : 3.5);
    Vec3 s = project_to_screen(c, p, 800, 600);
    EXPECT_NEAR(s.x, 120, 1e-6);
    EXPECT_NEAR(s.y, 470, 1e-6);
  }
}

TEST(Camera, ZoomKeepsThePointUnderTheCursor) {
  Camera c;
  c.distance = 4;
  c.yaw = 0.3;
  Vec3 p(0.4, -0.2, 0.1);
  Vec3 before = project_to_screen(c, p, 800, 600);
  zoom_toward(c, 0.5, p);
  Vec3 after = project_to_screen(c, p, 800, 600);
  EXPECT_NEAR(after.x, before.x, 1e-6);
  EXPECT_NEAR(after.y, before.y, 1e-6);
  EXPECT_NEAR(c.distance, 2.0, 1e-9);
}

TEST(Camera, PanMovesTheTargetSideways) {
  Camera c;
  Vec3 before = c.target;
  pan(c, 100, 0, 600);
  Vec3 moved = c.target - before;
  EXPECT_LT(moved.x, 0);  // dragging right moves the scene right: the target goes left
  EXPECT_NEAR(glm::dot(moved, camera_forward(c)), 0.0, 1e-12);
}

TEST(Camera, StandardViewsLookAlongTheAxes) {
  Camera c;
  set_standard_view(c, StandardView::Front);
  EXPECT_NEAR(camera_forward(c).z, -1, 1e-12);
  set_standard_view(c, StandardView::Right);
  EXPECT_NEAR(camera_forward(c).x, -1, 1e-12);
  set_standard_view(c, StandardView::Top);
  EXPECT_LT(camera_forward(c).y, -0.99);
  orbit(c, 0, 1e6);
  EXPECT_LT(c.pitch, 1.5708);  // clamped short of the pole
}

TEST(Camera, FrameFitsTheBox) {
  Camera c;
  BBox b;
  b.extend({-1, -1, -1});
  b.extend({3, 1, 1});
  frame_box(c, b);
  EXPECT_EQ(c.target, Vec3(1, 0, 0));
  // Every corner projects inside the viewport.
  for (int i = 0; i < 8; ++i) {
    Vec3 p((i & 1) ? 3 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
    Vec3 s = project_to_screen(c, p, 600, 600);
    EXPECT_GE(s.x, 0);
    EXPECT_LE(s.x, 600);
    EXPECT_GE(s.y, 0);
    EXPECT_LE(s.y, 600);
  }
}

}  // namespace
}  // namespace geotext::editor

namespace geotext::editor {
namespace {

// The bar is a round length that fits: at distance 3 and a 0.7 rad field of view a 1000 px
// high view shows 2 x 3 tan(0.35) = 2.19 units, so 160 px are 0.350 units: the bar is 0.2
// (1, 2 or 5 x 10^k), 91.4 px long; ten times nearer, 0.02.
TEST(ScaleBar, ARoundLengthThatFits) {
  Camera c;
  c.distance = 3.0;
  c.fov_y = 0.7;
  const ScaleBar bar = scale_bar(c, 1000, 160);
  EXPECT_NEAR(bar.length, 0.2, 1e-12);
  EXPECT_NEAR(bar.pixels, 0.2 / (2 * 3 * std::tan(0.35) / 1000), 1e-9);
  c.distance = 0.3;
  EXPECT_NEAR(scale_bar(c, 1000, 160).length, 0.02, 1e-12);
  c.ortho = true;  // the same extent at the target's depth
  EXPECT_NEAR(scale_bar(c, 1000, 160).length, 0.02, 1e-12);
  for (double d : {0.01, 0.7, 5.0, 123.0}) {
    c.distance = d;
    const ScaleBar b = scale_bar(c, 800, 150);
    EXPECT_LE(b.pixels, 150 + 1e-9);
    EXPECT_GT(b.pixels, 0.4 * 150);
    const double mantissa = b.length / std::pow(10.0, std::floor(std::log10(b.length) + 1e-12));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
        << b.length;
  }
  EXPECT_EQ(scale_bar(c, 0, 150).pixels, 0);
}

}  // namespace
}  // namespace geotext::editor
