// Glyph groups built apart: which contours are grouped, the same patch whatever the thread
// count, the same solid as the whole text built together on a plate (where every offset
// direction is the plate's normal), and the whole text built together wherever the groups are
// not independent (a glyph inside another's area, a group that is not a valid solid).
#include "core/patch/build_text.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <functional>

#include "core/mesh/make_shapes.h"
#include "core/patch/apply_patch.h"
#include "core/patch/check_patch.h"
#include "core/patch/glyph_groups.h"
#include "tests/core/cut/contour_fixture.h"

namespace geotext {
namespace {

using test::at_height;
using test::ContourFixture;
using test::polygon_area;

std::vector<Vec2> square(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}
std::vector<Vec2> square_hole(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}};
}

// A 10 x 10 x 2 plate of unit cells (top at z = 1) with three glyphs along x: a square with
// a square hole (glyph 0), and two plain squares (glyphs 1, 2), each in cells of its own and
// far enough from the plate's sides (1.7) that the smoothed offset directions, diffused over
// about 4 |d|, stay vertical.
struct ThreeGlyphs {
  Mesh mesh = make_box({{10, 10, 2}, 10});
  ContourFixture fx{mesh};
  double area = 0;
  ThreeGlyphs() {
    fx.polygon(at_height(square(-3.3, -1.3, -1.8, 1.3), 1.0), +1, 0);
    fx.polygon(at_height(square_hole(-2.8, -0.6, -2.3, 0.6), 1.0), -1, 0);
    fx.polygon(at_height(square(-0.6, -1.2, 1.2, 1.2), 1.0), +1, 1);
    fx.polygon(at_height(square(2.2, -0.8, 3.3, 0.9), 1.0), +1, 2);
    area = 1.5 * 2.6 - 0.5 * 1.2 + 1.8 * 2.4 + 1.1 * 1.7;
  }
};

bool same_patch(const TextPatch& a, const TextPatch& b) {
  return a.vertices == b.vertices && a.faces == b.faces && a.replaced_faces == b.replaced_faces &&
         a.face_glyph == b.face_glyph && a.face_kind == b.face_kind;
}

TEST(GlyphGroups, GlyphsStayWholeAndJoinWhereTheirOutlinesShareAFace) {
  ThreeGlyphs t;
  EXPECT_EQ(group_glyph_contours(t.fx.geom, t.fx.all()),
            (std::vector<std::vector<int>>{{0, 1}, {2}, {3}}));
  // A fourth glyph beside glyph 1's right side (x = 1.2), in the same cells (x in [1, 2]):
  // whichever way a cell's diagonal runs, both outlines cross its triangle at the side.
  t.fx.polygon(at_height(square(1.35, -0.4, 1.45, 0.4), 1.0), +1, 3);
  EXPECT_EQ(group_glyph_contours(t.fx.geom, t.fx.all()),
            (std::vector<std::vector<int>>{{0, 1}, {2, 4}, {3}}));
  // Contours without a glyph are one group.
  Mesh box = make_box({{10, 10, 2}, 10});
  ContourFixture fx(box);
  fx.polygon(at_height(square(-4.4, -1.3, -2.6, 1.3), 1.0), +1, -1);
  fx.polygon(at_height(square(1.4, -0.8, 3.3, 0.9), 1.0), +1, -1);
  EXPECT_EQ(group_glyph_contours(fx.geom, fx.all()).size(), 1u);
}

