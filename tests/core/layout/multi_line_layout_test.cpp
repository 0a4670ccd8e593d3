// Multi-line text: every further line on the curve's parallel one line height lower,
// aligned along its own baseline. On a plane the answers are exact: a straight curve's
// parallels are straight, a circle's are concentric circles whose length is known.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/base/errors.h"
#include "core/layout/layout_text.h"
#include "core/mesh/make_shapes.h"
#include "tests/core/layout/layout_test_util.h"

namespace geotext {
namespace {

using test::surface_points;

Vec2 xy(Vec3 p) { return Vec2(p.x, p.y); }

// The world points of a glyph's mapped control points, projected to the plane.
std::vector<Vec2> points_of(const MeshGeometry& g, const MappedGlyph& mg) {
  std::vector<Vec2> out;
  for (const SurfacePoint& p : mg.control_points) out.push_back(xy(position(g, p)));
  return out;
}

TEST(MultiLineLayout, TheTextIsShapedLineByLine) {
  const GlyphRun run = test::shape("AB\nCDE\r\n\nF");
  ASSERT_EQ(run.lines.size(), 4u);
  EXPECT_EQ(run.lines[0].glyph_count, 2);
  EXPECT_EQ(run.lines[1].first_glyph, 2);
  EXPECT_EQ(run.lines[1].glyph_count, 3);
  EXPECT_EQ(run.lines[2].glyph_count, 0);  // an empty line still takes its place
  EXPECT_EQ(run.lines[3].first_glyph, 5);
  EXPECT_EQ(run.glyphs[5].text, "F");
  EXPECT_EQ(run.glyphs[5].line, 3);
  EXPECT_EQ(run.glyphs[5].cluster, 9u);  // byte offset in the whole text
  EXPECT_EQ(run.glyphs[2].pen.x, 0.0);    // each line's pens start at 0
  EXPECT_DOUBLE_EQ(run.width, std::max(run.lines[0].width, run.lines[1].width));
  const GlyphRun single = test::shape("CDE");
  EXPECT_DOUBLE_EQ(run.lines[1].width, single.width);
  ASSERT_EQ(single.lines.size(), 1u);
  EXPECT_GT(run.line_height, run.ascender - run.descender - 1e-9);
}

// A straight curve on a plane: line 2 is line 1's layout of the same text moved one line
// height (times the spacing) against N, for both mappings.
TEST(MultiLineLayout, PlaneLinesAreTheSingleLineLayoutMovedDown) {
  const Mesh mesh = make_plane({.size_x = 20, .size_y = 12, .res_x = 50, .res_y = 30, .jitter = 0.3, .seed = 3});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const PlacementCurve curve = make_placement_curve(g, surface_points(g, {{-8, 2, 0}, {8, 2, 0}}));
  const GlyphRun two = test::shape("Geo\nText"), second = test::shape("Text");
  for (Mapping m : {Mapping::Static, Mapping::Dynamic}) {
    for (double spacing : {1.0, 1.4}) {
      LayoutOptions opt;
      opt.size = 1.5;
      opt.start = 0.5;
      opt.mapping = m;
      opt.line_spacing = spacing;
      LayoutTimings tm;
      const MappedText mt = layout_text(g, curve, two, opt, &tm);
      const MappedText ref = layout_text(g, curve, second, opt);
      EXPECT_EQ(tm.shifted_glyphs, 0);
      ASSERT_EQ(mt.glyphs.size(), 7u);
      const double drop = two.line_height * spacing * opt.size;
      for (int k = 0; k < 4; ++k) {
        const MappedGlyph& got = mt.glyphs[size_t(3 + k)];
        EXPECT_EQ(got.line, 1);
        const std::vector<Vec2> a = points_of(g, got), b = points_of(g, ref.glyphs[size_t(k)]);
        ASSERT_EQ(a.size(), b.size());
        for (size_t i = 0; i < a.size(); ++i)
          EXPECT_LT(glm::length(a[i] - (b[i] - Vec2(0, drop))), 1e-9) << "glyph " << k << " point " << i;
      }
    }
  }
}

TEST(MultiLineLayout, EachLineIsAlignedOnItsOwn) {
  const Mesh mesh = make_plane({.size_x = 20, .size_y = 12, .res_x = 40, .res_y = 24});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const PlacementCurve curve = make_placement_curve(g, surface_points(g, {{-8, 2, 0}, {8, 2, 0}}));
  const GlyphRun run = test::shape("I\nHHHH");
  for (Align a : {Align::Start, Align::Center, Align::End}) {
    LayoutOptions opt;
    opt.size = 1.0;
    opt.align = a;
    const MappedText mt = layout_text(g, curve, run, opt);
    // Line pens: where each line's first glyph origin lands, and its width.
    const double w0 = run.lines[0].width, w1 = run.lines[1].width;
    const double x0 = mt.glyphs[0].origin_position.x + 8, x1 = mt.glyphs[1].origin_position.x + 8;
    const double expect0 = a == Align::Start ? 0 : a == Align::End ? 16 - w0 : 8 - w0 / 2;
    const double expect1 = a == Align::Start ? 0 : a == Align::End ? 16 - w1 : 8 - w1 / 2;
    EXPECT_NEAR(x0, expect0, 1e-9) << to_string(a);
    EXPECT_NEAR(x1, expect1, 1e-9) << to_string(a);
  }
  // Fit: the widest line spans the curve, the others align inside it.
  LayoutOptions fit;
  fit.fit = true;
  fit.align = Align::End;
  const MappedText mt = layout_text(g, curve, run, fit);
  EXPECT_NEAR(mt.scale, 16.0 / run.lines[1].width, 1e-9);
  EXPECT_NEAR(mt.glyphs[0].origin_position.x + 8, 16 - run.lines[0].width * mt.scale, 1e-9);
}

// A circular arc of radius R, counter-clockwise (N points to the centre): line 2 lies on
// the concentric circle of radius R + d. Glyph origins keep their advances along that
// circle, and with the dynamic mapping so do the letters' widths.
TEST(MultiLineLayout, ArcLinesKeepTheirAdvancesOnTheirOwnCircle) {
  const Mesh mesh = make_plane({.size_x = 24, .size_y = 24, .res_x = 96, .res_y = 96});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const double R = 6.0;
  std::vector<Vec3> arc;
  for (int i = 0; i <= 16; ++i) {
    const double a = std::numbers::pi * (0.1 + 0.8 * i / 16.0);
    arc.emplace_back(R * std::cos(a), R * std::sin(a) - 4.0, 0.0);
  }
  const PlacementCurve curve = make_placement_curve(g, surface_points(g, arc));
  const GlyphRun run = test::shape("HHHH\nHHHH");
  for (Mapping m : {Mapping::Static, Mapping::Dynamic}) {
    LayoutOptions opt;
    opt.size = 0.9;
    opt.align = Align::Center;
    opt.mapping = m;
    LayoutTimings tm;
    const MappedText mt = layout_text(g, curve, run, opt, &tm);
    EXPECT_EQ(tm.shifted_glyphs, 0) << "no collisions between concentric lines";
    const double d = run.line_height * opt.size;  // line 2 is outward: radius R + d
    const Vec2 centre(0.0, -4.0);
    auto angle = [&](Vec3 p) { return std::atan2(p.y - centre.y, p.x - centre.x); };
    const double adv = run.glyphs[0].advance.x * opt.size;
    for (int k = 5; k < 8; ++k) {
      // The origins are on the curve, on the normals through the glyphs' places along
      // line 2's circle: consecutive ones adv / (R + d) apart in angle.
      const double step = angle(mt.glyphs[size_t(k)].origin_position) - angle(mt.glyphs[size_t(k - 1)].origin_position);
      EXPECT_NEAR(step * (R + d), adv, 1e-2 * adv) << to_string(m) << " glyph " << k;
    }
    // Both lines are centred on the same normal: the arc's middle at angle pi/2.
    const double mid0 = 0.5 * (angle(mt.glyphs[0].origin_position) + angle(mt.glyphs[3].origin_position));
    const double mid1 = 0.5 * (angle(mt.glyphs[4].origin_position) + angle(mt.glyphs[7].origin_position));
    EXPECT_NEAR(mid1, mid0, 0.01);
    // Line 2's ink lies outward of the curve by d minus its height: an H spans radii
    // R + d - cap height .. R + d (a static glyph is rigid, so its corners lie a little
    // farther out).
    const double cap = run.glyphs[5].outline.max.y * opt.size, bow = m == Mapping::Static ? 0.05 : 2e-3;
    for (int k = 4; k < 8; ++k)
      for (const Vec2& p : points_of(g, mt.glyphs[size_t(k)])) {
        const double r = glm::length(p - centre);
        EXPECT_GT(r, R + d - cap - 2e-3) << to_string(m);
        EXPECT_LT(r, R + d + bow) << to_string(m);
      }
    if (m == Mapping::Dynamic) {
      // An H's baseline corners: its width along its own baseline circle is the font's.
      const MappedGlyph& h = mt.glyphs[5];
      const std::vector<Vec2> em = test::em_control_points(run.glyphs[5]), pts = points_of(g, h);
      ASSERT_EQ(em.size(), pts.size());
      double lo = 1e9, hi = -1e9;
      for (size_t i = 0; i < em.size(); ++i) {
        if (em[i].y != 0.0) continue;
        lo = std::min(lo, angle(Vec3(pts[i], 0)));
        hi = std::max(hi, angle(Vec3(pts[i], 0)));
      }
      const GlyphOutline& o = run.glyphs[5].outline;
      EXPECT_NEAR((hi - lo) * (R + d), (o.max.x - o.min.x) * opt.size, 1e-2 * (o.max.x - o.min.x) * opt.size);
    }
  }
}

// A closed circle, counter-clockwise: line 2 runs round the concentric circle of radius
// R + d, 2 pi (R + d) long, and its glyphs keep their advances along it.
TEST(MultiLineLayout, ClosedCircleLinesGoRoundTheirOwnCircle) {
  const Mesh mesh = make_plane({.size_x = 20, .size_y = 20, .res_x = 80, .res_y = 80});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const double R = 5.0;
  std::vector<Vec3> ring;
  for (int i = 0; i < 24; ++i) {
    const double a = 2 * std::numbers::pi * i / 24.0;
    ring.emplace_back(R * std::cos(a), R * std::sin(a), 0.0);
  }
  CurveOptions co;
  co.closed = true;
  const PlacementCurve curve = make_placement_curve(g, surface_points(g, ring), co);
  const GlyphRun run = test::shape("HHHH\nHHHH");
  LayoutOptions opt;
  opt.size = 0.8;
  opt.mapping = Mapping::Dynamic;
  const MappedText mt = layout_text(g, curve, run, opt);
  const double d = run.line_height * opt.size, adv = run.glyphs[0].advance.x * opt.size;
  auto angle = [](Vec3 p) { return std::atan2(p.y, p.x); };
  // Line 2's origins, three advances apart along its circle (the curve through 24 points is
  // a circle to within a fraction of a percent, so the angle is taken over the whole line).
  double turn = angle(mt.glyphs[7].origin_position) - angle(mt.glyphs[4].origin_position);
  if (turn < 0) turn += 2 * std::numbers::pi;
  EXPECT_NEAR(turn * (R + d), 3 * adv, 1e-2 * adv);
  // A second line longer than the curve itself fits its longer circle; longer still, it
  // does not: "line 2 of the text needs".
  LayoutOptions big = opt;
  big.size = 2.0;
  const double circle = 2 * std::numbers::pi * (R + run.line_height * big.size);
  const double h_adv = run.glyphs[0].advance.x * big.size;
  auto line_of = [](int n) { return "H\n" + std::string(size_t(n), 'H'); };
  const int fits = int(0.94 * circle / h_adv), too_many = int(1.06 * circle / h_adv) + 1;
  ASSERT_GT(fits * h_adv, 2 * std::numbers::pi * R) << "the fixture must need the outer circle";
  EXPECT_NO_THROW(layout_text(g, curve, test::shape(line_of(fits)), big));
  try {
    layout_text(g, curve, test::shape(line_of(too_many)), big);
    ADD_FAILURE() << "a line longer than its circle was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2 of the text needs"), std::string::npos) << e.what();
  }
}

