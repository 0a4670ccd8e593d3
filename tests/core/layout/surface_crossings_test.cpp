// count_surface_crossings and count_surface_turnbacks (core/layout/glyph_overlap.h) on
// contours with a known number of crossings and spikes, and the layout's shift of a glyph whose static mapping folds over a spike
// (straightest geodesics passing either side of a cone point meet behind it, so the region
// behind is covered twice and the glyph's outline crosses itself on the surface).
#include <gtest/gtest.h>

#include <cmath>

#include "core/geodesic/shortest_path.h"
#include "core/layout/glyph_overlap.h"
#include "core/mesh/make_shapes.h"
#include "tests/core/layout/layout_test_util.h"

namespace geotext {
namespace {

// A closed contour through the given plane points, joined by shortest paths (so consecutive
// points share a face).
MappedContour polygon(const MeshGeometry& g, const std::vector<Vec3>& corners) {
  const auto pts = test::surface_points(g, corners);
  MappedContour c;
  c.path.closed = true;
  for (size_t i = 0; i < pts.size(); ++i) {
    const PathResult r = shortest_path(g, pts[i], pts[(i + 1) % pts.size()]);
    EXPECT_TRUE(r.ok);
    for (size_t k = 0; k + 1 < r.path.points.size(); ++k) c.path.points.push_back(r.path.points[k]);
  }
  return c;
}

class SurfaceCrossings : public ::testing::Test {
 protected:
  Mesh mesh = make_plane({.size_x = 4, .size_y = 4, .res_x = 13, .res_y = 11});
  MeshGeometry g = make_mesh_geometry(mesh);
};

TEST_F(SurfaceCrossings, ASquareHasNone) {
  EXPECT_EQ(count_surface_crossings(g, {polygon(g, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}})}), 0);
}

TEST_F(SurfaceCrossings, ABowTieCrossesOnce) {
  EXPECT_EQ(count_surface_crossings(g, {polygon(g, {{-1, -1, 0}, {1, 1, 0}, {1, -1, 0}, {-1, 1, 0}})}), 1);
}

TEST_F(SurfaceCrossings, TwoOverlappingSquaresCrossTwice) {
  EXPECT_EQ(count_surface_crossings(g, {polygon(g, {{-1, -1, 0}, {0.5, -1, 0}, {0.5, 0.5, 0}, {-1, 0.5, 0}}),
                                        polygon(g, {{-0.3, -0.2, 0}, {1.2, -0.2, 0}, {1.2, 1.3, 0}, {-0.3, 1.3, 0}})}),
            2);
}

TEST_F(SurfaceCrossings, NestedSquaresDoNot) {
  EXPECT_EQ(count_surface_crossings(g, {polygon(g, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}),
                                        polygon(g, {{-0.5, 0.5, 0}, {0.5, 0.5, 0}, {0.5, -0.5, 0}, {-0.5, -0.5, 0}})}),
            0);
}

// A needle-thin spike out of a square's side (out to x = 1.6 and back 0.01 beside itself)
// turns back once; the square's right-angle corners and a gentle bend do not.
TEST_F(SurfaceCrossings, ASpikeTurnsBackOnceAndCornersDoNot) {
  const MappedContour square = polygon(g, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
  EXPECT_EQ(count_surface_turnbacks(g, {square}, -0.95, 0.01), 0);
  const MappedContour spiked = polygon(
      g, {{-1, -1, 0}, {1, -1, 0}, {1, -0.005, 0}, {1.6, 0.0, 0}, {1, 0.005, 0}, {1, 1, 0}, {-1, 1, 0}});
  EXPECT_EQ(count_surface_turnbacks(g, {spiked}, -0.95, 0.01), 1);
  EXPECT_EQ(count_surface_crossings(g, {spiked}), 0);  // a spike crosses nothing
  // The planar count: a sharp 'V' tip (about 10 degrees) turns back, a square does not.
  const std::vector<std::vector<Vec2>> v = {{{0, 0}, {-0.1, 1}, {0.1, 1}}};
  EXPECT_EQ(count_turnbacks(v, -0.95, 0.01), 1);
  EXPECT_EQ(count_turnbacks({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, -0.95, 0.01), 0);
  // Chords shorter than min_chord are looked past: a tiny zigzag on a straight side is no tip.
  EXPECT_EQ(count_turnbacks({{{0, 0}, {0.5, 0}, {0.501, 0.0005}, {0.5005, 0}, {1, 0}, {1, 1}, {0, 1}}}, -0.95, 0.01), 0);
}

// A plane with one vertex raised into a spike inside the 'H' of a static layout.
struct Spike {
  Mesh mesh;
  MeshGeometry g;
  PlacementCurve curve;
  explicit Spike(double height) {
    mesh = make_plane({.size_x = 4, .size_y = 2, .res_x = 40, .res_y = 20});
    for (auto v : mesh.vertices()) {
      auto p = mesh.point(v);
      if (std::abs(p[0] + 1.1) < 1e-9 && std::abs(p[1]) < 1e-9) mesh.set_point(v, p + OpenMesh::Vec3d(0, 0, height));
    }
    g = make_mesh_geometry(mesh);
    curve = make_placement_curve(g, test::surface_points(g, {{-1.5, -0.5, 0}, {1.5, -0.5, 0}}));
  }
};

TEST(SurfaceFolds, StaticGlyphOverASpikeFoldsWithoutTheTest) {
  const Spike s(0.5);
  LayoutOptions opt;
  opt.size = 1.0;
  opt.avoid_self_intersection = false;
  const MappedText mt = layout_text(s.g, s.curve, test::shape("H"), opt);
  ASSERT_EQ(mt.glyphs.size(), 1u);
  EXPECT_GT(count_surface_crossings(s.g, mt.glyphs[0].contours), 0);
  EXPECT_EQ(mt.glyphs[0].self_intersection_shift, 0.0);
}

TEST(SurfaceFolds, StaticGlyphOverASpikeIsShiftedUntilItsOutlineIsSimple) {
  const Spike s(0.5);
  LayoutOptions opt;
  opt.size = 1.0;
  const MappedText mt = layout_text(s.g, s.curve, test::shape("HI"), opt);
  ASSERT_EQ(mt.glyphs.size(), 2u);
  EXPECT_GT(mt.glyphs[0].self_intersection_shift, 0.0);
  EXPECT_FALSE(mt.glyphs[0].self_intersecting);
  for (const MappedGlyph& mg : mt.glyphs) EXPECT_EQ(count_surface_crossings(s.g, mg.contours), 0) << mg.text;
  // The 'I' keeps its spacing: it moves by the 'H''s shift and no more.
  EXPECT_NEAR(mt.glyphs[1].shift, mt.glyphs[0].shift, 1e-12);
  bool named = false;
  for (const auto& w : mt.warnings) named = named || w.find("glyph 'H'") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST(SurfaceFolds, AFlatPlaneNeverShifts) {
  const Spike s(0.0);
  LayoutOptions opt;
  opt.size = 1.0;
  const MappedText mt = layout_text(s.g, s.curve, test::shape("HOB"), opt);
  for (const MappedGlyph& mg : mt.glyphs) EXPECT_EQ(mg.shift, 0.0) << mg.text;
}

}  // namespace
}  // namespace geotext