TEST(BuildTextGroups, OnAPlateTheGroupsGiveTheSolidOfTheWholeText) {
  ThreeGlyphs t;
  for (double d : {0.3, -0.4}) {
    BuildOptions opt;
    opt.offset = d;
    opt.query = &t.fx.query;
    BuildReport grouped, whole;
    TextPatch g = build_text(t.mesh, t.fx.geom, t.fx.all(), opt, &grouped);
    TextPatch w = build_text_together(t.mesh, t.fx.geom, t.fx.all(), opt, &whole);
    EXPECT_EQ(grouped.glyph_groups, 3);  // built apart, not sent back to the whole text
    EXPECT_EQ(whole.glyph_groups, 1);
    EXPECT_TRUE(grouped.valid_solid) << grouped.invalid_reason;
    EXPECT_TRUE(whole.valid_solid);
    EXPECT_EQ(grouped.self_intersections, 0);
    EXPECT_NEAR(grouped.volume_change, t.area * d, 1e-6 * t.area * std::abs(d));
    EXPECT_NEAR(grouped.text_area, whole.text_area, 1e-12 * t.area);
    EXPECT_EQ(grouped.contours, whole.contours);
    EXPECT_EQ(grouped.faces_cut, whole.faces_cut);
    EXPECT_EQ(grouped.text_faces, whole.text_faces);
    EXPECT_EQ(grouped.v_pair, whole.v_pair);
    EXPECT_EQ(grouped.offset_field, whole.offset_field);
    EXPECT_EQ(g.replaced_faces, w.replaced_faces);
    EXPECT_EQ(g.faces.size(), w.faces.size());
    EXPECT_EQ(grouped.output_faces, whole.output_faces);
    EXPECT_TRUE(grouped.seamless && grouped.manifold);
    // Rechecked only where the groups touch (they do: glyphs 1 and 2 share the cell column
    // at x = 2), the merged patch reads as it does checked whole.
    const PatchTopology full = check_patch_topology(t.mesh, g);
    EXPECT_TRUE(full.seamless && full.manifold);
    EXPECT_TRUE(find_self_intersections(apply_patch(t.mesh, g)).empty());
  }
}

TEST(BuildTextGroups, TheSamePatchOnOneThreadAsOnAll) {
  ThreeGlyphs t;
  BuildOptions opt;
  opt.offset = 0.25;
  opt.query = &t.fx.query;
  TextPatch solid_all, part_all, solid_one, part_one;
  BuildReport rep;
  solid_all = build_text(t.mesh, t.fx.geom, t.fx.all(), opt, &rep, nullptr, &part_all);
  EXPECT_EQ(rep.glyph_groups, 3);
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    solid_one = build_text(t.mesh, t.fx.geom, t.fx.all(), opt, nullptr, nullptr, &part_one);
  }
  EXPECT_TRUE(same_patch(solid_all, solid_one));
  EXPECT_TRUE(same_patch(part_all, part_one));
  EXPECT_FALSE(part_all.faces.empty());
  // The groups one after the other, in the order of their glyphs.
  std::vector<int> glyphs;
  for (int g : solid_all.face_glyph)
    if (g >= 0 && (glyphs.empty() || glyphs.back() != g)) glyphs.push_back(g);
  EXPECT_EQ(glyphs, (std::vector<int>{0, 1, 2}));
}

// A glyph inside another's area: their outlines share no face, but the outer one replaces
// the faces the inner one cuts, so the two cannot be built apart.
TEST(BuildTextGroups, AGlyphInsideAnothersAreaIsBuiltTogether) {
  Mesh box = make_box({{10, 10, 2}, 10});
  ContourFixture fx(box);
  fx.polygon(at_height(square(-3.5, -3.5, 3.5, 3.5), 1.0), +1, 0);
  fx.polygon(at_height(square(-1.5, -1.5, 1.5, 1.5), 1.0), +1, 1);
  ASSERT_EQ(group_glyph_contours(fx.geom, fx.all()).size(), 2u);
  BuildOptions opt;
  opt.offset = 0.2;
  BuildReport grouped, whole;
  TextPatch g = build_text(box, fx.geom, fx.all(), opt, &grouped);
  TextPatch w = build_text_together(box, fx.geom, fx.all(), opt, &whole);
  EXPECT_TRUE(same_patch(g, w));
  EXPECT_EQ(grouped.glyph_groups, 1);
  EXPECT_NEAR(grouped.volume_change, 49 * 0.2, 1e-9);  // the union: the outer square
  EXPECT_TRUE(grouped.valid_solid);
}