TEST(MultiLineLayout, TightLinesCollideAcrossLines) {
  const Mesh mesh = make_plane({.size_x = 20, .size_y = 12, .res_x = 40, .res_y = 24});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const PlacementCurve curve = make_placement_curve(g, surface_points(g, {{-8, 2, 0}, {8, 2, 0}}));
  const GlyphRun run = test::shape("gg\nHH");
  LayoutOptions opt;
  opt.size = 1.0;
  opt.line_spacing = 0.4;  // line 2's caps reach up into line 1's descenders
  LayoutTimings tm;
  const MappedText mt = layout_text(g, curve, run, opt, &tm);
  EXPECT_GE(tm.collisions, 1);
  EXPECT_GT(mt.glyphs[2].shift, 0.0);
  opt.line_spacing = 1.0;
  LayoutTimings apart;
  layout_text(g, curve, run, opt, &apart);
  EXPECT_EQ(apart.collisions, 0);
}

TEST(MultiLineLayout, ALineLongerThanItsParallelSaysWhichAndHowMuch) {
  const Mesh mesh = make_plane({.size_x = 20, .size_y = 12, .res_x = 40, .res_y = 24});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const PlacementCurve curve = make_placement_curve(g, surface_points(g, {{-4, 2, 0}, {4, 2, 0}}));
  LayoutOptions opt;
  opt.size = 1.0;
  try {
    layout_text(g, curve, test::shape("Hi\nA much longer line"), opt);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2 of the text needs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is missing"), std::string::npos) << e.what();
  }
  opt.line_spacing = 0.0;
  EXPECT_THROW(layout_text(g, curve, test::shape("A\nB"), opt), InputError);
}

}  // namespace
}  // namespace geotext
