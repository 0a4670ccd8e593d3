// The front half of one item's pipeline: which stages an edit makes stale, the stage
// functions against the whole pipeline on an analytic plane, the staged items that keep
// each stage's result until an edit makes it stale, and the pipeline started from them.
#include "core/project/item_stages.h"

#include <gtest/gtest.h>

#include "core/base/errors.h"
#include "core/logo/read_svg_logo.h"
#include "core/mesh/make_shapes.h"
#include "core/project/pipeline.h"
#include "core/project/staged_items.h"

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
                      +[](ProjectItem& i) { i.font = "DejaVu Sans"; },
                      +[](ProjectItem& i) { i.svg = "logo.svg"; },
                      +[](ProjectItem& i) { i.variations = {{"wght", 700}}; }}) {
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
                      +[](ProjectItem& i) { i.align = Align::Center; },
                      +[](ProjectItem& i) { i.line_spacing = 1.5; }}) {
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

// A logo item (no text) goes through the same stages as one glyph, and on a plane its
// text region has the logo's area at the item's size: the logo is size high.
TEST(ItemStages, LogoIsOneGlyphWithItsAreaAtTheItemsSize) {
  const auto pm = make_pipeline_mesh(make_plane({.size_x = 4, .size_y = 3, .res_x = 24, .res_y = 18}));
  ProjectItem item = item_on_plane();
  item.text.clear();
  item.svg = std::string(GEOTEXT_SOURCE_DIR) + "/assets/logo.svg";
  item.size = 0.8;
  FontCache fonts;
  const GlyphRun run = shape_item(fonts, item);
  ASSERT_EQ(run.glyphs.size(), 1u);
  EXPECT_NEAR(run.glyphs[0].outline.max.y, 1.0, 1e-12);

  const SvgLogo logo = read_svg_logo(item.svg);
  double area = 0.0;
  for (const Contour& c : logo.contours) area += c.signed_area;
  const double h = logo.max.y - logo.min.y;
  const PipelineResult r = run_pipeline(*pm, {item}, fonts);
  ASSERT_EQ(r.report.items.size(), 1u);
  EXPECT_EQ(r.report.items[0].svg, item.svg.string());
  // Arcs sampled as chords lose a little area (samples = 4 per segment).
  EXPECT_NEAR(r.report.items[0].text_area, area / (h * h) * item.size * item.size,
              0.03 * area / (h * h) * item.size * item.size);
}

TEST(ItemStages, BadLogoStopsTheFrontWithTheFileNamed) {
  ProjectItem item = item_on_plane();
  item.svg = "/nonexistent-dir/mark.svg";
  FontCache fonts;
  FrontOptions opt;
  const auto pm = make_pipeline_mesh(make_plane({.size_x = 4, .size_y = 3, .res_x = 8, .res_y = 6}));
  const auto front = update_item_front(*pm, item, fonts, opt);
  EXPECT_TRUE(front->curve);
  EXPECT_FALSE(front->run);
  EXPECT_NE(front->error.find("/nonexistent-dir/mark.svg"), std::string::npos) << front->error;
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

std::shared_ptr<const PipelineMesh> plane() {
  static auto pm =
      make_pipeline_mesh(make_plane({.size_x = 4, .size_y = 3, .res_x = 24, .res_y = 18}));
  return pm;
}

// Each edit re-runs its stage and the ones after it, and hands the earlier stages' parts on
// unchanged (the same objects, not copies); an offset edit keeps the whole front.
TEST(StagedItems, AnEditRerunsOnlyTheStagesItMakesStale) {
  FontCache fonts;
  StagedItems staged;
  ProjectItem item = item_on_plane();
  EXPECT_EQ(staged.update(*plane(), {item}, fonts), 1u);
  const auto first = staged.fronts().at(0);
  ASSERT_TRUE(first->complete()) << first->error;
  EXPECT_EQ(staged.runs().curves, 1u);
  EXPECT_EQ(staged.runs().shapes, 1u);
  EXPECT_EQ(staged.runs().layouts, 1u);

  item.offset = -0.02;  // the patch stage's alone
  EXPECT_EQ(staged.update(*plane(), {item}, fonts), 0u);
  EXPECT_EQ(staged.fronts()[0], first);

  item.spacing = 0.1;  // layout
  EXPECT_EQ(staged.update(*plane(), {item}, fonts), 1u);
  const auto spaced = staged.fronts()[0];
  EXPECT_EQ(spaced->curve, first->curve);
  EXPECT_EQ(spaced->run, first->run);
  EXPECT_NE(spaced->text, first->text);
  EXPECT_EQ(staged.runs().layouts, 2u);

  item.curve[1].position.y += 0.05;  // curve
  staged.update(*plane(), {item}, fonts);
  const auto moved = staged.fronts()[0];
  EXPECT_NE(moved->curve, spaced->curve);
  EXPECT_EQ(moved->run, first->run);
  EXPECT_EQ(staged.runs().curves, 2u);
  EXPECT_EQ(staged.runs().shapes, 1u);

  item.text = "Hij";  // shape
  staged.update(*plane(), {item}, fonts);
  EXPECT_EQ(staged.fronts()[0]->curve, moved->curve);
  EXPECT_NE(staged.fronts()[0]->run, first->run);
  EXPECT_EQ(staged.fronts()[0]->text->glyphs.size(), 3u);
  EXPECT_EQ(staged.runs().shapes, 2u);
  EXPECT_EQ(staged.runs().layouts, 4u);

  // The kept front is what a front from scratch gives.
  const auto fresh = update_item_front(*plane(), item, fonts, {});
  EXPECT_EQ(fresh->curve->curve.positions, staged.fronts()[0]->curve->curve.positions);
  ASSERT_EQ(fresh->text->glyphs.size(), 3u);
  for (size_t g = 0; g < 3; ++g)
    EXPECT_EQ(fresh->text->glyphs[g].start_s, staged.fronts()[0]->text->glyphs[g].start_s);
}

// A stage's bad input stops the front there, keeps the earlier parts, and is not thrown;
// the pipeline throws it with its own type.
TEST(StagedItems, AStagesErrorIsKeptAndThePipelineThrowsIt) {
  FontCache fonts;
  StagedItems staged;
  ProjectItem item = item_on_plane();
  item.size = 10.0;  // far longer than the curve: the layout refuses it
  staged.update(*plane(), {item}, fonts);
  const auto& f = *staged.fronts()[0];
  EXPECT_TRUE(f.curve && f.run);
  EXPECT_FALSE(f.text);
  EXPECT_FALSE(f.complete());
  EXPECT_FALSE(f.error.empty());
  EXPECT_THROW(std::rethrow_exception(f.failure), InputError);
  EXPECT_THROW(run_pipeline(*plane(), {item}, fonts, {}, staged.fronts()), InputError);

  item.font = "/nonexistent/font.ttf";
  item.size = 0.5;
  staged.update(*plane(), {item}, fonts);
  EXPECT_FALSE(staged.fronts()[0]->run);
  EXPECT_THROW(std::rethrow_exception(staged.fronts()[0]->failure), FontError);
}

// Started from complete fronts, the pipeline skips Snap, Curve and Layout and builds what a
// run from scratch builds; a front whose run lacks glyphs (the preview allows them) is
// refused as the build's own shaping refuses them.
TEST(StagedItems, ThePipelineStartsFromCompleteFronts) {
  FontCache fonts;
  StagedItems staged;
  const ProjectItem item = item_on_plane();
  staged.update(*plane(), {item}, fonts);
  std::vector<PipelineStage> stages;
  PipelineOptions opt;
  opt.on_stage = [&](PipelineStage s, size_t) { stages.push_back(s); };
  const PipelineResult from_front = run_pipeline(*plane(), {item}, fonts, opt, staged.fronts());
  EXPECT_EQ(stages, (std::vector<PipelineStage>{PipelineStage::Build, PipelineStage::Merge,
                                                PipelineStage::Output, PipelineStage::Check}));
  const PipelineResult scratch = run_pipeline(*plane(), {item}, fonts);
  EXPECT_EQ(from_front.patch.faces, scratch.patch.faces);
  EXPECT_EQ(from_front.patch.vertices, scratch.patch.vertices);
  EXPECT_EQ(from_front.report.counts.text_faces, scratch.report.counts.text_faces);
  EXPECT_EQ(from_front.report.items[0].curve_length, scratch.report.items[0].curve_length);

  FrontOptions lenient;
  lenient.shape.allow_missing = true;
  ProjectItem odd = item;
  odd.text = "H\xe4\xb8\x80";  // U+4E00, a CJK ideograph the bundled font lacks
  const auto front = update_item_front(*plane(), odd, fonts, lenient);
  ASSERT_TRUE(front->complete()) << front->error;
  ASSERT_FALSE(front->text->missing.empty());
  EXPECT_THROW(run_pipeline(*plane(), {odd}, fonts, {}, {front}), FontError);
}

}  // namespace
}  // namespace geotext
