// layout_text on analytic surfaces: the plane and the prism cylinder reproduce the 2D font
// layout exactly; the sphere converges; self-intersection and collision avoidance; the
// bundled bunny gives closed, connected contours.
#include "core/layout/layout_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>

#include "core/base/errors.h"
#include "core/mesh/load_mesh.h"
#include "core/mesh/make_shapes.h"
#include "tests/core/layout/layout_test_util.h"
#include "tests/support/exact_sphere.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

using test::surface_points;

// Checks every mapped control point and outline of `mt` against the flat layout, given a
// map from the surface to the unrolled plane and the unrolled curve start / direction.
void expect_flat_layout(const MeshGeometry& g, const MappedText& mt, const GlyphRun& run, const LayoutOptions& opt,
                        const std::function<Vec2(Vec3)>& unroll, Vec2 origin, Vec2 T, double tol,
                        const std::function<Vec2(Vec2)>& wrap) {
  const Vec2 N(-T.y, T.x);
  ASSERT_EQ(mt.glyphs.size(), run.glyphs.size());
  for (size_t k = 0; k < run.glyphs.size(); ++k) {
    const ShapedGlyph& sg = run.glyphs[k];
    const MappedGlyph& mg = mt.glyphs[k];
    EXPECT_EQ(mg.shift, 0.0) << "glyph " << k;
    const double s_k = mt.start_s + (sg.pen.x + k * opt.spacing) * mt.scale;
    EXPECT_NEAR(mg.start_s, s_k, tol);
    auto flat = [&](Vec2 em) { return origin + T * (s_k + em.x * mt.scale) + N * (em.y * mt.scale); };
    const std::vector<Vec2> em = test::em_control_points(sg);
    ASSERT_EQ(mg.control_points.size(), em.size());
    for (size_t i = 0; i < em.size(); ++i) {
      const Vec2 d = wrap(unroll(position(g, mg.control_points[i])) - flat(em[i]));
      EXPECT_LT(glm::length(d), tol) << "glyph " << k << " control point " << i;
    }
    ASSERT_EQ(mg.contours.size(), sg.outline.contours.size());
    for (size_t c = 0; c < mg.contours.size(); ++c) {
      const MappedContour& mc = mg.contours[c];
      EXPECT_EQ(mc.winding, sg.outline.contours[c].winding);
      EXPECT_TRUE(mc.path.closed);
      test::expect_connected(g, mc.path);
      std::vector<Vec2> ref;
      for (Vec2 p : test::em_contour_polyline(sg.outline.contours[c], opt.samples, Vec2(0, sg.pen.y)))
        ref.push_back(flat(p));
      std::vector<Vec2> got;
      const Vec2 anchor = ref.front();
      for (const auto& p : mc.path.points) got.push_back(anchor + wrap(unroll(position(g, p)) - anchor));
      EXPECT_LT(test::polyline_mismatch(got, ref), tol) << "glyph " << k << " contour " << c;
    }
  }
}

TEST(LayoutText, PlaneStraightLineEqualsFlatLayout) {
  const Mesh mesh = make_plane({.size_x = 20, .size_y = 6, .res_x = 50, .res_y = 15, .jitter = 0.3, .seed = 11});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const PlacementCurve curve = make_placement_curve(g, surface_points(g, {{-8, -1, 0}, {8, -1, 0}}));
  const GlyphRun run = test::shape("GeoText");
  for (Mapping m : {Mapping::Static, Mapping::Dynamic}) {
    LayoutOptions opt;
    opt.size = 1.7;
    opt.start = 0.6;
    opt.spacing = 0.05;
    opt.mapping = m;
    LayoutTimings tm;
    const MappedText mt = layout_text(g, curve, run, opt, &tm);
    EXPECT_EQ(tm.shifted_glyphs, 0);
    EXPECT_NEAR(mt.start_s, 0.6, 1e-12);
    expect_flat_layout(g, mt, run, opt, [](Vec3 p) { return Vec2(p.x, p.y); }, Vec2(-8, -1), Vec2(1, 0), 1e-9 * 16,
                       [](Vec2 d) { return d; });
  }
}

