// Cutting on a planar grid, where every answer is known: areas, shared edge vertices,
// snapping, winding numbers, overlapping contours, contours along edges and through vertices.
#include "core/cut/embed_contours.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/cut/label_winding.h"
#include "core/mesh/make_shapes.h"
#include "tests/core/cut/contour_fixture.h"

namespace geotext {
namespace {

using test::at_height;
using test::ContourFixture;
using test::polygon_area;

double tri_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * glm::length(glm::cross(b - a, c - a));
}
// Signed area about +z (the plane's normal): positive for a correctly oriented triangle.
double tri_area_z(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * glm::cross(b - a, c - a).z;
}

double text_area(const TextRegion& r) {
  double a = 0;
  for (size_t i = 0; i < r.triangles.size(); ++i)
    if (r.inside[i])
      a += tri_area(r.vertices[r.triangles[i][0]].position, r.vertices[r.triangles[i][1]].position,
                    r.vertices[r.triangles[i][2]].position);
  return a;
}

Mesh grid() { return make_plane({8, 8, 8, 8, 0.0, 1}); }  // unit cells on [-4, 4]^2

TEST(EmbedContours, TouchedFacesAreTiledExactlyAndEdgeVerticesAreShared) {
  Mesh m = grid();
  ContourFixture fx(m);
  std::vector<Vec2> tri = {{-2.3, -1.7}, {2.1, -1.2}, {0.4, 2.6}};
  fx.polygon(at_height(tri, 0));
  CutOverlay ov = embed_contours(m, fx.all());
  ASSERT_GT(ov.stats.faces_cut, 0);
  EXPECT_GT(ov.stats.fast_path_faces, 0);
  std::map<int, double> area;
  std::map<int, std::set<int>> faces_using;
  for (const auto& t : ov.triangles) {
    double a = tri_area_z(ov.vertices[t.v[0]].position, ov.vertices[t.v[1]].position,
                          ov.vertices[t.v[2]].position);
    EXPECT_GT(a, 1e-9) << "sliver or flipped triangle in face " << t.base_face;
    area[t.base_face] += a;
    for (int v : t.v) faces_using[v].insert(t.base_face);
  }
  for (int f : ov.touched_faces) {
    auto c = face_corners(m, OpenMesh::FaceHandle(f));
    EXPECT_NEAR(area[f], tri_area(point(m, c[0]), point(m, c[1]), point(m, c[2])), 1e-12);
  }
  for (size_t v = 0; v < ov.vertices.size(); ++v)
    if (ov.vertices[v].kind == CutVertexKind::Edge) {
      EXPECT_EQ(faces_using[v].size(), 2u) << v;
    }
  TextRegion r = label_winding(m, ov, fx.all());
  EXPECT_TRUE(r.winding_consistent);
  EXPECT_TRUE(r.outside_found);
  EXPECT_NEAR(text_area(r), polygon_area(tri), 1e-12);
  for (size_t i = 0; i < r.triangles.size(); ++i) EXPECT_TRUE(r.winding[i] == 0 || r.winding[i] == 1);
}

TEST(EmbedContours, ReversedContourStillFillsByTheNonzeroRule) {
  Mesh m = grid();
  ContourFixture fx(m);
  std::vector<Vec2> cw = {{-1.3, -1.6}, {-1.1, 2.2}, {1.7, 1.9}, {2.2, -1.4}};
  fx.polygon(at_height(cw, 0), -1);
  CutOverlay ov = embed_contours(m, fx.all());
  TextRegion r = label_winding(m, ov, fx.all());
  EXPECT_NEAR(text_area(r), -polygon_area(cw), 1e-12);
  for (size_t i = 0; i < r.triangles.size(); ++i)
    if (r.inside[i]) {
      EXPECT_EQ(r.winding[i], -1);
    }
}

TEST(EmbedContours, OverlappingContoursUnion) {
  Mesh m = grid();
  ContourFixture fx(m);
  std::vector<Vec2> a = {{-2.2, -1.3}, {0.9, -1.3}, {0.9, 1.4}, {-2.2, 1.4}};
  std::vector<Vec2> b = {{-0.6, -2.1}, {2.3, -2.1}, {2.3, 0.55}, {-0.6, 0.55}};
  fx.polygon(at_height(a, 0));
  fx.polygon(at_height(b, 0), +1, 1);
  CutOverlay ov = embed_contours(m, fx.all());
  EXPECT_EQ(ov.stats.crossing_points, 2);
  EXPECT_GT(ov.stats.cdt_faces, 0);
  TextRegion r = label_winding(m, ov, fx.all());
  double overlap = (0.9 - -0.6) * (0.55 - -1.3);
  EXPECT_NEAR(text_area(r), polygon_area(a) + polygon_area(b) - overlap, 1e-12);
  int max_w = 0;
  for (int w : r.winding) max_w = std::max(max_w, w);
  EXPECT_EQ(max_w, 2);
}

TEST(EmbedContours, PointsWithinToleranceSnapToVerticesAndEdges) {
  Mesh m = grid();
  ContourFixture fx(m);
  // Corner 1 sits 1e-9 from grid vertex (1, -1); corner 2 1e-9 off the grid line x = 2.
  fx.polygon(at_height({{-1.5, -1.5}, {1.0 + 1e-9, -1.0}, {2.0 - 1e-9, 1.5}}, 0));
  CutOverlay ov = embed_contours(m, fx.all());
  EXPECT_GE(ov.stats.snapped_to_vertex, 1);
  const int corner = [&] {
    for (auto v : m.vertices())
      if (glm::length(to_glm(m.point(v)) - Vec3(1, -1, 0)) < 1e-12) return v.idx();
    return -1;
  }();
  ASSERT_GE(corner, 0);
  EXPECT_TRUE(ov.vertex_of_base.contains(corner));
  for (const auto& t : ov.triangles)
    EXPECT_GT(tri_area_z(ov.vertices[t.v[0]].position, ov.vertices[t.v[1]].position,
                         ov.vertices[t.v[2]].position), 1e-6);
}

TEST(EmbedContours, ContourAlongGridEdgesCutsNothingAndEnclosesWholeFaces) {
  Mesh m = grid();
  ContourFixture fx(m);
  fx.polygon(at_height({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, 0));
  CutOverlay ov = embed_contours(m, fx.all());
  EXPECT_EQ(ov.stats.faces_cut, 0);
  EXPECT_GE(ov.segments.size(), 8u);
  TextRegion r = label_winding(m, ov, fx.all());
  EXPECT_EQ(r.enclosed_base_faces, 8);
  EXPECT_EQ(r.text_triangle_count, 8);
  EXPECT_NEAR(text_area(r), 4.0, 1e-12);
  EXPECT_EQ(r.boundary_vertices.size(), 8u);
}

TEST(EmbedContours, DiamondThroughGridVertices) {
  Mesh m = grid();
  ContourFixture fx(m);
  std::vector<Vec2> diamond = {{0, -2}, {2, 0}, {0, 2}, {-2, 0}};
  fx.polygon(at_height(diamond, 0));
  CutOverlay ov = embed_contours(m, fx.all());
  TextRegion r = label_winding(m, ov, fx.all());
  EXPECT_TRUE(r.winding_consistent);
  EXPECT_NEAR(text_area(r), polygon_area(diamond), 1e-12);
}

// The flood fill stays near the text: on a 180k-face plane it visits what a few disks of the
// isoperimetric bound hold (about 250 faces each here), not the mesh.
TEST(LabelWinding, FloodFillIsBoundedByTheText) {
  Mesh m = make_plane({150, 150, 300, 300, 0.0, 1});
  ContourFixture fx(m);
  fx.polygon(at_height({{-1.3, -1.6}, {2.2, -1.4}, {1.7, 1.9}, {-1.1, 2.2}}, 0));
  CutOverlay ov = embed_contours(m, fx.all());
  TextRegion r = label_winding(m, ov, fx.all());
  EXPECT_TRUE(r.outside_found);
  EXPECT_GT(r.enclosed_base_faces, 0);
  EXPECT_LT(r.explored_faces, 1500) << "of " << m.n_faces();
}

// A line of glyphs: the outside along it is one region, met by a flood from each glyph in
// turn. A flood that joins the part already found to reach past the bound stops there, so
// the line costs a few of the bound's disks, not one per glyph.
TEST(LabelWinding, FloodsStopWhereTheyJoinTheOutside) {
  Mesh m = make_plane({150, 150, 300, 300, 0.0, 1});
  ContourFixture fx(m);
  for (int k = 0; k < 12; ++k) {
    const double x = -60 + 10.0 * k;
    fx.polygon(at_height({{x, -2.1}, {x + 4.3, -2.1}, {x + 4.3, 2.2}, {x, 2.2}}, 0));
  }
  CutOverlay ov = embed_contours(m, fx.all());
  TextRegion r = label_winding(m, ov, fx.all());
  EXPECT_TRUE(r.winding_consistent);
  EXPECT_TRUE(r.outside_found);
  EXPECT_EQ(r.enclosed_base_faces, 12 * 128);  // 8 by 8 cells of two faces in each glyph
  EXPECT_LT(r.explored_faces, 15000) << "of " << m.n_faces();  // a flood per glyph: 34,000
}

TEST(LabelWinding, SliverPiecesThinnerThanTheMinimumWidthAreLeftOut) {
  Mesh m = grid();
  std::vector<Vec2> square = {{-2.2, -1.3}, {0.9, -1.3}, {0.9, 1.4}, {-2.2, 1.4}};
  const double w = 2e-5;  // a strip of this width: its mean width 2A/P is w / (1 + w / 2)
  std::vector<Vec2> strip = {{1.2, 0.3}, {3.2, 0.3}, {3.2, 0.3 + w}, {1.2, 0.3 + w}};
  for (double min_width : {0.0, 1e-3}) {
    ContourFixture fx(m);
    fx.polygon(at_height(square, 0));
    fx.polygon(at_height(strip, 0), +1, 1);
    CutOverlay ov = embed_contours(m, fx.all());
    LabelOptions lo;
    lo.min_piece_width = min_width;
    TextRegion r = label_winding(m, ov, fx.all(), lo);
    if (min_width == 0) {
      EXPECT_NEAR(text_area(r), polygon_area(square) + polygon_area(strip), 1e-12);
      EXPECT_TRUE(r.warnings.empty());
      continue;
    }
    EXPECT_NEAR(text_area(r), polygon_area(square), 1e-12);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("glyph 1"), std::string::npos) << r.warnings[0];
    int inside = 0;
    for (size_t i = 0; i < r.triangles.size(); ++i) inside += r.inside[i];
    EXPECT_EQ(inside, r.text_triangle_count);
    for (const auto& e : r.boundary_edges)  // no wall along the strip
      for (int v : e) EXPECT_LT(r.vertices[v].position.x, 1.0);
  }
}

TEST(LabelWinding, NeedleSpikesThinnerThanTheMinimumWidthArePeeledOff) {
  Mesh m = grid();
  const double w = 2e-5;  // the needle's opening at the square's side
  // A square whose right side runs out to a tip 2.3 units away and straight back.
  std::vector<Vec2> spiked = {{-2.2, -1.3}, {0.9, -1.3}, {0.9, 0.3}, {3.2, 0.3 + w / 2},
                              {0.9, 0.3 + w}, {0.9, 1.4}, {-2.2, 1.4}};
  std::vector<Vec2> square = {{-2.2, -1.3}, {0.9, -1.3}, {0.9, 1.4}, {-2.2, 1.4}};
  for (double min_width : {0.0, 1e-3}) {
    ContourFixture fx(m);
    fx.polygon(at_height(spiked, 0));
    CutOverlay ov = embed_contours(m, fx.all());
    LabelOptions lo;
    lo.min_piece_width = min_width;
    TextRegion r = label_winding(m, ov, fx.all(), lo);
    double right = -1e300;  // the text's extent in x
    for (size_t i = 0; i < r.triangles.size(); ++i)
      if (r.inside[i])
        for (int v : r.triangles[i]) right = std::max(right, r.vertices[v].position.x);
    if (min_width == 0) {
      EXPECT_NEAR(text_area(r), polygon_area(spiked), 1e-12);
      EXPECT_NEAR(right, 3.2, 1e-12);
      continue;
    }
    EXPECT_NEAR(text_area(r), polygon_area(square), 1e-4);  // the needle's area is 2.3e-5
    EXPECT_NEAR(right, 0.9, 1e-12);
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings[0].find("needle"), std::string::npos) << r.warnings[0];
  }
}

