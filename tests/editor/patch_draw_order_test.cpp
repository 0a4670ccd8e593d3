// The viewer's colour groups of a patch: intersecting faces (red) whatever their kind,
// then the other text faces, then the surface, each face exactly once.
#include "editor/app/patch_draw_order.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace geotext::editor {
namespace {

TextPatch hand_patch() {
  TextPatch p;
  p.faces.assign(6, {0, 1, 2});
  p.face_is_text = {1, 0, 1, 0, 1, 0};
  return p;
}

TEST(PatchDrawOrder, WithoutAnExactCheckNothingIsRed) {
  PatchDrawOrder o = patch_draw_order(hand_patch());
  EXPECT_EQ(o.count[0], 0);
  EXPECT_EQ(o.count[1], 3);
  EXPECT_EQ(o.count[2], 3);
  EXPECT_EQ(o.faces, (std::vector<int>{0, 2, 4, 1, 3, 5}));
}

TEST(PatchDrawOrder, IntersectingFacesComeFirstWhateverTheirKind) {
  TextPatch p = hand_patch();
  p.face_intersects = {0, 1, 1, 0, 0, 0};  // a surface face and a text face
  PatchDrawOrder o = patch_draw_order(p);
  EXPECT_EQ(o.count[static_cast<size_t>(PatchColor::Intersecting)], 2);
  EXPECT_EQ(o.count[static_cast<size_t>(PatchColor::Text)], 2);
  EXPECT_EQ(o.count[static_cast<size_t>(PatchColor::Surface)], 2);
  EXPECT_EQ(o.faces, (std::vector<int>{1, 2, 0, 4, 3, 5}));
  EXPECT_EQ(patch_face_color(p, 1), PatchColor::Intersecting);
  EXPECT_EQ(patch_face_color(p, 4), PatchColor::Text);
  EXPECT_EQ(patch_face_color(p, 5), PatchColor::Surface);
}

TEST(PatchDrawOrder, AllZeroFlagsAndShortArraysAreHandled) {
  TextPatch p = hand_patch();
  p.face_intersects.assign(6, 0);
  EXPECT_EQ(patch_draw_order(p).count[0], 0);
  p.face_is_text.resize(2);  // a patch made by hand may carry fewer flags
  p.face_intersects = {1};
  PatchDrawOrder o = patch_draw_order(p);
  EXPECT_EQ(o.count[0], 1);
  EXPECT_EQ(o.count[1], 0);  // face 0 is red, face 1 is surface, the rest have no flag
  EXPECT_EQ(o.count[2], 5);
  std::vector<int> sorted = o.faces;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

}  // namespace
}  // namespace geotext::editor
