// Where separately built parts of a merged patch meet: a text-only patch of two parts, each
// with faces far from the other, whose one crossing pair lies behind those faces in the
// patch's order, so that the pair is named by its faces' places in the patch.
#include "core/patch/check_patch.h"

#include <gtest/gtest.h>

#include "core/mesh/make_shapes.h"

namespace geotext {
namespace {

TEST(FindPatchPartsMeeting, NamesTheCrossingPairByItsPatchFaces) {
  const Mesh base = make_box({{2, 2, 2}, 2});
  const int o = static_cast<int>(base.n_vertices());
  TextPatch p;
  p.base_vertex_count = o;
  p.text_only = true;
  auto triangle = [&](Vec3 a, Vec3 b, Vec3 c) {
    const int first = o + static_cast<int>(p.vertices.size());
    p.vertices.insert(p.vertices.end(), {a, b, c});
    p.faces.push_back({first, first + 1, first + 2});
  };
  // Part 0: two triangles far off along -x, then one flat in z = 0 around the origin.
  triangle({-10, 0, 0}, {-9, 0, 0}, {-10, 1, 0});
  triangle({-8, 0, 0}, {-7, 0, 0}, {-8, 1, 0});
  triangle({-1, -1, 0}, {1, -1, 0}, {0, 1, 0});
  // Part 1: one far off along +x, one standing through the flat one, one touching nothing.
  triangle({9, 0, 0}, {10, 0, 0}, {9, 1, 0});
  triangle({0, -0.2, -1}, {0, 0.2, -1}, {0, 0, 1});
  triangle({0, 5, 0}, {1, 5, 0}, {0, 6, 0});
  p.face_is_text.assign(p.faces.size(), 1);
  const std::vector<int> part{0, 0, 0, 1, 1, 1};
  const auto meeting = find_patch_parts_meeting(base, p, part);
  ASSERT_EQ(meeting.size(), 1u);
  EXPECT_EQ(std::min(meeting[0].patch_face, meeting[0].other), 2);
  EXPECT_EQ(std::max(meeting[0].patch_face, meeting[0].other), 4);
  EXPECT_FALSE(meeting[0].other_is_base);
  // One part: nothing across parts to meet.
  EXPECT_TRUE(find_patch_parts_meeting(base, p, std::vector<int>(6, 0)).empty());
}

}  // namespace
}  // namespace geotext