TEST(LayoutText, PrismCylinderUnrolledEqualsFlatLayout) {
  const int n = 48;
  const double R = 3.0;
  const Mesh mesh = make_cylinder({.radius = R, .height = 4, .segments = n, .rings = 16, .capped = true});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const double side = 2 * R * std::sin(std::numbers::pi / n), perimeter = n * side;
  auto corner = [&](int k) {
    const double t = 2 * std::numbers::pi * k / n;
    return Vec2(R * std::cos(t), R * std::sin(t));
  };
  // Unrolled coordinate u along the n-gon from corner 0, counter-clockwise; z up.
  auto unroll = [&](Vec3 p) {
    double a = std::atan2(p.y, p.x);
    if (a < 0) a += 2 * std::numbers::pi;
    const int k = std::min(n - 1, static_cast<int>(a / (2 * std::numbers::pi / n)));
    return Vec2(k * side + glm::length(Vec2(p.x, p.y) - corner(k)), p.z);
  };
  auto wrap = [&](Vec2 d) { return Vec2(d.x - perimeter * std::round(d.x / perimeter), d.y); };
  std::vector<Vec3> pts;
  for (int k : {0, 12, 24, 36}) {
    const Vec2 q = corner(k) * 0.75 + corner(k + 1) * 0.25;
    pts.emplace_back(q.x, q.y, 1.3);
  }
  CurveOptions co;
  co.closed = true;
  const PlacementCurve curve = make_placement_curve(g, surface_points(g, pts), co);
  ASSERT_NEAR(curve.length, perimeter, 1e-9 * perimeter);
  const GlyphRun run = test::shape("GeoText");
  for (Mapping m : {Mapping::Static, Mapping::Dynamic}) {
    LayoutOptions opt;
    opt.size = 1.2;
    opt.start = 2.0;
    opt.mapping = m;
    const MappedText mt = layout_text(g, curve, run, opt);
    expect_flat_layout(g, mt, run, opt, unroll, Vec2(0.25 * side, 1.3), Vec2(1, 0), 1e-9 * perimeter, wrap);
  }
}

// Static mapping on the sphere: every control point is the exponential map, on the exact
// sphere, of (x, y)·size in the glyph's frame at its origin; the mesh answer converges to
// it as the icosphere is refined, and so does the length of the outlines.
TEST(LayoutText, SphereOutlinesConvergeToTheExactExponentialMap) {
  const double R = 5;
  const GlyphRun run = test::shape("GeoText");
  std::vector<double> lengths, errors;
  for (int level : {3, 4, 5}) {
    const Mesh mesh = make_icosphere({.radius = R, .subdivisions = level});
    const MeshGeometry g = make_mesh_geometry(mesh);
    std::vector<Vec3> pts;
    for (double a : {-0.6, 0.0, 0.6}) pts.push_back(Vec3(std::cos(a), std::sin(a), 0.15) * (R / std::hypot(1.0, 0.15)));
    const PlacementCurve curve = make_placement_curve(g, surface_points(g, pts));
    LayoutOptions opt;
    opt.size = 1.0;
    opt.align = Align::Center;
    const MappedText mt = layout_text(g, curve, run, opt);
    double total = 0, worst = 0;
    for (size_t k = 0; k < mt.glyphs.size(); ++k) {
      const MappedGlyph& mg = mt.glyphs[k];
      const Vec3 up = glm::normalize(mg.origin_position), o = up * R;
      const Vec3 T = glm::normalize(mg.T - glm::dot(mg.T, up) * up), N = glm::cross(up, T);
      const std::vector<Vec2> em = test::em_control_points(run.glyphs[k]);
      ASSERT_EQ(mg.control_points.size(), em.size());
      for (size_t i = 0; i < em.size(); ++i) {
        const Vec3 exact = test::sphere_exp(R, o, (T * em[i].x + N * em[i].y) * opt.size);
        worst = std::max(worst, glm::length(position(g, mg.control_points[i]) - exact));
      }
      for (const auto& c : mg.contours) {
        test::expect_connected(g, c.path);
        const auto ps = path_positions(g, c.path);
        for (size_t i = 0; i < ps.size(); ++i) total += glm::length(ps[(i + 1) % ps.size()] - ps[i]);
      }
    }
    lengths.push_back(total);
    errors.push_back(worst);
  }
  RecordProperty("errors", std::to_string(errors[0]) + " " + std::to_string(errors[1]) + " " + std::to_string(errors[2]));
  EXPECT_LT(std::abs(lengths[2] - lengths[1]), std::abs(lengths[1] - lengths[0]) + 1e-9);
  EXPECT_LT(std::abs(lengths[2] - lengths[1]), 0.01 * lengths[2]);
  EXPECT_LT(errors[1], errors[0] * 0.6) << errors[0] << " " << errors[1] << " " << errors[2];
  EXPECT_LT(errors[2], errors[1] * 0.6) << errors[0] << " " << errors[1] << " " << errors[2];
  EXPECT_LT(errors[2], 3e-3) << errors[2];  // size 1: measured 1.4e-3 em at level 5
}

