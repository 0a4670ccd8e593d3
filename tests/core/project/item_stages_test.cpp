// The front half of one item's pipeline: which stages an edit makes stale, and the stage
// functions against the whole pipeline on an analytic plane.
#include "core/project/item_stages.h"

#include <gtest/gtest.h>

#include "core/base/errors.h"
#include "core/mesh/make_shapes.h"
#include "core/project/pipeline.h"

namespace geotext {
namespace {

ProjectItem item_on_plane() {
  ProjectItem it;
  it.text = "Hi";
  it.size = 0.5;
  it.offset = 0.05;
  for (double x : {-1.0, 0.0, 1.0}) {
    ProjectCurvePoint p;
    p.position = {x, 0.1 * x * x, 0.0};
    it.curve.push_back(p);
  }
  return it;
}

TEST(StageChanges, EachEditMakesItsStageAndTheLaterOnesStale) {
  const ProjectItem a = item_on_plane();
  EXPECT_FALSE(stage_changes(a, a).any());

  ProjectItem b = a;
  for (auto change : {+[](ProjectItem& i) { i.offset = 0.07; },
                      +[](ProjectItem& i) { i.text_only = true; },
                      +[](ProjectItem& i) { i.normal_mode = OffsetNormals::GlyphAverage; }}) {
    b = a;
    change(b);
    const StageDirty d = stage_changes(a, b);
    EXPECT_FALSE(d.curve || d.shape || d.layout);
    EXPECT_TRUE(d.build);
  }
  for (auto change : {+[](ProjectItem& i) { i.text = "X"; },
                      +[](ProjectItem& i) { i.font = "DejaVu Sans"; }}) {
    b = a;
    change(b);
    const StageDirty d = stage_changes(a, b);
    EXPECT_FALSE(d.curve);
    EXPECT_TRUE(d.shape && d.layout && d.build);
  }
  for (auto change : {+[](ProjectItem& i) { i.size *= 2; },
                      +[](ProjectItem& i) { i.fit = true; },
                      +[](ProjectItem& i) { i.mapping = Mapping::Dynamic; },
                      +[](ProjectItem& i) { i.samples = 9; },
                      +[](ProjectItem& i) { i.spacing = 0.1; },
                      +[](ProjectItem& i) { i.start = 0.2; },
                      +[](ProjectItem& i) { i.align = Align::Center; }}) {
    b = a;
    change(b);
    const StageDirty d = stage_changes(a, b);
    EXPECT_FALSE(d.curve || d.shape);
    EXPECT_TRUE(d.layout && d.build);
  }
  for (auto change : {+[](ProjectItem& i) { i.curve[0].position.x += 0.1; },
                      +[](ProjectItem& i) { i.curve[1].face = 3; },
                      +[](ProjectItem& i) { i.curve.pop_back(); },
                      +[](ProjectItem& i) { i.closed = true; }}) {
    b = a;
    change(b);
    const StageDirty d = stage_changes(a, b);
    EXPECT_FALSE(d.shape);
    EXPECT_TRUE(d.curve && d.layout && d.build);
  }
}

TEST(ItemStages, StagesGiveWhatThePipelineBuildsOn) {
  const auto pm = make_pipeline_mesh(make_plane({.size_x = 4, .size_y = 3, .res_x = 24, .res_y = 18}));
  const ProjectItem item = item_on_plane();
  const ItemCurve ic = make_item_curve(*pm, item);
  ASSERT_EQ(ic.points.size(), 3u);
  for (size_t i = 0; i < 3; ++i)  // on the plane z = 0 every point snaps straight down
    EXPECT_NEAR(glm::length(ic.snapped.points[i].position - item.curve[i].position), 0.0, 1e-12);
  EXPECT_TRUE(ic.warnings().empty());
  FontCache fonts;
  const GlyphRun run = shape_item(fonts, item);
  const MappedText text = layout_item(*pm, item, ic.curve, run);

  const PipelineResult r = run_pipeline(*pm, {item}, fonts);
  ASSERT_EQ(r.items.size(), 1u);
  EXPECT_EQ(r.items[0].curve.length, ic.curve.length);
  ASSERT_EQ(r.items[0].text.glyphs.size(), text.glyphs.size());
  for (size_t g = 0; g < text.glyphs.size(); ++g) {
    EXPECT_EQ(r.items[0].text.glyphs[g].start_s, text.glyphs[g].start_s);
    EXPECT_EQ(r.items[0].text.glyphs[g].contours.size(), text.glyphs[g].contours.size());
  }
}

TEST(ItemStages, PointOffTheSurfaceIsNamed) {
  const auto pm = make_pipeline_mesh(make_plane({.size_x = 4, .size_y = 3, .res_x = 8, .res_y = 6}));
  ProjectItem item = item_on_plane();
  item.curve[2].position.z = 2.0;
  SnapOptions snap;
  snap.point_name = [](size_t i) { return "point #" + std::to_string(i); };
  try {
    make_item_curve(*pm, item, snap);
    FAIL() << "a point 2 above the plane snapped";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point #2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace geotext
