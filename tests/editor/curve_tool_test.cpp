// The curve tool driven by mouse frames on a unit sphere seen from the front: clicks add
// points on the surface under the cursor, Ctrl+click inserts into the nearest span, a drag
// of a point slides it over the surface in one undo step, other drags orbit, a right click
// deletes, and nothing happens over the UI.
#include "editor/app/curve_tool.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/make_shapes.h"

namespace geotext::editor {
namespace {

constexpr double kW = 800, kH = 600;

const PipelineMesh& sphere() {
  static auto m = make_pipeline_mesh(make_icosphere({.radius = 1.0, .subdivisions = 4}));
  return *m;
}

struct Fixture {
  EditorDocument doc;
  Camera camera;
  LivePreview live;
  CurveTool tool;
  Fixture() {
    doc.reset(Project{});
    frame_box(camera, sphere().geometry.bbox);
    set_standard_view(camera, StandardView::Front);  // looking along -z at the +z side
  }
  CurveToolScene scene() {
    live.update(sphere(), doc.project().items);
    return CurveToolScene{doc, camera, &sphere(), live.previews(), kW, kH};
  }
  Vec3 screen(const Vec3& p) const { return project_to_screen(camera, p, kW, kH); }
  void frame(MouseFrame m) {
    CurveToolScene s = scene();
    tool.update(s, m);
  }
  void click(double x, double y, MouseButton b = MouseButton::Left, bool ctrl = false) {
    frame({.x = x, .y = y});
    frame({.x = x, .y = y, .pressed = b, .released = b, .ctrl = ctrl});
  }
  const std::vector<ProjectCurvePoint>& curve() const { return doc.project().items.at(0).curve; }
};

// The front point of the sphere at angle `a` (radians) from +z toward +x.
Vec3 on_sphere(double a, double y = 0.0) {
  return glm::normalize(Vec3(std::sin(a), y, std::cos(a)));
}

TEST(CurveTool, ClicksAppendPointsOnTheSurfaceUnderTheCursor) {
  Fixture f;
  for (double a : {-0.5, 0.0, 0.5}) {
    const Vec3 s = f.screen(on_sphere(a));
    f.click(s.x, s.y);
  }
  ASSERT_EQ(f.doc.project().items.size(), 1u);  // the first click made the item
  ASSERT_EQ(f.curve().size(), 3u);
  const double a[] = {-0.5, 0.0, 0.5};
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(glm::length(f.curve()[i].position), 1.0, 0.01);  // on the surface
    EXPECT_NEAR(glm::length(f.curve()[i].position - on_sphere(a[i])), 0.0, 0.02);
    EXPECT_GE(f.curve()[i].face, 0);
  }
  EXPECT_EQ(f.tool.selected_point, 2);
}

TEST(CurveTool, DraggingAPointSlidesItInOneUndoStep) {
  Fixture f;
  for (double a : {-0.5, 0.0, 0.5}) {
    const Vec3 s = f.screen(on_sphere(a));
    f.click(s.x, s.y);
  }
  const Vec3 before = f.curve()[1].position;
  const Vec3 from = f.screen(before), to = f.screen(on_sphere(0.0, 0.3));
  f.frame({.x = from.x, .y = from.y, .pressed = MouseButton::Left});
  for (int k = 1; k <= 10; ++k) {
    const double t = k / 10.0;
    f.frame({.x = from.x + t * (to.x - from.x), .y = from.y + t * (to.y - from.y)});
    EXPECT_TRUE(f.tool.dragging_point());
  }
  f.frame({.x = to.x, .y = to.y, .released = MouseButton::Left});
  EXPECT_FALSE(f.tool.dragging_point());
  ASSERT_EQ(f.curve().size(), 3u);  // moved, not added
  EXPECT_NEAR(glm::length(f.curve()[1].position - on_sphere(0.0, 0.3)), 0.0, 0.02);
  EXPECT_NEAR(glm::length(f.curve()[1].position), 1.0, 0.01);
  EXPECT_EQ(f.doc.undo_label(), "move curve point");
  ASSERT_TRUE(f.doc.undo());
  EXPECT_EQ(f.curve()[1].position, before);
}

TEST(CurveTool, DraggingElsewhereOrbitsAndAddsNothing) {
  Fixture f;
  const double yaw = f.camera.yaw;
  f.frame({.x = 50, .y = 300, .pressed = MouseButton::Left});
  for (int k = 1; k <= 5; ++k) f.frame({.x = 50.0 + 20 * k, .y = 300});
  f.frame({.x = 150, .y = 300, .released = MouseButton::Left});
  EXPECT_NE(f.camera.yaw, yaw);
  EXPECT_TRUE(f.doc.project().items.empty());
}

TEST(CurveTool, RightClickDeletesAndCtrlClickInsertsIntoTheNearestSpan) {
  Fixture f;
  for (double a : {-0.6, 0.0, 0.6}) {
    const Vec3 s = f.screen(on_sphere(a));
    f.click(s.x, s.y);
  }
  // Ctrl+click in the middle of the second span: the new point goes between points 1 and 2.
  const Vec3 mid = f.screen(on_sphere(0.3));
  f.click(mid.x, mid.y, MouseButton::Left, true);
  ASSERT_EQ(f.curve().size(), 4u);
  EXPECT_NEAR(glm::length(f.curve()[2].position - on_sphere(0.3)), 0.0, 0.02);
  EXPECT_EQ(f.tool.selected_point, 2);
  // A right click on the first point deletes it.
  const Vec3 first = f.screen(f.curve()[0].position);
  f.click(first.x, first.y, MouseButton::Right);
  ASSERT_EQ(f.curve().size(), 3u);
  EXPECT_NEAR(glm::length(f.curve()[0].position - on_sphere(0.0)), 0.0, 0.02);
  // A right click on empty model deletes nothing.
  const Vec3 empty = f.screen(on_sphere(-0.3, 0.5));
  f.click(empty.x, empty.y, MouseButton::Right);
  EXPECT_EQ(f.curve().size(), 3u);
}

TEST(CurveTool, NothingHappensOverTheUiOrOffTheModel) {
  Fixture f;
  const Vec3 s = f.screen(on_sphere(0.0));
  f.frame({.x = s.x, .y = s.y, .over_ui = true});
  f.frame({.x = s.x, .y = s.y, .over_ui = true, .pressed = MouseButton::Left,
           .released = MouseButton::Left});
  EXPECT_TRUE(f.doc.project().items.empty());
  EXPECT_FALSE(f.tool.hover);
  f.click(5, 5);  // a corner of the window: no surface there
  EXPECT_EQ(f.doc.project().items.size(), 0u);
  f.click(s.x, s.y);
  EXPECT_TRUE(f.tool.hover);
  EXPECT_EQ(f.curve().size(), 1u);
}

}  // namespace
}  // namespace geotext::editor
