// What the item panel shows of the exact validity check, and its "Use X" button: the
// validity per document item (built items only, cross-item intersections on both), the
// "use largest valid offset" command as one undo step, the Normals combo's order; and the
// whole loop on a thin plate, where the largest valid engraving is the plate's thickness.
#include "editor/app/item_validity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "editor/app/commands.h"
#include "editor/app/patch_draw_order.h"
#include "tests/editor/thin_plate.h"

namespace geotext::editor {
namespace {

ItemReport checked(bool valid) {
  ItemReport r;
  r.self_intersections = valid ? 0 : 12;
  r.valid_solid = valid;
  if (!valid) {
    r.invalid_reason = "the embossed text is not a valid solid: glyph 'A' meets itself";
    r.max_valid_offset = 0.25;
  }
  return r;
}

TEST(ItemValidity, MapsDocumentItemsThroughTheBuiltIndex) {
  // Document items 0, 1, 2; item 1 was not buildable, so the report holds items 0 and 2.
  Report report;
  report.items = {checked(true), checked(false)};
  report.valid_solid = false;
  report.invalid_reason = "items[1] (\"A\"): ...";
  const std::vector<size_t> built = {0, 2};

  ItemValidity v0 = item_validity(report, built, 0);
  EXPECT_EQ(v0.state, ItemValidity::State::Valid);  // another item's failure is not its own
  EXPECT_EQ(item_validity(report, built, 1).state, ItemValidity::State::Unchecked);
  ItemValidity v2 = item_validity(report, built, 2);
  ASSERT_EQ(v2.state, ItemValidity::State::Invalid);
  EXPECT_EQ(v2.reason, report.items[1].invalid_reason);
  ASSERT_TRUE(v2.max_valid_offset);
  EXPECT_EQ(*v2.max_valid_offset, 0.25);
  EXPECT_EQ(item_validity(report, built, 3).state, ItemValidity::State::Unchecked);
}

TEST(ItemValidity, ItemsThatIntersectEachOtherAreBothInvalid) {
  Report report;
  report.items = {checked(true), checked(true)};
  report.valid_solid = false;
  report.invalid_reason = "items[0] and items[1] intersect each other (exact check)";
  for (size_t i : {0u, 1u}) {
    ItemValidity v = item_validity(report, {0, 1}, i);
    EXPECT_EQ(v.state, ItemValidity::State::Invalid);
    EXPECT_EQ(v.reason, report.invalid_reason);
    EXPECT_FALSE(v.max_valid_offset);  // moving one of them is the fix, not an offset
  }
  report.valid_solid = true;
  EXPECT_EQ(item_validity(report, {0, 1}, 1).state, ItemValidity::State::Valid);
}

TEST(ItemValidity, UncheckedItemIsNeitherValidNorInvalid) {
  Report report;
  report.items = {ItemReport{}};  // self_intersections -1: the exact check did not run
  EXPECT_EQ(item_validity(report, {0}, 0).state, ItemValidity::State::Unchecked);
}

TEST(UseLargestValidOffset, SetsTheOffsetAsOneUndoableStep) {
  EditorDocument doc;
  Project p;
  p.items = {default_item(10.0), default_item(10.0)};
  p.items[1].offset = 0.9;
  doc.reset(p);
  ItemValidity v;
  v.state = ItemValidity::State::Invalid;
  v.max_valid_offset = 0.3125;
  ASSERT_TRUE(use_largest_valid_offset(doc, 1, v));
  EXPECT_EQ(doc.project().items[1].offset, 0.3125);
  EXPECT_EQ(doc.project().items[0].offset, 0.0);  // only the given item
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(doc.undo_label(), "use largest valid offset");
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.project().items[1].offset, 0.9);
  EXPECT_FALSE(doc.can_undo());
  EXPECT_FALSE(doc.dirty());
  ASSERT_TRUE(doc.redo());
  EXPECT_EQ(doc.project().items[1].offset, 0.3125);
}

TEST(UseLargestValidOffset, NothingToUseEditsNothing) {
  EditorDocument doc;
  Project p;
  p.items = {default_item(10.0)};
  p.items[0].offset = 0.5;
  doc.reset(p);
  ItemValidity valid;
  valid.state = ItemValidity::State::Valid;
  valid.max_valid_offset = 0.1;  // a stale value must not be applied to a valid item
  EXPECT_FALSE(use_largest_valid_offset(doc, 0, valid));
  ItemValidity unsearched;
  unsearched.state = ItemValidity::State::Invalid;
  EXPECT_FALSE(use_largest_valid_offset(doc, 0, unsearched));
  EXPECT_EQ(doc.project().items[0].offset, 0.5);
  EXPECT_FALSE(doc.can_undo());
}

TEST(NormalModeChoices, DefaultFirstEachModeOnceByItsProjectName) {
  EXPECT_EQ(kNormalModeChoices[0], ProjectItem{}.normal_mode);
  EXPECT_EQ(kNormalModeChoices[0], OffsetNormals::Smooth);
  std::set<OffsetNormals> seen(kNormalModeChoices.begin(), kNormalModeChoices.end());
  EXPECT_EQ(seen, (std::set<OffsetNormals>{OffsetNormals::Vertex, OffsetNormals::GlyphAverage,
                                           OffsetNormals::Smooth}));
  const char* shown[] = {"smooth", "vertex", "average"};
  for (size_t k = 0; k < kNormalModeChoices.size(); ++k) {
    EXPECT_STREQ(to_string(kNormalModeChoices[k]), shown[k]);
    EXPECT_EQ(parse_offset_normals(shown[k]), kNormalModeChoices[k]);
    EXPECT_EQ(normal_mode_choice(kNormalModeChoices[k]), static_cast<int>(k));
  }
  // The enum keeps its order (project files and the CLI name modes, but code may cast).
  EXPECT_EQ(static_cast<int>(OffsetNormals::Vertex), 0);
  EXPECT_EQ(static_cast<int>(OffsetNormals::GlyphAverage), 1);
  EXPECT_EQ(static_cast<int>(OffsetNormals::Smooth), 2);
}

// The editor's build as request_build makes it: the patch on the base, no output mesh.
PipelineResult live_build(const std::vector<ProjectItem>& items) {
  FontCache fonts;
  PipelineOptions po;
  po.build_output = false;
  po.check_output = false;
  return run_pipeline(test::thin_plate(), items, fonts, po);
}

int red_faces(const TextPatch& patch) {
  return patch_draw_order(patch).count[static_cast<size_t>(PatchColor::Intersecting)];
}

TEST(ItemValidity, EngravingThroughAThinPlateAndTheLargestValidOffset) {
  const double depth = 3 * test::kPlateThickness;
  EditorDocument doc;
  Project p;
  p.items = {test::plate_item(-depth)};
  doc.reset(p);

  PipelineResult r = live_build(doc.project().items);
  ItemValidity v = item_validity(r.report, {0}, 0);
  ASSERT_EQ(v.state, ItemValidity::State::Invalid);
  EXPECT_NE(v.reason.find("not a valid solid"), std::string::npos) << v.reason;
  EXPECT_NE(v.reason.find("the far side of a thin part"), std::string::npos) << v.reason;
  EXPECT_GT(red_faces(r.patch), 0);  // the viewer shows where
  ASSERT_TRUE(v.max_valid_offset);
  // The floor reaches the bottom face at the plate's thickness; ten bisection steps on
  // [0, depth] find it to within depth / 2^10 (two steps of slack).
  EXPECT_LT(*v.max_valid_offset, 0.0);
  EXPECT_LE(-*v.max_valid_offset, test::kPlateThickness);
  EXPECT_GE(-*v.max_valid_offset, test::kPlateThickness - depth / 512);

  ASSERT_TRUE(use_largest_valid_offset(doc, 0, v));
  PipelineResult fixed = live_build(doc.project().items);
  ItemValidity after = item_validity(fixed.report, {0}, 0);
  EXPECT_EQ(after.state, ItemValidity::State::Valid) << after.reason;
  EXPECT_TRUE(fixed.report.valid_solid);
  EXPECT_EQ(red_faces(fixed.patch), 0);  // the red goes away

  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.project().items[0].offset, -depth);
}

}  // namespace
}  // namespace geotext::editor