// An engraving through the plate under one glyph: the whole text's collisions, message and
// largest valid offset, as if built together.
TEST(BuildTextGroups, AnInvalidGroupReportsAsTheWholeText) {
  ThreeGlyphs t;
  BuildOptions opt;
  opt.offset = -2.5;  // the plate is 2 thick
  opt.query = &t.fx.query;
  BuildReport grouped, whole;
  TextPatch g = build_text(t.mesh, t.fx.geom, t.fx.all(), opt, &grouped);
  TextPatch w = build_text_together(t.mesh, t.fx.geom, t.fx.all(), opt, &whole);
  EXPECT_FALSE(grouped.valid_solid);
  EXPECT_EQ(grouped.glyph_groups, 1);
  ASSERT_TRUE(grouped.max_valid_offset.has_value());
  EXPECT_EQ(grouped.max_valid_offset, whole.max_valid_offset);
  EXPECT_EQ(grouped.invalid_reason, whole.invalid_reason);
  EXPECT_EQ(grouped.collisions.size(), whole.collisions.size());
  EXPECT_EQ(grouped.warnings, whole.warnings);
  EXPECT_TRUE(same_patch(g, w));
}

// The caller's work around the checks between the groups: counts its calls, keeps the patch
// it is given and runs the checks.
struct AroundGroupChecks {
  int calls = 0;
  TextPatch given;
  void install(BuildOptions& opt) {
    opt.around_group_checks = [this](const TextPatch& p, const std::function<void()>& checks) {
      ++calls;
      given = p;
      checks();
    };
  }
};

// The caller's work around the checks between the groups (BuildOptions::around_group_checks)
// is given the merged patch, the one returned when the groups stand, and the checks it runs
// decide that: the report is the one without it.
TEST(BuildTextGroups, TheWorkAroundTheGroupChecksIsGivenThePatchReturned) {
  ThreeGlyphs t;
  BuildOptions opt;
  opt.offset = 0.3;
  opt.query = &t.fx.query;
  BuildReport plain;
  const TextPatch expected = build_text(t.mesh, t.fx.geom, t.fx.all(), opt, &plain);
  AroundGroupChecks around_checks;
  around_checks.install(opt);
  BuildReport around;
  const TextPatch g = build_text(t.mesh, t.fx.geom, t.fx.all(), opt, &around);
  EXPECT_EQ(around_checks.calls, 1);
  EXPECT_TRUE(same_patch(around_checks.given, g));
  EXPECT_TRUE(same_patch(g, expected));
  EXPECT_EQ(around.glyph_groups, 3);
  EXPECT_TRUE(around.valid_solid);
  EXPECT_EQ(around.volume_change, plain.volume_change);
  EXPECT_EQ(around.seamless, plain.seamless);
}

// Two glyphs engraved across a box's edge, one on the top and one on the side: each is a valid
// solid alone, but their engravings meet inside the box. The merged patch the caller's work is
// given is then not the one returned: the text is built together, and found invalid.
TEST(BuildTextGroups, GroupsWhoseSolidsMeetGiveTheirMergedPatchButReturnTheWholeText) {
  Mesh box = make_box({{10, 10, 2}, 10});
  ContourFixture fx(box);
  fx.polygon(at_height(square(3.7, -1.0, 4.8, 1.0), 1.0), +1, 0);  // top, z = 1, 0.2 from x = 5
  fx.polygon({{5, -1.0, -0.7}, {5, 1.0, -0.7}, {5, 1.0, 0.8}, {5, -1.0, 0.8}}, +1, 1);  // side x = 5
  ASSERT_EQ(group_glyph_contours(fx.geom, fx.all()).size(), 2u);
  BuildOptions opt;
  opt.offset = -1.0;
  opt.query = &fx.query;
  opt.find_max_valid_offset = false;
  for (const MappedContour* c : fx.all()) {  // each glyph alone is valid
    BuildReport alone;
    build_text(box, fx.geom, {c}, opt, &alone);
    EXPECT_TRUE(alone.valid_solid) << alone.invalid_reason;
  }
  AroundGroupChecks around_checks;
  around_checks.install(opt);
  BuildReport report;
  const TextPatch g = build_text(box, fx.geom, fx.all(), opt, &report);
  EXPECT_EQ(around_checks.calls, 1);
  EXPECT_EQ(report.glyph_groups, 1);
  EXPECT_FALSE(report.valid_solid);
  EXPECT_FALSE(around_checks.given.faces.empty());
  EXPECT_FALSE(same_patch(around_checks.given, g));
}

}  // namespace
}  // namespace geotext