// A curve that turns sharply (radius ~0.5) and then runs straight: a tall glyph there folds
// in dynamic mapping, is detected, and moves to where it no longer self-intersects.
TEST(LayoutText, DynamicSelfIntersectionOnTightArcIsResolved) {
  const Mesh mesh = make_plane({.size_x = 14, .size_y = 8, .res_x = 56, .res_y = 32});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const PlacementCurve curve =
      make_placement_curve(g, surface_points(g, {{-0.5, -0.5, 0}, {0, 0, 0}, {-0.5, 0.5, 0}, {-1.5, 0.6, 0}, {-6, 0.6, 0}}));
  const GlyphRun run = test::shape("HI");
  auto xy = [](Vec3 p) { return Vec2(p.x, p.y); };
  LayoutOptions opt;
  opt.mapping = Mapping::Dynamic;
  opt.size = 1.6;
  opt.start = 0.3;
  opt.avoid_collisions = false;
  opt.avoid_self_intersection = false;
  const MappedText before = layout_text(g, curve, run, opt);
  EXPECT_TRUE(test::polygons_self_intersect(test::glyph_polygons(g, before.glyphs[0], xy)))
      << "the fixture must fold without avoidance";
  opt.avoid_self_intersection = true;
  LayoutTimings tm;
  const MappedText after = layout_text(g, curve, run, opt, &tm);
  EXPECT_GE(tm.self_intersections, 1);
  EXPECT_GT(after.glyphs[0].self_intersection_shift, 0.0);
  for (const auto& mg : after.glyphs) {
    EXPECT_FALSE(mg.self_intersecting);
    EXPECT_FALSE(test::polygons_self_intersect(test::glyph_polygons(g, mg, xy))) << mg.text;
    EXPECT_GE(mg.shift, after.glyphs[0].shift - 1e-12);  // later glyphs move with it
  }
}

