// Emboss / engrave / imprint / text-only on analytic shapes: area x depth on a flat plate,
// mirror symmetry of +d and -d, closed and manifold outputs, text across a sharp box edge and
// all the way around a prism cylinder.
#include "core/patch/build_text.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/base/errors.h"
#include "core/patch/apply_patch.h"
#include "core/patch/check_patch.h"
#include "core/mesh/make_shapes.h"
#include "core/mesh/mesh_info.h"
#include "tests/core/cut/contour_fixture.h"

namespace geotext {
namespace {

using test::at_height;
using test::ContourFixture;
using test::polygon_area;

// The output is a closed, manifold, consistently oriented mesh (OpenMesh would have refused
// a face with a flipped orientation), with no isolated vertex.
void expect_closed_manifold(const Mesh& m) {
  MeshInfo info = compute_mesh_info(m);
  EXPECT_TRUE(info.closed);
  EXPECT_EQ(info.non_manifold_vertices, 0);
  EXPECT_EQ(info.isolated_vertices, 0);
  EXPECT_EQ(info.components, 1);
}

double volume_of(const Mesh& m) { return compute_mesh_info(m).volume.value_or(0.0); }

struct Plate {
  Mesh mesh = make_box({{10, 10, 2}, 10});
  ContourFixture fx{mesh};
  double area = 0;
  Plate() {
    fx.polygon(at_height(test::b_outer(), 1.0), +1);
    fx.polygon(at_height(test::b_hole_low(), 1.0), -1);
    fx.polygon(at_height(test::b_hole_high(), 1.0), -1);
    area = polygon_area(test::b_outer()) + polygon_area(test::b_hole_low()) +
           polygon_area(test::b_hole_high());
  }
};

TEST(BuildText, PlateEmbossAndEngraveAddAndRemoveAreaTimesDepth) {
  Plate p;
  const double base_volume = volume_of(p.mesh);
  double changes[2];
  int k = 0;
  for (double d : {0.3, -0.3}) {
    BuildOptions opt;
    opt.offset = d;
    opt.query = &p.fx.query;
    BuildReport rep;
    TextPatch patch = build_text(p.mesh, p.fx.geom, p.fx.all(), opt, &rep);
    EXPECT_NEAR(rep.text_area, p.area, 1e-9 * p.area);
    EXPECT_NEAR(rep.volume_change, p.area * d, 1e-6 * p.area * std::abs(d)) << "d = " << d;
    EXPECT_TRUE(rep.winding_consistent);
    EXPECT_TRUE(rep.seamless);
    EXPECT_TRUE(rep.manifold);
    EXPECT_EQ(rep.self_intersections, 0);
    EXPECT_EQ(rep.folded_faces, 0);
    EXPECT_TRUE(rep.warnings.empty()) << rep.warnings.front();
    EXPECT_GT(rep.faces_cut, 0);
    EXPECT_GT(rep.text_faces, 0);
    EXPECT_GT(rep.v_pair, 0);
    EXPECT_GT(rep.enclosed_base_faces, 0);
    std::vector<bool> text;
    Mesh out = apply_patch(p.mesh, patch, &text);
    expect_closed_manifold(out);
    EXPECT_EQ(static_cast<int>(out.n_faces()), rep.output_faces);
    EXPECT_EQ(text.size(), out.n_faces());
    EXPECT_NEAR(volume_of(out) - base_volume, p.area * d, 1e-6 * p.area * std::abs(d));
    EXPECT_TRUE(find_self_intersections(out).empty());
    changes[k++] = rep.volume_change;
  }
  EXPECT_NEAR(changes[0], -changes[1], 1e-9 * std::abs(changes[0]));
}

TEST(BuildText, ImprintCutsOnlyAndMarksTheText) {
  Plate p;
  BuildReport rep;
  TextPatch patch = build_text(p.mesh, p.fx.geom, p.fx.all(), {}, &rep);
  EXPECT_NEAR(rep.volume_change, 0.0, 1e-12);
  EXPECT_EQ(rep.wall_faces, 0);
  EXPECT_TRUE(patch.vertices.size() > 0);
  std::vector<bool> text;
  Mesh out = apply_patch(p.mesh, patch, &text);
  expect_closed_manifold(out);
  double text_area = 0;
  for (auto f : out.faces()) {
    if (!text[f.idx()]) continue;
    auto c = face_corners(out, f);
    text_area += 0.5 * glm::length(glm::cross(point(out, c[1]) - point(out, c[0]), point(out, c[2]) - point(out, c[0])));
  }
  EXPECT_NEAR(text_area, p.area, 1e-9 * p.area);
  EXPECT_NEAR(volume_of(out), volume_of(p.mesh), 1e-9);
}

TEST(BuildText, TextOnlySolidsAreClosedWithPositiveVolume) {
  Plate p;
  for (double d : {0.25, -0.25}) {
    BuildOptions opt;
    opt.offset = d;
    opt.text_only = true;
    BuildReport rep;
    TextPatch patch = build_text(p.mesh, p.fx.geom, p.fx.all(), opt, &rep);
    EXPECT_TRUE(patch.text_only);
    EXPECT_TRUE(patch.replaced_faces.empty());
    Mesh solid = patch_to_mesh(patch);
    expect_closed_manifold(solid);
    EXPECT_NEAR(volume_of(solid), p.area * std::abs(d), 1e-6 * p.area * std::abs(d));
    EXPECT_NEAR(rep.volume_change, p.area * std::abs(d), 1e-6 * p.area * std::abs(d));
    EXPECT_TRUE(find_self_intersections(solid).empty());
  }
}

TEST(BuildText, GlyphAverageNormalsOnAFlatPlateMatchVertexNormals) {
  Plate p;
  BuildOptions opt;
  opt.offset = 0.2;
  opt.normals = OffsetNormals::GlyphAverage;
  BuildReport rep;
  TextPatch patch = build_text(p.mesh, p.fx.geom, p.fx.all(), opt, &rep);
  EXPECT_NEAR(rep.volume_change, p.area * 0.2, 1e-6 * p.area * 0.2);
  expect_closed_manifold(apply_patch(p.mesh, patch));
}

TEST(BuildText, BadOffsetsAreInputErrors) {
  Plate p;
  BuildOptions opt;
  opt.offset = std::nan("");
  EXPECT_THROW(build_text(p.mesh, p.fx.geom, p.fx.all(), opt), InputError);
  opt.offset = 1e6;
  EXPECT_THROW(build_text(p.mesh, p.fx.geom, p.fx.all(), opt), InputError);
  opt.offset = 0;
  opt.text_only = true;
  EXPECT_THROW(build_text(p.mesh, p.fx.geom, p.fx.all(), opt), InputError);
}

TEST(BuildText, EngravingThroughAThinPlateIsReported) {
  Plate p;  // 2 thick
  BuildOptions opt;
  opt.offset = -2.5;
  opt.query = &p.fx.query;
  BuildReport rep;
  build_text(p.mesh, p.fx.geom, p.fx.all(), opt, &rep);
  EXPECT_TRUE(rep.thickness_checked);
  bool named = false;
  for (const auto& w : rep.warnings) named |= w.find("goes through the part") != std::string::npos;
  EXPECT_TRUE(named);
  EXPECT_GT(rep.self_intersections, 0);  // the groove floor pierces the plate's bottom
}

// build_text_together in its halves (draft_text, finish_text) is the same build: a valid
// emboss, whose first field's patch stands, and an engraving through the plate, which goes on
// through the other fields, the translations and the largest valid offset's bisection.
TEST(BuildText, TheDraftFinishedIsTheWholeBuild) {
  Plate p;
  for (double d : {0.3, -2.5}) {
    BuildOptions opt;
    opt.offset = d;
    opt.query = &p.fx.query;
    BuildReport whole_report, halves_report;
    TextPatch whole_part, halves_part;
    const TextPatch whole = build_text_together(p.mesh, p.fx.geom, p.fx.all(), opt, &whole_report, nullptr, &whole_part);
    TextDraftPtr draft = draft_text(p.mesh, p.fx.geom, p.fx.all(), opt);
    ASSERT_TRUE(draft);
    const TextPatch halves = finish_text(std::move(draft), &halves_report, &halves_part);
    EXPECT_EQ(halves.vertices, whole.vertices) << d;
    EXPECT_EQ(halves.faces, whole.faces);
    EXPECT_EQ(halves.replaced_faces, whole.replaced_faces);
    EXPECT_EQ(halves.face_intersects, whole.face_intersects);
    EXPECT_EQ(halves_part.faces, whole_part.faces);
    EXPECT_EQ(halves_report.valid_solid, whole_report.valid_solid);
    EXPECT_EQ(halves_report.valid_solid, d > 0);
    EXPECT_EQ(halves_report.self_intersections, whole_report.self_intersections);
    EXPECT_EQ(halves_report.offset_field, whole_report.offset_field);
    EXPECT_EQ(halves_report.max_valid_offset, whole_report.max_valid_offset);
    EXPECT_EQ(halves_report.volume_change, whole_report.volume_change);
    EXPECT_EQ(halves_report.text_faces, whole_report.text_faces);
    EXPECT_EQ(halves_report.faces_cut, whole_report.faces_cut);
    EXPECT_EQ(halves_report.warnings, whole_report.warnings);
    EXPECT_EQ(halves_report.invalid_reason, whole_report.invalid_reason);
  }
  // Bad input is refused by the first half, as by the whole build.
  BuildOptions bad;
  bad.offset = std::numeric_limits<double>::infinity();
  EXPECT_THROW(draft_text(p.mesh, p.fx.geom, p.fx.all(), bad), InputError);
}

// Two overlapping outlines (winding 2 where they overlap) emboss their union once.
TEST(BuildText, OverlappingOutlinesEmbossTheirUnion) {
  Mesh box = make_box({{10, 10, 2}, 10});
  ContourFixture fx(box);
  std::vector<Vec2> a = {{-2.2, -1.3}, {0.9, -1.3}, {0.9, 1.4}, {-2.2, 1.4}};
  std::vector<Vec2> b = {{-0.6, -2.1}, {2.3, -2.1}, {2.3, 0.55}, {-0.6, 0.55}};
  fx.polygon(at_height(a, 1.0), +1, 0);
  fx.polygon(at_height(b, 1.0), +1, 1);
  double area = polygon_area(a) + polygon_area(b) - 1.5 * 1.85;
  BuildOptions opt;
  opt.offset = 0.15;
  BuildReport rep;
  TextPatch patch = build_text(box, fx.geom, fx.all(), opt, &rep);
  EXPECT_EQ(rep.crossing_points, 2);
  EXPECT_NEAR(rep.volume_change, area * 0.15, 1e-6 * area * 0.15);
  EXPECT_EQ(rep.self_intersections, 0);
  expect_closed_manifold(apply_patch(box, patch));
}

// Two squares along grid edges that touch at one vertex: T_F is pinched there, and each fan
// gets its own offset copy, so the output stays manifold.
TEST(BuildText, LettersTouchingAtOneVertexStayManifold) {
  Mesh box = make_box({{10, 10, 2}, 10});
  ContourFixture fx(box);
  fx.polygon(at_height({{-2, -2}, {0, -2}, {0, 0}, {-2, 0}}, 1.0), +1, 0);
  fx.polygon(at_height({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 1.0), +1, 1);
  for (double d : {0.2, -0.2}) {
    BuildOptions opt;
    opt.offset = d;
    BuildReport rep;
    TextPatch patch = build_text(box, fx.geom, fx.all(), opt, &rep);
    EXPECT_EQ(rep.faces_cut, 0);
    EXPECT_EQ(rep.enclosed_base_faces, 16);
    EXPECT_TRUE(rep.seamless && rep.manifold);
    // The two copies of the shared corner step 2 % into their own square, so the solids do
    // not touch there (an exact check would call that an intersection); the volume loses
    // a sliver of the corner triangles.
    EXPECT_TRUE(rep.valid_solid);
    EXPECT_EQ(rep.self_intersections, 0);
    EXPECT_NEAR(rep.volume_change, 8 * d, 0.01 * 8 * std::abs(d));
    EXPECT_LT(std::abs(rep.volume_change), 8 * std::abs(d));
    expect_closed_manifold(apply_patch(box, patch));
    EXPECT_TRUE(find_self_intersections(apply_patch(box, patch)).empty());
    BuildOptions solo = opt;
    solo.text_only = true;
    Mesh solid = patch_to_mesh(build_text(box, fx.geom, fx.all(), solo));
    MeshInfo info = compute_mesh_info(solid);
    EXPECT_TRUE(info.closed);
    EXPECT_EQ(info.non_manifold_vertices, 0);
    EXPECT_EQ(info.components, 2);
    EXPECT_TRUE(find_self_intersections(solid).empty());
    EXPECT_NEAR(volume_of(solid), 8 * std::abs(d), 0.01 * 8 * std::abs(d));
  }
}

// A word of three blocks across the sharp edge between the top (z = 5) and the +y side.
TEST(BuildText, WordAcrossASharpBoxEdge) {
  Mesh box = make_box({{10, 10, 10}, 10});
  ContourFixture fx(box);
  for (int i = 0; i < 3; ++i) {
    double x0 = -3.5 + 2.5 * i, x1 = x0 + 1.7;
    fx.polygon({{x0, 3.2, 5}, {x1, 3.2, 5}, {x1, 5, 3.1}, {x0, 5, 3.1}}, +1, i);
  }
  for (double d : {0.2, -0.2, 0.0}) {
    BuildOptions opt;
    opt.offset = d;
    BuildReport rep;
    TextPatch patch = build_text(box, fx.geom, fx.all(), opt, &rep);
    EXPECT_TRUE(rep.seamless && rep.manifold) << "d = " << d;
    EXPECT_EQ(rep.self_intersections, 0) << "d = " << d;
    Mesh out = apply_patch(box, patch);
    expect_closed_manifold(out);
    double dv = volume_of(out) - volume_of(box);
    EXPECT_NEAR(dv, rep.volume_change, 1e-9);
    // Each block is 1.7 x (1.8 + 1.9) of surface. Away from the edge the offset is exact;
    // in the row of faces at the edge the 45-degree vertex normals move the text less.
    double area = 3 * 1.7 * (1.8 + 1.9);
    EXPECT_NEAR(rep.text_area, area, 1e-9 * area);
    if (d != 0) {
      EXPECT_GT(dv / (area * d), 0.8) << "d = " << d;
      EXPECT_LT(dv / (area * d), 1.0) << "d = " << d;
    }
  }
}

// A band all the way around a prism cylinder: two loops, the lower one counter-clockwise seen
// from above (text on its left, above it), the upper one the other way.
TEST(BuildText, BandAllAroundAPrismCylinder) {
  CylinderOptions co;
  co.radius = 1;
  co.height = 4;
  co.segments = 24;
  co.rings = 8;
  Mesh cyl = make_cylinder(co);
  ContourFixture fx(cyl);
  auto ring = [&](double z, bool up) {
    std::vector<Vec3> pts;
    const int n = 12;
    for (int k = 0; k < n; ++k) {
      double a = 2 * M_PI * (up ? k : n - k) / n + 0.05;
      pts.push_back({std::cos(a), std::sin(a), z});
    }
    return pts;
  };
  fx.polygon(ring(1.6, true), +1, 0);
  fx.polygon(ring(2.3, false), -1, 0);
  for (double d : {0.05, -0.05}) {
    BuildOptions opt;
    opt.offset = d;
    BuildReport rep;
    TextPatch patch = build_text(cyl, fx.geom, fx.all(), opt, &rep);
    EXPECT_TRUE(rep.winding_consistent);
    EXPECT_TRUE(rep.seamless && rep.manifold);
    EXPECT_EQ(rep.self_intersections, 0);
    Mesh out = apply_patch(cyl, patch);
    expect_closed_manifold(out);
    // Band area: the polygon loops cut chords of the prism, so use the report's own area.
    EXPECT_NEAR(rep.text_area, 0.7 * 24 * 2 * std::sin(M_PI / 24), 0.05);
    EXPECT_NEAR(volume_of(out) - volume_of(cyl), rep.text_area * d, 0.05 * rep.text_area * std::abs(d));
    BuildOptions solo = opt;
    solo.text_only = true;
    Mesh solid = patch_to_mesh(build_text(cyl, fx.geom, fx.all(), solo));
    expect_closed_manifold(solid);
    EXPECT_GT(volume_of(solid), 0);
  }
}

}  // namespace
}  // namespace geotext
