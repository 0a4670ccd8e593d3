// Glyph groups built while the layout goes on: the text's patch and report are the ones
// build_text makes without them, a group a later glyph joins is not taken, and which groups
// are taken does not depend on the thread count.
#include "core/patch/build_groups_ahead.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "core/layout/layout_text.h"
#include "core/mesh/make_shapes.h"
#include "core/patch/glyph_groups.h"
#include "tests/core/cut/contour_fixture.h"
#include "tests/core/layout/layout_test_util.h"

namespace geotext {
namespace {

using test::at_height;
using test::ContourFixture;

std::vector<Vec2> square(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

bool same_patch(const TextPatch& a, const TextPatch& b) {
  return a.vertices == b.vertices && a.faces == b.faces && a.replaced_faces == b.replaced_faces &&
         a.face_glyph == b.face_glyph && a.face_kind == b.face_kind;
}

void expect_same_report(const BuildReport& a, const BuildReport& b) {
  EXPECT_EQ(a.glyph_groups, b.glyph_groups);
  EXPECT_EQ(a.valid_solid, b.valid_solid);
  EXPECT_EQ(a.self_intersections, b.self_intersections);
  EXPECT_EQ(a.volume_change, b.volume_change);
  EXPECT_EQ(a.text_faces, b.text_faces);
  EXPECT_EQ(a.offset_field, b.offset_field);
  EXPECT_EQ(a.warnings, b.warnings);
  EXPECT_EQ(a.seamless, b.seamless);
  EXPECT_EQ(a.manifold, b.manifold);
}

// Fixture contours as a MappedText, one glyph per contour's `glyph`.
MappedText as_text(const ContourFixture& fx, int glyphs) {
  MappedText text;
  text.glyphs.resize(glyphs);
  for (int g = 0; g < glyphs; ++g) text.glyphs[g].text = std::string(1, static_cast<char>('A' + g));
  for (const MappedContour* c : fx.all()) text.glyphs[c->glyph].contours.push_back(*c);
  return text;
}

// What the layout hands on_glyph_placed: the glyphs up to `glyph` as placed, none after.
void place_in_order(const MappedText& text, GroupsAhead& ahead) {
  MappedText partial;
  partial.scale = text.scale;
  partial.glyphs.resize(text.glyphs.size());
  for (size_t k = 0; k < text.glyphs.size(); ++k) {
    partial.glyphs[k] = text.glyphs[k];
    ahead.placed(partial, static_cast<int>(k));
  }
}

// Three squares apart on a plate of unit cells (top at z = 1), and a fourth, placed last,
// in the cells of the first: the first is started when the second is placed, then joined by
// the fourth, so only the second and third can be taken.
struct Plate {
  Mesh mesh = make_box({{10, 10, 2}, 10});
  ContourFixture fx{mesh};
  Plate() {
    fx.polygon(at_height(square(-3.3, -1.3, -1.8, 1.3), 1.0), +1, 0);
    fx.polygon(at_height(square(-0.6, -1.2, 1.2, 1.2), 1.0), +1, 1);
    fx.polygon(at_height(square(2.2, -0.8, 3.3, 0.9), 1.0), +1, 2);
    fx.polygon(at_height(square(-1.65, -0.4, -1.55, 0.4), 1.0), +1, 3);
  }
};

TEST(BuildGroupsAhead, AGroupALaterGlyphJoinsIsNotTaken) {
  Plate t;
  ASSERT_EQ(group_glyph_contours(t.fx.geom, t.fx.all()),
            (std::vector<std::vector<int>>{{0, 3}, {1}, {2}}));
  const MappedText text = as_text(t.fx, 4);
  BuildOptions opt;
  opt.offset = 0.3;
  opt.query = &t.fx.query;
  BuildReport plain_report;
  const TextPatch plain = build_text(t.mesh, t.fx.geom, text, opt, &plain_report);
  for (int threads : {0, 1}) {
    std::optional<tbb::global_control> one;
    if (threads == 1) one.emplace(tbb::global_control::max_allowed_parallelism, 1);
    GroupsAhead ahead(t.mesh, t.fx.geom, opt, false);
    place_in_order(text, ahead);
    EXPECT_EQ(ahead.started(), 3);  // {0} (stopped when glyph 3 joined it), {1}, {2}
    BuildReport report;
    const TextPatch patch = build_text(t.mesh, t.fx.geom, text, opt, &report, nullptr, &ahead);
    EXPECT_EQ(ahead.taken(), 2) << threads;
    EXPECT_TRUE(same_patch(patch, plain));
    expect_same_report(report, plain_report);
    EXPECT_EQ(report.glyph_groups, 3);
    EXPECT_TRUE(report.valid_solid);
  }
}

// Builds made with a text part are taken with their text parts.
TEST(BuildGroupsAhead, TextPartsComeWithTheGroups) {
  Plate t;
  const MappedText text = as_text(t.fx, 4);
  BuildOptions opt;
  opt.offset = -0.5;
  opt.query = &t.fx.query;
  TextPatch plain_part, part;
  const TextPatch plain = build_text(t.mesh, t.fx.geom, text, opt, nullptr, &plain_part);
  GroupsAhead ahead(t.mesh, t.fx.geom, opt, true);
  place_in_order(text, ahead);
  const TextPatch patch = build_text(t.mesh, t.fx.geom, text, opt, nullptr, &part, &ahead);
  EXPECT_EQ(ahead.taken(), 2);
  EXPECT_TRUE(same_patch(patch, plain));
  EXPECT_TRUE(same_patch(part, plain_part));
  EXPECT_FALSE(part.faces.empty());
}

// Groups that are not apart (glyph 0 encloses glyph 1's faces): the text is built together,
// as without the builds made ahead, though one of them was taken.
TEST(BuildGroupsAhead, WhereTheGroupsAreNotApartTheTextIsBuiltTogether) {
  Mesh box = make_box({{10, 10, 2}, 10});
  ContourFixture fx(box);
  fx.polygon(at_height(square(-3.5, -3.5, 3.5, 3.5), 1.0), +1, 0);
  fx.polygon(at_height(square(-1.5, -1.5, 1.5, 1.5), 1.0), +1, 1);  // inside glyph 0's area
  fx.polygon(at_height(square(3.6, -0.5, 4.2, 0.5), 1.0), +1, 2);   // in glyph 0's cells
  const MappedText text = as_text(fx, 3);
  BuildOptions opt;
  opt.offset = 0.2;
  BuildReport plain_report, report;
  const TextPatch plain = build_text(box, fx.geom, text, opt, &plain_report);
  GroupsAhead ahead(box, fx.geom, opt, false);
  place_in_order(text, ahead);
  const TextPatch patch = build_text(box, fx.geom, text, opt, &report, nullptr, &ahead);
  EXPECT_EQ(ahead.taken(), 1);  // {1}; {0} was stopped when glyph 2 joined it
  EXPECT_TRUE(same_patch(patch, plain));
  expect_same_report(report, plain_report);
  EXPECT_EQ(report.glyph_groups, 1);
}

// The layout's own callback on a plane: a word of letters apart gets the same patch with the
// groups built as it is laid out, and some are.
TEST(BuildGroupsAhead, FromTheLayoutTheSamePatch) {
  const Mesh mesh = make_plane({.size_x = 24, .size_y = 6, .res_x = 120, .res_y = 30, .jitter = 0.3, .seed = 3});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const PlacementCurve curve = make_placement_curve(g, test::surface_points(g, {{-11, -1, 0}, {11, -1, 0}}));
  LayoutOptions lo;
  lo.size = 2.5;
  lo.spacing = 0.15;
  BuildOptions opt;
  opt.offset = 0.2;
  GroupsAhead ahead(mesh, g, opt, false);
  lo.on_glyph_placed = [&ahead](const MappedText& text, int glyph) { ahead.placed(text, glyph); };
  const MappedText text = layout_text(g, curve, test::shape("GeoText"), lo);
  BuildReport plain_report, report;
  const TextPatch plain = build_text(mesh, g, text, opt, &plain_report);
  const TextPatch patch = build_text(mesh, g, text, opt, &report, nullptr, &ahead);
  EXPECT_GE(plain_report.glyph_groups, 5);
  EXPECT_GE(ahead.taken(), plain_report.glyph_groups - 1);  // all but the last
  EXPECT_TRUE(same_patch(patch, plain));
  expect_same_report(report, plain_report);
  EXPECT_TRUE(report.valid_solid) << report.invalid_reason;
}

}  // namespace
}  // namespace geotext
