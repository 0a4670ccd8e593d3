// The editor's per-frame, GL-free work while a point is dragged (LivePreview, the overlay
// lines, the frame log): a drag step re-runs the placement curve and the layout but never
// re-shapes unchanged text; an offset change re-runs nothing here; the result equals a
// from-scratch preview; the overlay holds exactly the previews' lines and points.
#include "editor/app/live_preview.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>

#include "core/base/errors.h"
#include "core/mesh/make_shapes.h"
#include "editor/app/commands.h"
#include "editor/app/frame_log.h"
#include "editor/app/preview_overlay.h"
#include "tests/support/test_support.h"

namespace geotext::editor {
namespace {

const PipelineMesh& sphere() {
  static auto m = make_pipeline_mesh(make_icosphere({.radius = 1.0, .subdivisions = 4}));
  return *m;
}

ProjectCurvePoint on_sphere(double a, double y = 0.0) {
  SnapResult s = sphere().query.closest_point({std::sin(a), y, std::cos(a)});
  return curve_point(s.point, s.position);
}

ProjectItem item() {
  ProjectItem it = default_item(sphere().geometry.bbox.diagonal());
  it.text = "Hi";
  it.size = 0.3;
  it.align = Align::Center;
  for (double a : {-0.6, 0.0, 0.6}) it.curve.push_back(on_sphere(a));
  return it;
}

Project project_of(const ProjectItem& it) {
  Project p;
  p.items.push_back(it);
  return p;
}

TEST(LivePreview, FirstUpdateRunsEveryStageOnce) {
  LivePreview live;
  EXPECT_EQ(live.update(sphere(), {item()}), 1u);
  ASSERT_EQ(live.previews().size(), 1u);
  EXPECT_TRUE(live.previews()[0]->complete()) << live.previews()[0]->error;
  EXPECT_EQ(live.counters().curves, 1u);
  EXPECT_EQ(live.counters().shapes, 1u);
  EXPECT_EQ(live.counters().layouts, 1u);
  // Nothing changed: nothing runs.
  EXPECT_EQ(live.update(sphere(), {item()}), 0u);
  EXPECT_EQ(live.counters().curves, 1u);
  EXPECT_EQ(live.counters().layouts, 1u);
}

TEST(LivePreview, DragStepsRebuildCurveAndLayoutButNeverReshape) {
  EditorDocument doc;
  doc.reset(project_of(item()));
  LivePreview live;
  live.update(sphere(), doc.project().items);
  doc.begin_gesture("move curve point");
  const int steps = 5;
  for (int k = 1; k <= steps; ++k) {
    move_point(doc, 0, 1, on_sphere(0.0, 0.02 * k));
    EXPECT_EQ(live.update(sphere(), doc.project().items), 1u);
  }
  doc.end_gesture();
  EXPECT_EQ(live.counters().curves, 1u + steps);
  EXPECT_EQ(live.counters().layouts, 1u + steps);
  EXPECT_EQ(live.counters().shapes, 1u);  // "Hi" was shaped once, before the drag
  EXPECT_EQ(doc.undo_label(), "move curve point");

  // The kept state gives what a from-scratch preview of the moved item gives.
  FontCache fonts;
  const ItemPreview fresh_front =
      update_item_front(sphere(), doc.project().items[0], fonts, preview_front_options());
  const ItemFront& fresh = *fresh_front;
  const ItemFront& kept = *live.previews()[0];
  ASSERT_TRUE(fresh.complete() && kept.complete());
  EXPECT_EQ(kept.curve->curve.positions, fresh.curve->curve.positions);
  ASSERT_EQ(kept.text->glyphs.size(), fresh.text->glyphs.size());
  for (size_t g = 0; g < kept.text->glyphs.size(); ++g) {
    ASSERT_EQ(kept.text->glyphs[g].contours.size(), fresh.text->glyphs[g].contours.size());
    for (size_t c = 0; c < kept.text->glyphs[g].contours.size(); ++c)
      EXPECT_EQ(kept.text->glyphs[g].contours[c].path.points.size(),
                fresh.text->glyphs[g].contours[c].path.points.size());
  }
}

TEST(LivePreview, OffsetChangeIsTheBuildsAlone) {
  LivePreview live;
  ProjectItem it = item();
  live.update(sphere(), {it});
  it.offset = 0.05;
  it.normal_mode = OffsetNormals::GlyphAverage;
  EXPECT_EQ(live.update(sphere(), {it}), 0u);
  EXPECT_EQ(live.counters().curves, 1u);
  EXPECT_EQ(live.counters().shapes, 1u);
  EXPECT_EQ(live.counters().layouts, 1u);
}

TEST(LivePreview, TextChangeReshapesAndLayoutOptionDoesNot) {
  LivePreview live;
  ProjectItem it = item();
  live.update(sphere(), {it});
  it.spacing = 0.2;  // layout only
  EXPECT_EQ(live.update(sphere(), {it}), 1u);
  EXPECT_EQ(live.counters().shapes, 1u);
  EXPECT_EQ(live.counters().curves, 1u);
  EXPECT_EQ(live.counters().layouts, 2u);
  it.text = "Hij";
  live.update(sphere(), {it});
  EXPECT_EQ(live.counters().shapes, 2u);
  EXPECT_EQ(live.counters().curves, 1u);
  EXPECT_EQ(live.counters().layouts, 3u);
  EXPECT_EQ(live.previews()[0]->text->glyphs.size(), 3u);
}

TEST(LivePreview, ErrorsClearWhenTheInputIsFixed) {
  LivePreview live;
  ProjectItem it = item();
  it.size = 5.0;  // far longer than the curve: a layout error
  live.update(sphere(), {it});
  EXPECT_TRUE(live.previews()[0]->curve);
  EXPECT_FALSE(live.previews()[0]->text);
  EXPECT_FALSE(live.previews()[0]->error.empty());
  it.size = 0.3;
  live.update(sphere(), {it});
  EXPECT_TRUE(live.previews()[0]->text);
  EXPECT_TRUE(live.previews()[0]->error.empty()) << live.previews()[0]->error;

  it.font = "/nonexistent/font.ttf";  // a shaping error
  live.update(sphere(), {it});
  EXPECT_FALSE(live.previews()[0]->text);
  EXPECT_NE(live.previews()[0]->error.find("font.ttf"), std::string::npos)
      << live.previews()[0]->error;
  it.font = "";
  live.update(sphere(), {it});
  EXPECT_TRUE(live.previews()[0]->text);
  EXPECT_TRUE(live.previews()[0]->error.empty());
}

TEST(LivePreview, RemovingAnItemShiftsThePreviews) {
  ProjectItem a = item(), b = item();
  b.text = "Abc";
  LivePreview live;
  live.update(sphere(), {a, b});
  live.update(sphere(), {b});
  ASSERT_EQ(live.previews().size(), 1u);
  EXPECT_EQ(live.previews()[0]->text->glyphs.size(), 3u);
}

TEST(LivePreview, BuildableItemsSkipErrorsAndShortCurves) {
  ProjectItem good = item(), bad = item(), short_curve = item();
  bad.size = 5.0;
  short_curve.curve.resize(1);
  std::vector<ProjectItem> items{good, bad, short_curve};
  LivePreview live;
  live.update(sphere(), items);
  std::vector<size_t> index;
  auto out = buildable_items(items, live.previews(), &index);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(index, std::vector<size_t>{0});
}

TEST(PreviewOverlay, HoldsExactlyThePreviewsLinesAndPoints) {
  ProjectItem it = item();
  LivePreview live;
  live.update(sphere(), {it});
  const ItemFront& p = *live.previews()[0];
  ASSERT_TRUE(p.complete());
  OverlayView view;
  view.hover = Vec3(0, 0, 1);
  OverlayLines o;
  build_overlay_lines(sphere().geometry, {it}, live.previews(), view, o);
  size_t expect = 2 * (p.curve->curve.positions.size() - 1);  // the open curve
  for (const auto& g : p.text->glyphs)
    for (const auto& c : g.contours) expect += 2 * c.path.points.size();  // closed outlines
  EXPECT_EQ(o.lines.size(), expect);
  EXPECT_EQ(o.large_points.size(), it.curve.size());
  EXPECT_EQ(o.small_points.size(), 1u);  // the hover marker

  view.hover_point = 1;  // the cursor is on a curve point: no hover marker
  view.boxes = true;
  view.point_markers = false;
  build_overlay_lines(sphere().geometry, {it}, live.previews(), view, o);  // reuses `o`
  EXPECT_EQ(o.lines.size(), expect + 8 * p.text->glyphs.size());
  EXPECT_TRUE(o.large_points.empty());
  EXPECT_TRUE(o.small_points.empty());
}

TEST(FrameLog, WritesOneRowPerFrame) {
  auto dir = test::make_temp_dir("frame_log");
  auto path = dir / "frames.csv";
  {
    FrameLog log(path);
    FrameRecord r;
    PhaseTimer t;
    t.start();
    t.lap(r.update);
    t.lap(r.draw);
    r.dragging = true;
    r.previews = 1;
    log.write(r);
    log.write(FrameRecord());
    EXPECT_EQ(log.frames(), 2u);
    EXPECT_GE(r.update.wall_ms, 0.0);
    EXPECT_GE(r.update.cpu_ms, 0.0);
  }
  std::ifstream in(path);
  std::string header, row1, row2, extra;
  ASSERT_TRUE(std::getline(in, header));
  ASSERT_TRUE(std::getline(in, row1));
  ASSERT_TRUE(std::getline(in, row2));
  EXPECT_FALSE(std::getline(in, extra));
  auto columns = [](const std::string& s) { return std::count(s.begin(), s.end(), ',') + 1; };
  EXPECT_EQ(columns(header), 16);
  EXPECT_EQ(columns(row1), 16);
  EXPECT_EQ(header.rfind("frame,t_s,update_ms", 0), 0u);
  EXPECT_NE(row1.find(",1,0,1,"), std::string::npos) << row1;  // dragging, not loading, 1 preview
}

TEST(FrameLog, UnwritablePathNamesTheFile) {
  try {
    FrameLog log("/nonexistent-dir/frames.csv");
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/frames.csv"), std::string::npos);
  }
}

}  // namespace
}  // namespace geotext::editor
