// Editor logic without a GL context: commands, undo/redo, gestures and dirty state.
#include "editor/app/document.h"

#include <gtest/gtest.h>

#include "editor/app/commands.h"

namespace geotext::editor {
namespace {

ProjectCurvePoint pt(int face, double x) {
  SurfacePoint s;
  s.face = face;
  s.bary = {0.2, 0.3, 0.5};
  return curve_point(s, {x, 0, 0});
}

EditorDocument fresh() {
  EditorDocument doc;
  Project p;
  p.mesh = "/tmp/mesh.ply";
  p.items.push_back(default_item(10.0));
  doc.reset(p);
  return doc;
}

TEST(EditorDocument, FreshDocumentIsCleanAndHasNoHistory) {
  EditorDocument doc = fresh();
  EXPECT_FALSE(doc.dirty());
  EXPECT_FALSE(doc.can_undo());
  EXPECT_FALSE(doc.can_redo());
  EXPECT_NEAR(doc.project().items[0].size, 0.6, 1e-12);  // 6% of the diagonal
}

TEST(EditorDocument, EveryCommandIsOneUndoStep) {
  EditorDocument doc = fresh();
  append_point(doc, 0, pt(1, 1));
  append_point(doc, 0, pt(2, 2));
  insert_point(doc, 0, 1, pt(3, 1.5));
  ASSERT_EQ(doc.project().items[0].curve.size(), 3u);
  EXPECT_EQ(doc.project().items[0].curve[1].face, 3);
  delete_point(doc, 0, 0);
  set_closed(doc, 0, true);
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(doc.undo_label(), "close curve");
  ASSERT_TRUE(doc.undo());
  EXPECT_FALSE(doc.project().items[0].closed);
  ASSERT_TRUE(doc.undo());  // delete
  EXPECT_EQ(doc.project().items[0].curve.size(), 3u);
  ASSERT_TRUE(doc.undo());  // insert
  ASSERT_TRUE(doc.undo());  // append 2
  ASSERT_TRUE(doc.undo());  // append 1
  EXPECT_TRUE(doc.project().items[0].curve.empty());
  EXPECT_FALSE(doc.can_undo());
  EXPECT_FALSE(doc.dirty());  // back where it was opened
  ASSERT_TRUE(doc.redo());
  EXPECT_EQ(doc.project().items[0].curve.size(), 1u);
  EXPECT_TRUE(doc.dirty());
}

TEST(EditorDocument, TheUnitIsOneUndoStepAndSetTwiceIsOne) {
  EditorDocument doc = fresh();
  EXPECT_EQ(doc.project().unit, LengthUnit::Millimeter);
  const auto before = doc.revision();
  set_unit(doc, LengthUnit::Inch);
  set_unit(doc, LengthUnit::Inch);  // unchanged: no second step
  EXPECT_EQ(doc.project().unit, LengthUnit::Inch);
  EXPECT_GT(doc.revision(), before);
  EXPECT_EQ(doc.undo_label(), "set unit to in");
  EXPECT_TRUE(doc.dirty());
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.project().unit, LengthUnit::Millimeter);
  EXPECT_FALSE(doc.can_undo());
}

TEST(EditorDocument, NewEditClearsRedo) {
  EditorDocument doc = fresh();
  append_point(doc, 0, pt(1, 1));
  doc.undo();
  EXPECT_TRUE(doc.can_redo());
  append_point(doc, 0, pt(2, 2));
  EXPECT_FALSE(doc.can_redo());
}

TEST(EditorDocument, ADragIsOneUndoStep) {
  EditorDocument doc = fresh();
  append_point(doc, 0, pt(1, 1));
  append_point(doc, 0, pt(2, 2));
  doc.begin_gesture("move curve point");
  for (int i = 0; i < 20; ++i) move_point(doc, 0, 1, pt(10 + i, 3 + i));
  doc.end_gesture();
  EXPECT_EQ(doc.project().items[0].curve[1].face, 29);
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.project().items[0].curve[1].face, 2);
  ASSERT_TRUE(doc.redo());
  EXPECT_EQ(doc.project().items[0].curve[1].face, 29);
}

TEST(EditorDocument, AGestureThatChangesNothingLeavesNoStep) {
  EditorDocument doc = fresh();
  doc.begin_gesture("slider");
  doc.end_gesture();
  EXPECT_FALSE(doc.can_undo());
  uint64_t rev = doc.revision();
  doc.edit("no-op", [](Project&) {});
  EXPECT_EQ(doc.revision(), rev);
  EXPECT_FALSE(doc.can_undo());
}

TEST(EditorDocument, SavedStateFollowsUndo) {
  EditorDocument doc = fresh();
  append_point(doc, 0, pt(1, 1));
  doc.mark_saved("/tmp/p.json");
  EXPECT_FALSE(doc.dirty());
  append_point(doc, 0, pt(2, 2));
  EXPECT_TRUE(doc.dirty());
  doc.undo();
  EXPECT_FALSE(doc.dirty());  // equal to the saved state again
  doc.undo();
  EXPECT_TRUE(doc.dirty());
  ASSERT_TRUE(doc.file());
  EXPECT_EQ(*doc.file(), "/tmp/p.json");
}

TEST(EditorDocument, RecoveredWorkStartsUnsaved) {
  EditorDocument doc;
  doc.reset(Project{}, std::nullopt, /*unsaved=*/true);
  EXPECT_TRUE(doc.dirty());
}

TEST(EditorDocument, SetItemKeepsTheCurve) {
  EditorDocument doc = fresh();
  append_point(doc, 0, pt(1, 1));
  ProjectItem edited = doc.project().items[0];
  edited.text = "Hello";
  edited.curve.clear();  // a panel's stale copy must not drop points
  set_item(doc, 0, edited, "edit text");
  EXPECT_EQ(doc.project().items[0].text, "Hello");
  EXPECT_EQ(doc.project().items[0].curve.size(), 1u);
}

TEST(EditorDocument, ItemsAreAddedAndRemoved) {
  EditorDocument doc = fresh();
  add_item(doc, default_item(1.0));
  EXPECT_EQ(doc.project().items.size(), 2u);
  remove_item(doc, 0);
  EXPECT_EQ(doc.project().items.size(), 1u);
  EXPECT_NEAR(doc.project().items[0].size, 0.06, 1e-12);
  doc.undo();
  doc.undo();
  EXPECT_EQ(doc.project().items.size(), 1u);
  EXPECT_NEAR(doc.project().items[0].size, 0.6, 1e-12);
}

}  // namespace
}  // namespace geotext::editor