TEST(EmbedContours, ContourPointsOffTheMeshAreInputErrors) {
  Mesh m = grid();
  MappedContour c;
  c.glyph = 3;
  c.path.closed = true;
  c.path.points = {{0, {1, 0, 0}}, {999999, {1, 0, 0}}, {1, {0, 1, 0}}};
  EXPECT_THROW(embed_contours(m, {&c}), InputError);
  c.path.points[1] = {0, {std::nan(""), 0.5, 0.5}};
  EXPECT_THROW(embed_contours(m, {&c}), InputError);
  // Two points that share no face.
  c.path.points = {{0, {0.4, 0.3, 0.3}}, {100, {0.3, 0.3, 0.4}}, {0, {0.3, 0.4, 0.3}}};
  EXPECT_THROW(embed_contours(m, {&c}), InputError);
}

// A loop around the tube of a torus bounds nothing: the winding cannot be consistent, and
// the labelling says so instead of guessing.
TEST(LabelWinding, NonContractibleLoopIsReportedNotGuessed) {
  Mesh torus = make_torus({2.0, 0.5, 48, 24});
  ContourFixture fx(torus);
  std::vector<Vec3> loop;
  for (int k = 0; k < 8; ++k) {
    double a = 2 * M_PI * k / 8 + 0.1;
    loop.push_back({2.0 + 0.5 * std::cos(a), 0.05, 0.5 * std::sin(a)});
  }
  fx.polygon(loop);
  CutOverlay ov = embed_contours(torus, fx.all());
  TextRegion r = label_winding(torus, ov, fx.all());
  EXPECT_FALSE(r.winding_consistent);
  EXPECT_EQ(r.inconsistent_contours, std::vector<int>{0});
  EXPECT_FALSE(r.warnings.empty());
}

}  // namespace
}  // namespace geotext
