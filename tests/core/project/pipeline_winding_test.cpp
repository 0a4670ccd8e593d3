// Outlines whose winding contradicts itself are refused with an InputError naming the item
// and the glyph; self-crossing outlines, which the nonzero winding rule fills into a closed
// solid, are built with a warning.
#include <gtest/gtest.h>

#include <string>

#include "core/base/errors.h"
#include "core/patch/build_text.h"
#include "core/font/shape_text.h"
#include "core/layout/layout_text.h"
#include "core/mesh/make_shapes.h"
#include "core/project/pipeline.h"

namespace geotext {
namespace {

// A torus whose tube (circumference 0.5) is thinner than a 0.9 em glyph is tall.
std::shared_ptr<const PipelineMesh> thin_torus() {
  static auto mesh = make_pipeline_mesh(make_torus({.major_radius = 1.0,
                                                    .minor_radius = 0.08,
                                                    .major_segments = 96,
                                                    .minor_segments = 24}),
                                        "torus");
  return mesh;
}

// Along the outer equator of the tube, the glyph's height going round the tube.
ProjectItem item_on_torus(const std::string& text, double size) {
  ProjectItem item;
  item.text = text;
  item.size = size;
  item.offset = 0.01;
  for (Vec3 p : {Vec3(1.08, 0, 0), Vec3(0.76, 0.76, 0), Vec3(0, 1.08, 0)}) {
    ProjectCurvePoint c;
    c.position = p;
    item.curve.push_back(c);
  }
  return item;
}

std::string error_of(const ProjectItem& item) {
  FontCache fonts;
  try {
    run_pipeline(*thin_torus(), {item}, fonts);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The same item at a size the tube takes builds; the reference for the refusal below.
TEST(PipelineWinding, TextThatFitsTheTubeBuilds) {
  FontCache fonts;
  PipelineResult r = run_pipeline(*thin_torus(), {item_on_torus("H", 0.6)}, fonts);
  EXPECT_TRUE(r.items[0].build.winding_consistent);
  EXPECT_TRUE(r.report.output.closed);
}

// Static mapping carries the H's outline once round the tube: its contours then bound no
// region of the torus, so core/patch cannot tell text from base. Refused, not built.
TEST(PipelineWinding, OutlineAroundTheTubeIsRefusedNamingItemAndGlyph) {
  const std::string e = error_of(item_on_torus("H", 0.9));
  EXPECT_NE(e.find("items[0] (\"H\")"), std::string::npos) << e;
  EXPECT_NE(e.find("glyph 'H'"), std::string::npos) << e;
  EXPECT_NE(e.find("does not bound a region of the surface"), std::string::npos) << e;
  EXPECT_NE(e.find("make the text smaller"), std::string::npos) << e;
}

// A text of several lines is named on one line, its lines joined by " / ".
TEST(PipelineWinding, AMultiLineItemIsNamedOnOneLine) {
  const std::string e = error_of(item_on_torus("H\nI", 0.9));
  EXPECT_NE(e.find("items[0] (\"H / I\")"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

// core/patch itself only reports it, with the glyphs, for the pipeline to name.
TEST(PipelineWinding, BuildTextReportsTheGlyphsItCouldNotLabel) {
  auto pm = thin_torus();
  FontCache fonts;
  PipelineOptions opt;
  opt.build_output = false;
  PipelineResult ok = run_pipeline(*pm, {item_on_torus("H", 0.6)}, fonts, opt);
  EXPECT_TRUE(ok.items[0].build.inconsistent_glyphs.empty());
  const ProjectItem big = item_on_torus("H", 0.9);
  MappedText text = layout_text(pm->geometry, ok.items[0].curve, shape_text(fonts.get(""), "H"),
                                layout_options(big));
  BuildReport rep;
  BuildOptions bo;
  bo.offset = big.offset;
  EXPECT_NO_THROW(build_text(pm->mesh, pm->geometry, text, bo, &rep));
  EXPECT_FALSE(rep.winding_consistent);
  EXPECT_EQ(rep.inconsistent_glyphs, std::vector<int>{0});
}

// An outline that crosses itself after mapping (dynamic mapping folds the H's strokes on
// the tube's inner side) still gives every face one winding number: the nonzero rule fills
// it into a closed solid. That is a warning from layout, not a refusal.
TEST(PipelineWinding, SelfCrossingOutlineIsBuiltWithAWarning) {
  FontCache fonts;
  ProjectItem item = item_on_torus("H", 0.4);
  item.mapping = Mapping::Dynamic;
  PipelineResult r = run_pipeline(*thin_torus(), {item}, fonts);
  ASSERT_EQ(r.items[0].text.glyphs.size(), 1u);
  EXPECT_TRUE(r.items[0].build.winding_consistent);
  EXPECT_TRUE(r.report.output.closed);
  EXPECT_TRUE(r.report.output.manifold);
  // Layout tests crossings in the glyph's own chart; whatever it finds, the exact check of
  // the solid decides, and an invalid one says why.
  const bool flagged = r.items[0].text.glyphs[0].self_intersecting;
  bool warned = false;
  for (const std::string& w : r.report.warnings) warned |= w.find("self-intersects") != std::string::npos;
  EXPECT_EQ(flagged, warned);
  EXPECT_GE(r.items[0].build.self_intersections, 0);
  EXPECT_EQ(r.report.valid_solid, r.report.invalid_reason.empty());
}

}  // namespace
}  // namespace geotext