TEST(LayoutText, ConcaveArcHasNoOverlapsAndStraightLineNoShifts) {
  const Mesh mesh = make_plane({.size_x = 8, .size_y = 8, .res_x = 40, .res_y = 40, .jitter = 0.2, .seed = 5});
  const MeshGeometry g = make_mesh_geometry(mesh);
  std::vector<Vec3> arc;
  for (double a = -std::numbers::pi / 2; a <= std::numbers::pi / 2 + 1e-9; a += std::numbers::pi / 4)
    arc.emplace_back(2.2 * std::cos(a), 2.2 * std::sin(a), 0.0);  // counter-clockwise: N points inward
  const PlacementCurve tight = make_placement_curve(g, surface_points(g, arc));
  const PlacementCurve line = make_placement_curve(g, surface_points(g, {{-3.5, -1, 0}, {3.5, -1, 0}}));
  const GlyphRun run = test::shape("HHNHH");
  auto xy = [](Vec3 p) { return Vec2(p.x, p.y); };
  for (Mapping m : {Mapping::Static, Mapping::Dynamic}) {
    LayoutOptions opt;
    opt.mapping = m;
    opt.size = 1.0;
    opt.start = 0.2;
    opt.avoid_collisions = false;
    const MappedText loose = layout_text(g, tight, run, opt);
    bool any = false;
    for (size_t k = 1; k < loose.glyphs.size(); ++k)
      any = any || test::glyphs_overlap(test::glyph_polygons(g, loose.glyphs[k - 1], xy),
                                        test::glyph_polygons(g, loose.glyphs[k], xy));
    if (m == Mapping::Static) {
      EXPECT_TRUE(any) << "the fixture must overlap without avoidance";
    }
    opt.avoid_collisions = true;
    const MappedText mt = layout_text(g, tight, run, opt);
    for (size_t j = 0; j < mt.glyphs.size(); ++j) {
      EXPECT_FALSE(mt.glyphs[j].colliding);
      for (size_t k = j + 1; k < mt.glyphs.size(); ++k)
        EXPECT_FALSE(test::glyphs_overlap(test::glyph_polygons(g, mt.glyphs[j], xy),
                                          test::glyph_polygons(g, mt.glyphs[k], xy)))
            << "glyphs " << j << " and " << k << " overlap, " << to_string(m);
    }
    if (m == Mapping::Static) {
      EXPECT_GT(mt.glyphs.back().shift, 0.0);
    }
    LayoutTimings tm;
    const MappedText straight = layout_text(g, line, run, opt, &tm);
    for (const auto& mg : straight.glyphs) EXPECT_EQ(mg.shift, 0.0) << mg.text;
    EXPECT_EQ(tm.collisions, 0);
  }
}

// "GeoText" fitted to a curve across the front of a scanned model, static and dynamic:
// every contour closed, every consecutive pair of points sharing a face.
void expect_closed_connected_layout(const std::filesystem::path& path) {
  SCOPED_TRACE(path.string());
  const Mesh mesh = load_mesh(path).mesh;
  const MeshGeometry g = make_mesh_geometry(mesh);
  const SurfaceQuery query(mesh);
  const Vec3 c = 0.5 * (g.bbox.min + g.bbox.max), e = g.bbox.extent();
  std::vector<SurfacePoint> pts;
  for (double u : {-0.25, 0.0, 0.25}) {  // rays from the +z side, moved until one hits
    std::optional<PickHit> hit;
    for (double v : {0.1, 0.0, 0.2, -0.1, 0.3, -0.2})
      if (!hit) hit = query.pick(Vec3(c.x + u * e.x, c.y + v * e.y, g.bbox.max.z + e.z), Vec3(0, 0, -1));
    ASSERT_TRUE(hit.has_value());
    pts.push_back(hit->point);
  }
  const PlacementCurve curve = make_placement_curve(g, pts);
  const GlyphRun run = test::shape("GeoText");
  for (Mapping m : {Mapping::Static, Mapping::Dynamic}) {
    LayoutOptions opt;
    opt.fit = true;
    opt.mapping = m;
    const MappedText mt = layout_text(g, curve, run, opt);
    ASSERT_EQ(mt.glyphs.size(), run.glyphs.size());
    int contours = 0;
    for (const auto& mg : mt.glyphs) {
      EXPECT_FALSE(mg.outline_failed) << mg.text;
      for (const auto& mc : mg.contours) {
        ++contours;
        EXPECT_TRUE(mc.path.closed);
        EXPECT_GE(mc.path.points.size(), 3u);
        test::expect_connected(g, mc.path);
      }
    }
    EXPECT_GT(contours, 7);
  }
}

