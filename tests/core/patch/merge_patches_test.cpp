#include "core/patch/merge_patches.h"

#include <gtest/gtest.h>

#include <string>

#include "core/base/errors.h"

namespace geotext {
namespace {

TEST(MergePatches, RenumbersNewVerticesAndRefusesOverlap) {
  TextPatch a, b;
  a.base_vertex_count = b.base_vertex_count = 10;
  a.replaced_faces = {1, 2};
  a.vertices = {Vec3(0), Vec3(1)};
  a.faces = {{0, 10, 11}};
  a.face_is_text = {1};
  b.replaced_faces = {5};
  b.vertices = {Vec3(2)};
  b.faces = {{3, 10, 4}, {3, 4, 5}};
  b.face_is_text = {1, 0};
  TextPatch m = merge_patches({&a, &b});
  EXPECT_EQ(m.replaced_faces, (std::vector<int>{1, 2, 5}));
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.vertices[2], Vec3(2));
  ASSERT_EQ(m.faces.size(), 3u);
  EXPECT_EQ(m.faces[0], (std::array<int, 3>{0, 10, 11}));
  EXPECT_EQ(m.faces[1], (std::array<int, 3>{3, 12, 4}));  // b's vertex 10 is now 12
  EXPECT_EQ(m.face_is_text, (std::vector<uint8_t>{1, 1, 0}));
  b.replaced_faces = {2, 7};
  try {
    merge_patches({&a, &b});
    FAIL() << "overlapping patches merged";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("items[0] and items[1] overlap"), std::string::npos);
  }
}

}  // namespace
}  // namespace geotext
