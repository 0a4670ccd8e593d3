// layout_text on curved and developable surfaces, against answers computed without the
// project's layout: the unrolled prism layout is the font's own outline (read by fontTools);
// a glyph wrapped round a thin cylinder or laid on the outside of a cone is not a
// self-intersection or collision; a fold on a tight arc of a sphere is real (seen in the
// sphere's central projection, which maps the mesh's straight pieces to straight lines) and
// is resolved; collisions on a sphere match the exact sphere's geometry; dynamic mapping
// along a great circle keeps every control point at its geodesic distance |y|·scale.
#include "core/layout/layout_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "core/mesh/make_shapes.h"
#include "tests/core/layout/layout_test_util.h"
#include "tests/support/exact_sphere.h"
#include "tests/support/font_reference.h"

namespace geotext {
namespace {

using test::surface_points;
constexpr double kPi = std::numbers::pi;

// The prism cylinder (make_cylinder) unrolled: u along the n-gon from corner 0,
// counter-clockwise, and z.
struct Prism {
  double R;
  int n;
  double side() const { return 2 * R * std::sin(kPi / n); }
  double perimeter() const { return n * side(); }
  Vec2 corner(int k) const {
    const double t = 2 * kPi * k / n;
    return {R * std::cos(t), R * std::sin(t)};
  }
  Vec2 unroll(Vec3 p) const {
    double a = std::atan2(p.y, p.x);
    if (a < 0) a += 2 * kPi;
    const int k = std::min(n - 1, static_cast<int>(a / (2 * kPi / n)));
    return {k * side() + glm::length(Vec2(p.x, p.y) - corner(k)), p.z};
  }
  // u - u0 brought into (-perimeter/2, perimeter/2].
  double wrap(double du) const { return du - perimeter() * std::round(du / perimeter()); }
  // A closed curve round the prism at height z, starting a quarter into side 0.
  PlacementCurve ring(const MeshGeometry& g, double z) const {
    std::vector<Vec3> pts;
    for (int k : {0, n / 4, n / 2, 3 * n / 4}) {
      const Vec2 q = corner(k) * 0.75 + corner(k + 1) * 0.25;
      pts.emplace_back(q.x, q.y, z);
    }
    CurveOptions co;
    co.closed = true;
    return make_placement_curve(g, surface_points(g, pts), co);
  }
};

// A mapped glyph's outline segments, read off its mapped control points (in the order
// layout_text maps them) and taken to em units by `to_em`.
std::vector<std::vector<Segment>> mapped_segments(const MeshGeometry& g, const ShapedGlyph& sg, const MappedGlyph& mg,
                                                  const std::function<Vec2(Vec3)>& to_em) {
  std::vector<std::vector<Segment>> out;
  size_t next = 0;
  for (const Contour& c : sg.outline.contours) {
    std::vector<Segment> segs;
    for (size_t i = 0; i < c.segments.size(); ++i) {
      Segment s;
      s.kind = c.segments[i].kind;
      for (int k = 0; k + 1 < s.point_count(); ++k) s.p[size_t(k)] = to_em(position(g, mg.control_points.at(next++)));
      segs.push_back(s);
    }
    for (size_t i = 0; i < segs.size(); ++i) {
      Segment& s = segs[i];
      s.p[size_t(s.point_count() - 1)] = i + 1 < segs.size() ? segs[i + 1].p[0] : segs[0].p[0];
    }
    out.push_back(std::move(segs));
  }
  return out;
}

// The closed contours of a mapped glyph as planar polygons through `to2d`.
using Polygons = std::vector<std::vector<Vec2>>;
Polygons contour_polygons(const MeshGeometry& g, const MappedGlyph& mg, const std::function<Vec2(Vec3)>& to2d) {
  return test::glyph_polygons(g, mg, to2d);
}

void expect_no_avoidance(const MappedText& mt, const LayoutTimings& tm, const std::string& what) {
  EXPECT_EQ(tm.self_intersections, 0) << what;
  EXPECT_EQ(tm.collisions, 0) << what;
  EXPECT_EQ(tm.shifted_glyphs, 0) << what;
  for (const auto& mg : mt.glyphs) {
    EXPECT_FALSE(mg.self_intersecting) << what << " '" << mg.text << "'";
    EXPECT_FALSE(mg.colliding) << what << " '" << mg.text << "'";
    EXPECT_EQ(mg.shift, 0.0) << what << " '" << mg.text << "'";
  }
  for (const auto& w : mt.warnings) ADD_FAILURE() << what << ": " << w;
}

// The brief's prism: radius 2, 48 sides, open, a loop round it. Unrolled, every mapped
// control point is the font's own point placed by the glyph's origin (the curve start plus
// the pen) and frame (u along the loop, z up), to 1e-12 em, for static and dynamic mapping.
TEST(LayoutTextSurface, UnrolledPrismLayoutIsTheFontsOutline) {
  const Prism prism{2.0, 48};
  const MeshGeometry g = make_mesh_geometry(make_cylinder({.radius = 2, .height = 4, .segments = 48, .rings = 16, .capped = false}));
  const double z0 = 1.3;
  const PlacementCurve curve = prism.ring(g, z0);
  ASSERT_NEAR(curve.length, prism.perimeter(), 1e-12);
  const double u0 = 0.25 * prism.side();
  for (const char* spec : {"Liberation Sans", "/usr/share/fonts/opentype/urw-base35/NimbusSans-Regular.otf"}) {
    const Font font = load_font(spec);
    const std::string text = std::string(spec) == "Liberation Sans" ? "GeoText" : "Sg";
    const GlyphRun run = shape_text(font, text);
    std::vector<uint32_t> ids;
    for (const auto& sg : run.glyphs) ids.push_back(sg.glyph_id);
    std::string why;
    const auto ref = test::read_font_reference(font.file(), font.face_index(), ids, why);
    if (!ref) GTEST_SKIP() << why;
    for (Mapping m : {Mapping::Static, Mapping::Dynamic}) {
      LayoutOptions opt;
      opt.size = 1.2;
      opt.start = 2.0;
      opt.spacing = 0.03;
      opt.mapping = m;
      LayoutTimings tm;
      const MappedText mt = layout_text(g, curve, run, opt, &tm);
      expect_no_avoidance(mt, tm, text + " " + to_string(m));
      ASSERT_EQ(mt.glyphs.size(), run.glyphs.size());
      for (size_t k = 0; k < run.glyphs.size(); ++k) {
        const ShapedGlyph& sg = run.glyphs[k];
        const double s_k = opt.start + (sg.pen.x + k * opt.spacing) * opt.size;
        auto to_em = [&](Vec3 p) {
          const Vec2 q = prism.unroll(p);
          return Vec2(prism.wrap(q.x - u0 - s_k) / opt.size, (q.y - z0) / opt.size - sg.pen.y);
        };
        std::string detail;
        const double err = test::outline_mismatch(mapped_segments(g, sg, mt.glyphs[k], to_em), ref->glyphs.at(sg.glyph_id),
                                                  ref->units_per_em, &detail);
        EXPECT_LE(err, 1e-12) << text << " glyph '" << sg.text << "' " << to_string(m) << " " << detail;
      }
    }
  }
}

// Radius 0.3: an 'O' wrapping 60° to 300° round the cylinder, static and dynamic, is never
// reported self-intersecting or shifted, and unrolled it is the flat 'O' (the mapped
// contours cross nowhere in the unrolled plane either). "GeoText" round the loop likewise.
TEST(LayoutTextSurface, WrapRoundAThinCylinderIsNoSelfIntersection) {
  const Prism prism{0.3, 96};
  const MeshGeometry g = make_mesh_geometry(make_cylinder({.radius = 0.3, .height = 3.5, .segments = 96, .rings = 28, .capped = false}));
  const double z0 = 1.03;
  const PlacementCurve curve = prism.ring(g, z0);
  const double u0 = 0.25 * prism.side();
  const GlyphRun o = test::shape("O");
  const double width = o.glyphs[0].outline.max.x - o.glyphs[0].outline.min.x;
  std::vector<std::pair<GlyphRun, double>> cases;
  for (double size : {0.8, 1.0}) cases.emplace_back(o, size);  // 110° and 140°
  for (double degrees : {60.0, 200.0, 250.0, 300.0}) cases.emplace_back(o, degrees * kPi / 180 * prism.R / width);
  cases.emplace_back(test::shape("GeoText"), 0.45);
  for (const auto& [run, size] : cases) {
    for (Mapping m : {Mapping::Static, Mapping::Dynamic}) {
      const std::string what = "size " + std::to_string(size) + " " + to_string(m);
      LayoutOptions opt;
      opt.size = size;
      opt.start = 0.1;
      opt.mapping = m;
      LayoutTimings tm;
      const MappedText mt = layout_text(g, curve, run, opt, &tm);
      expect_no_avoidance(mt, tm, what);
      for (size_t k = 0; k < run.glyphs.size(); ++k) {
        const ShapedGlyph& sg = run.glyphs[k];
        const double s_k = opt.start + sg.pen.x * size;
        // u from the glyph origin, in (-0.1, 0.9] of the perimeter: a 300° wrap fits.
        const double P = prism.perimeter();
        auto to_em = [&](Vec3 p) {
          const Vec2 q = prism.unroll(p);
          return Vec2((prism.wrap(q.x - u0 - s_k - 0.4 * P) + 0.4 * P) / size, (q.y - z0) / size);
        };
        const std::vector<Vec2> em = test::em_control_points(sg);
        ASSERT_EQ(mt.glyphs[k].control_points.size(), em.size());
        double worst = 0;
        for (size_t i = 0; i < em.size(); ++i)
          worst = std::max(worst, glm::length(to_em(position(g, mt.glyphs[k].control_points[i])) - em[i]));
        EXPECT_LT(worst, 1e-12) << what << " '" << sg.text << "'";
        EXPECT_FALSE(test::polygons_self_intersect(contour_polygons(g, mt.glyphs[k], to_em))) << what;
      }
    }
  }
}

// A pyramid cone is developable too. Glyphs on the outside of a loop round it (the loop
// runs clockwise seen from the apex, so N points away from it) spread apart and wrap a
// quarter of the way round: no fold, no collision. Unrolling the cone about its apex
// (each side face turned into the plane of the first) confirms there is nothing to find.
TEST(LayoutTextSurface, OutsideOfAConeLoopHasNoFalseFoldOrCollision) {
  const int n = 64;
  const double radius = 1.0, height = 3.0;
  const MeshGeometry g =
      make_mesh_geometry(make_cone({.radius = radius, .height = height, .segments = n, .rings = 24, .capped = true}));
  const double z = 2.02, r = radius * (1 - z / height);
  std::vector<Vec3> pts;
  for (int k = 0; k < 5; ++k) {
    const double a = -2 * kPi * (k + 0.1) / 5;  // clockwise seen from +z
    pts.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  CurveOptions co;
  co.closed = true;
  const PlacementCurve curve = make_placement_curve(g, surface_points(g, pts), co);
  // Unrolling: a point of side face k keeps its distance to the apex, and its angle from
  // the apex -> corner k edge adds to k times the apex angle of one face.
  const Vec3 apex(0, 0, height);
  auto corner = [&](int k) {
    const double t = 2 * kPi * k / n;
    return Vec3(radius * std::cos(t), radius * std::sin(t), 0.0);
  };
  const double face_angle = 2 * std::atan(std::sin(kPi / n) / std::hypot(std::cos(kPi / n), height / radius));
  auto unroll = [&](Vec3 p) {
    double a = std::atan2(p.y, p.x);
    if (a < 0) a += 2 * kPi;
    const int k = std::min(n - 1, static_cast<int>(a / (2 * kPi / n)));
    const Vec3 d = p - apex, e = corner(k) - apex;
    const double phi = std::atan2(glm::length(glm::cross(e, d)), glm::dot(e, d));
    const double t = k * face_angle + phi;
    return Vec2(std::cos(t), std::sin(t)) * glm::length(d);
  };
  for (const char* text : {"OO", "GeoText"}) {
    const GlyphRun run = test::shape(text);
    for (Mapping m : {Mapping::Static, Mapping::Dynamic}) {
      const std::string what = std::string(text) + " " + to_string(m);
      LayoutOptions opt;
      opt.size = 0.8 * curve.length / run.width;  // four fifths of the loop
      opt.start = 0.1 * curve.length;
      opt.mapping = m;
      LayoutTimings tm;
      const MappedText mt = layout_text(g, curve, run, opt, &tm);
      expect_no_avoidance(mt, tm, what);
      // The loop starts just before corner 0 (the seam of the unrolling) and the text keeps
      // a tenth of the loop away from it on either side: it lies in one piece of the plane.
      for (size_t k = 0; k < mt.glyphs.size(); ++k) {
        const Polygons pk = contour_polygons(g, mt.glyphs[k], unroll);
        EXPECT_FALSE(test::polygons_self_intersect(pk)) << what << " glyph " << k;
        if (k > 0) {
          EXPECT_FALSE(test::glyphs_overlap(contour_polygons(g, mt.glyphs[k - 1], unroll), pk)) << what;
        }
      }
    }
  }
}

// The sphere seen from its centre on the tangent plane at `at` (unit): the central
// projection maps every straight piece of the mesh to a straight segment and is one-to-one
// on the open hemisphere, so two outline polylines cross on the mesh exactly when their
// projections do.
std::function<Vec2(Vec3)> central_projection(Vec3 at) {
  const Vec3 e1 = glm::normalize(glm::cross(std::abs(at.z) < 0.9 ? Vec3(0, 0, 1) : Vec3(1, 0, 0), at));
  const Vec3 e2 = glm::cross(at, e1);
  return [=](Vec3 p) {
    const double h = glm::dot(p, at);
    EXPECT_GT(h, 0.0) << "outside the hemisphere of the projection";
    return Vec2(glm::dot(p, e1), glm::dot(p, e2)) / h;
  };
}

// The plane's tight-arc fixture (layout_text_test) carried onto a sphere of radius 5 by the
// azimuthal equidistant map about the north pole: the fold of the tall dynamic 'H' is real
// on the sphere and the shift resolves it.
TEST(LayoutTextSurface, FoldOnATightArcOfASphereIsFoundAndResolved) {
  const double R = 5;
  const MeshGeometry g = make_mesh_geometry(make_icosphere({.radius = R, .subdivisions = 5}));
  auto on_sphere = [&](Vec2 q) {
    const double r = glm::length(q);
    const Vec2 d = r > 0 ? q / r : Vec2(0);
    return Vec3(d.x * std::sin(r / R), d.y * std::sin(r / R), std::cos(r / R)) * R;
  };
  std::vector<Vec3> pts;
  for (Vec2 q : {Vec2(-0.5, -0.5), Vec2(0, 0), Vec2(-0.5, 0.5), Vec2(-1.5, 0.6), Vec2(-4, 0.6)}) pts.push_back(on_sphere(q));
  const PlacementCurve curve = make_placement_curve(g, surface_points(g, pts));
  const GlyphRun run = test::shape("HI");
  const auto project = central_projection(Vec3(0, 0, 1));
  LayoutOptions opt;
  opt.mapping = Mapping::Dynamic;
  opt.size = 1.6;
  opt.start = 0.3;
  opt.avoid_collisions = false;
  opt.avoid_self_intersection = false;
  const MappedText before = layout_text(g, curve, run, opt);
  EXPECT_TRUE(test::polygons_self_intersect(contour_polygons(g, before.glyphs[0], project)))
      << "the fixture must fold on the sphere without avoidance";
  opt.avoid_self_intersection = true;
  LayoutTimings tm;
  const MappedText after = layout_text(g, curve, run, opt, &tm);
  EXPECT_GE(tm.self_intersections, 1);
  EXPECT_GT(after.glyphs[0].self_intersection_shift, 0.0);
  for (const auto& mg : after.glyphs) {
    EXPECT_FALSE(mg.self_intersecting) << mg.text;
    EXPECT_FALSE(test::polygons_self_intersect(contour_polygons(g, mg, project))) << mg.text;
  }
}

// Two 'O's on the inside of a small circle of a sphere (N towards its pole): statically
// mapped, the tops of their collision boxes lean together. The known answer is the exact
// sphere's: each box corner the exponential map of the flat box corner from the glyph origin
// (the curve's point and tangent at the glyph's arc length, put on the exact sphere), the
// edges great circles, overlap tested in the central projection. The layout must report a
// collision from the same size on, nothing below it, and move the second 'O' by the least
// shift along the curve the exact sphere needs; the glyphs then do not touch on the mesh.
TEST(LayoutTextSurface, CollisionsOnASphereMatchTheExactSphere) {
  const double R = 5, colatitude = 0.35;
  const MeshGeometry g = make_mesh_geometry(make_icosphere({.radius = R, .subdivisions = 6}));
  std::vector<Vec3> pts;
  for (int k = 0; k < 8; ++k) {
    const double a = 2 * kPi * (k + 0.5) / 8;  // counter-clockwise seen from +z: N points north
    pts.push_back(R * Vec3(std::sin(colatitude) * std::cos(a), std::sin(colatitude) * std::sin(a), std::cos(colatitude)));
  }
  CurveOptions co;
  co.closed = true;
  const PlacementCurve curve = make_placement_curve(g, surface_points(g, pts), co);
  const GlyphRun run = test::shape("OO");
  const double start = 0.2;
  // Whether the exact-sphere boxes overlap, the second glyph moved on by `extra`.
  auto exact_overlap = [&](double size, double extra) {
    std::array<std::vector<Vec2>, 2> quads;
    std::array<CurveFrame, 2> f;
    for (int k = 0; k < 2; ++k) f[k] = eval_curve(g, curve, start + run.glyphs[k].pen.x * size + (k == 1 ? extra : 0.0));
    const auto project = central_projection(glm::normalize(f[0].position + f[1].position));
    for (int k = 0; k < 2; ++k) {
      const Vec3 up = glm::normalize(f[k].position), o = up * R;
      const Vec3 T = glm::normalize(f[k].T - glm::dot(f[k].T, up) * up), N = glm::cross(up, T);
      const Vec2 lo = run.glyphs[k].outline.min * size, hi = run.glyphs[k].outline.max * size;
      for (Vec2 c : {lo, Vec2(hi.x, lo.y), hi, Vec2(lo.x, hi.y)}) quads[k].push_back(project(test::sphere_exp(R, o, T * c.x + N * c.y)));
    }
    return test::glyphs_overlap({quads[0]}, {quads[1]});
  };
  auto layout_at = [&](double size, LayoutTimings* tm = nullptr) {
    LayoutOptions opt;
    opt.mapping = Mapping::Static;
    opt.start = start;
    opt.size = size;
    return layout_text(g, curve, run, opt, tm);
  };
  auto bisect = [](double lo, double hi, const std::function<bool(double)>& above) {
    for (int it = 0; it < 40; ++it) {
      const double mid = 0.5 * (lo + hi);
      (above(mid) ? hi : lo) = mid;
    }
    return hi;
  };
  ASSERT_FALSE(exact_overlap(0.3, 0));
  ASSERT_TRUE(exact_overlap(2.0, 0));
  const double exact = bisect(0.3, 2.0, [&](double size) { return exact_overlap(size, 0); });
  const double found = bisect(0.3, 2.0, [&](double size) {
    LayoutTimings tm;
    layout_at(size, &tm);
    return tm.collisions > 0;
  });
  EXPECT_NEAR(found, exact, 1e-3 * exact);
  {
    LayoutTimings tm;
    const MappedText mt = layout_at(0.95 * exact, &tm);
    EXPECT_EQ(tm.collisions, 0) << "size " << 0.95 * exact << " (exact threshold " << exact << ")";
    EXPECT_EQ(mt.glyphs[1].shift, 0.0);
  }
  for (double f : {1.05, 1.3, 1.6, 2.0}) {
    const double size = f * exact;
    LayoutTimings tm;
    const MappedText mt = layout_at(size, &tm);
    EXPECT_EQ(tm.collisions, 1) << "size " << size << " (exact threshold " << exact << ")";
    EXPECT_FALSE(mt.glyphs[1].colliding);
    const double least = bisect(0.0, size, [&](double d) { return !exact_overlap(size, d); });
    // The layout's search stops within 1e-4 em of its answer.
    EXPECT_NEAR(mt.glyphs[1].collision_shift, least, 0.01 * least + 2e-4 * size) << "size " << size;
    const auto project = central_projection(glm::normalize(mt.glyphs[0].origin_position));
    EXPECT_FALSE(test::glyphs_overlap(contour_polygons(g, mt.glyphs[0], project), contour_polygons(g, mt.glyphs[1], project)));
  }
}

// Dynamic mapping along a great circle (the equator): a control point (x, y) lies on the
// great circle through the pole at arc length s_k + x·scale along the equator, at geodesic
// distance |y|·scale from it: on the exact sphere, latitude y·scale / R and longitude
// (s_k + x·scale) / R from the curve's start. The mesh answer is within a fraction of the
// squared edge length of it, and converges.
TEST(LayoutTextSurface, DynamicMappingAlongAGreatCircleKeepsGeodesicDistance) {
  const double R = 3;
  const GlyphRun run = test::shape("GeoText");
  std::vector<double> errors;
  for (int level : {4, 5, 6}) {
    const MeshGeometry g = make_mesh_geometry(make_icosphere({.radius = R, .subdivisions = level}));
    std::vector<Vec3> pts;
    for (double a : {-1.2, -0.4, 0.4, 1.2}) pts.push_back(R * Vec3(std::cos(a), std::sin(a), 0.0));
    const PlacementCurve curve = make_placement_curve(g, surface_points(g, pts));
    LayoutOptions opt;
    opt.mapping = Mapping::Dynamic;
    opt.size = 0.7;
    opt.start = 0.3;
    const MappedText mt = layout_text(g, curve, run, opt);
    const Vec3 p0 = glm::normalize(position(g, curve.path.points.front()));
    const double a0 = std::atan2(p0.y, p0.x);
    // The mesh curve's length differs from the exact arc by the chordal error, so arc
    // lengths are compared as fractions of the whole.
    const Vec3 p1 = glm::normalize(position(g, curve.path.points.back()));
    const double exact_length = R * (std::atan2(p1.y, p1.x) - a0);
    double height_error = 0, along_error = 0;
    for (size_t k = 0; k < run.glyphs.size(); ++k) {
      const std::vector<Vec2> em = test::em_control_points(run.glyphs[k]);
      const MappedGlyph& mg = mt.glyphs[k];
      EXPECT_EQ(mg.shift, 0.0) << mg.text;
      for (size_t i = 0; i < em.size(); ++i) {
        const Vec3 p = glm::normalize(position(g, mg.control_points[i]));
        const double height = R * std::asin(std::clamp(p.z, -1.0, 1.0));
        const double along = (R * (std::atan2(p.y, p.x) - a0)) * (curve.length / exact_length);
        height_error = std::max(height_error, std::abs(height - em[i].y * opt.size));
        along_error = std::max(along_error, std::abs(along - (mg.start_s + em[i].x * opt.size)));
      }
    }
    const double h = g.max_edge_length;
    EXPECT_LT(height_error, 0.5 * h * h) << "level " << level;
    EXPECT_LT(along_error, 0.5 * h * h) << "level " << level;
    errors.push_back(std::max(height_error, along_error));
  }
  EXPECT_LT(errors[1], errors[0]) << errors[0] << " " << errors[1] << " " << errors[2];
  EXPECT_LT(errors[2], errors[1]) << errors[0] << " " << errors[1] << " " << errors[2];
}

}  // namespace
}  // namespace geotext