TEST(LayoutText, BunnyContoursClosedAndConnected) {
  const auto path = test::assets_dir() / "bunny.ply";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "assets/bunny.ply not present";
  expect_closed_connected_layout(path);
}

TEST(LayoutText, SharedScansContoursClosedAndConnected) {
  const auto dir = test::test_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "no test meshes at " << test::test_meshes_location();
  for (const char* name : {"dragon_10k.ply", "hand_38k.ply", "armadillo_43k.ply"})
    if (std::filesystem::exists(dir / name)) expect_closed_connected_layout(dir / name);
}

TEST(LayoutText, TextLongerThanCurveSaysHowMuchIsMissing) {
  const Mesh mesh = make_plane({.size_x = 4, .size_y = 4, .res_x = 8, .res_y = 8});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const PlacementCurve curve = make_placement_curve(g, surface_points(g, {{-1, 0, 0}, {1, 0, 0}}));
  const GlyphRun run = test::shape("GeoText");
  LayoutOptions opt;
  opt.size = 1.0;
  try {
    layout_text(g, curve, run, opt);
    FAIL() << "overlong text accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
  opt.fit = true;
  const MappedText mt = layout_text(g, curve, run, opt);
  EXPECT_NEAR(mt.text_length, 2.0, 1e-12);
}

// Right-to-left: glyphs come in visual order, so the first logical character ends up at the
// highest arc length, and 'start' alignment is the reading start: the curve's end.
TEST(LayoutText, RightToLeftRunReadsFromTheCurveEnd) {
  const Mesh mesh = make_plane({.size_x = 12, .size_y = 4, .res_x = 24, .res_y = 8});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const PlacementCurve curve = make_placement_curve(g, surface_points(g, {{-5, 0, 0}, {5, 0, 0}}));
  GlyphRun run = test::shape("HIN");
  run.right_to_left = true;  // visual order is what the run holds; only the direction flag changes
  LayoutOptions opt;
  opt.size = 1.0;
  opt.start = 0.5;
  const MappedText mt = layout_text(g, curve, run, opt);
  EXPECT_NEAR(mt.start_s + mt.text_length, 10.0 - 0.5, 1e-9);
  for (size_t k = 1; k < mt.glyphs.size(); ++k) EXPECT_GT(mt.glyphs[k].start_s, mt.glyphs[k - 1].start_s);
}

}  // namespace
}  // namespace geotext

namespace geotext {
namespace {

// Failures are data: a glyph whose traces leave the mesh is named; missing glyphs listed.
TEST(LayoutText, BoundaryAndMissingGlyphsAreReported) {
  const Mesh mesh = make_plane({.size_x = 10, .size_y = 1.2, .res_x = 20, .res_y = 4});
  const MeshGeometry g = make_mesh_geometry(mesh);
  const PlacementCurve curve = make_placement_curve(g, surface_points(g, {{-4, -0.2, 0}, {4, -0.2, 0}}));
  ShapeOptions so;
  so.allow_missing = true;
  const GlyphRun run = shape_text(load_font(""), "HI\xE4\xB8\xAD", so);
  ASSERT_FALSE(run.missing.empty());
  LayoutOptions opt;
  opt.size = 1.5;  // taller than the strip above the curve
  const MappedText mt = layout_text(g, curve, run, opt);
  EXPECT_EQ(mt.missing, run.missing);
  ASSERT_GE(mt.glyphs.size(), 2u);
  EXPECT_TRUE(mt.glyphs[0].hit_boundary);
  bool named = false;
  for (const auto& w : mt.warnings) named = named || (w.find("glyph 'H'") != std::string::npos && w.find("boundary") != std::string::npos);
  EXPECT_TRUE(named);
  for (const auto& mg : mt.glyphs)
    for (const auto& c : mg.contours) {
      test::expect_connected(g, c.path);
      for (const auto& p : c.path.points) EXPECT_LE(position(g, p).y, 0.6 + 1e-12);
    }
}

}  // namespace
}  // namespace geotext
