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

// A first patch without new vertices leaves the second's numbered as they were; the replaced
// faces come out sorted however each patch listed them, and one patch alone is itself.
TEST(MergePatches, KeepsNumbersWhereNothingComesBeforeAndSortsTheReplacedFaces) {
  TextPatch a, b;
  a.base_vertex_count = b.base_vertex_count = 10;
  a.replaced_faces = {7, 3};
  a.faces = {{1, 2, 3}};
  a.face_is_text = {0};
  b.replaced_faces = {5, 1};
  b.vertices = {Vec3(4), Vec3(5)};
  b.faces = {{3, 10, 11}, {11, 10, 4}};
  b.face_is_text = {1, 1};
  const TextPatch m = merge_patches({&a, &b});
  EXPECT_EQ(m.replaced_faces, (std::vector<int>{1, 3, 5, 7}));
  ASSERT_EQ(m.faces.size(), 3u);
  EXPECT_EQ(m.faces[1], (std::array<int, 3>{3, 10, 11}));
  EXPECT_EQ(m.faces[2], (std::array<int, 3>{11, 10, 4}));
  EXPECT_EQ(m.vertices, b.vertices);
  const TextPatch one = merge_patches({&b});
  EXPECT_EQ(one.replaced_faces, (std::vector<int>{1, 5}));
  EXPECT_EQ(one.faces, b.faces);
  EXPECT_EQ(one.vertices, b.vertices);
  EXPECT_EQ(one.face_is_text, b.face_is_text);
}

}  // namespace
}  // namespace geotext
