// Cutting outlines into zero-area and needle faces (tests/core/geodesic/degenerate_meshes.h):
// the grids are flat, so the text region of a polygon is exactly the polygon's area, and every
// overlay position must be finite (a degenerate face has no chart of its own to cut in).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

#include "core/cut/embed_contours.h"
#include "core/cut/label_winding.h"
#include "core/geodesic/shortest_path.h"
#include "tests/core/cut/contour_fixture.h"
#include "tests/core/geodesic/degenerate_meshes.h"
#include "tests/core/geodesic/geodesic_test_util.h"

namespace geotext {
namespace {

using test::Defect;
using test::DegenerateGrid;
using test::make_degenerate_grid;

double tri_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * glm::length(glm::cross(b - a, c - a));
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A closed outline through grid points, joined by shortest paths (straight on the plane), as
// layout joins mapped control points.
std::unique_ptr<MappedContour> outline(const MeshGeometry& g, const DegenerateGrid& d,
                                       const std::vector<Vec2>& corners) {
  auto c = std::make_unique<MappedContour>();
  c->glyph = 0;
  c->path.closed = true;
  std::vector<SurfacePoint> pts;
  for (const Vec2& p : corners) pts.push_back(test::locate(g, d.at(p.x, p.y)));
  for (size_t i = 0; i < pts.size(); ++i) {
    const PathResult r = shortest_path(g, pts[i], pts[(i + 1) % pts.size()]);
    EXPECT_TRUE(r.ok) << r.failure;
    c->path.points.insert(c->path.points.end(), r.path.points.begin(), r.path.points.end() - 1);
  }
  return c;
}

struct Case {
  const char* name;
  Defect defect;
  double eps;       // needle size
  double area_tol;  // the cut snaps points within 1e-6 of an edge onto it (CutOptions), so a
                    // needle's corner that near the outline moves it by up to its size
};
const Case kCases[] = {{"collinear", Defect::Collinear, 0, 1e-9},
                       {"coincident", Defect::Coincident, 0, 1e-9},
                       {"triple", Defect::Triple, 0, 1e-9},
                       {"needle 1e-9", Defect::Needle, 1e-9, 1e-8},
                       {"needle 1e-7", Defect::Needle, 1e-7, 1e-6}};

// Polygons over the defect (counter-clockwise, grid coordinates): a box whose sides cross the
// degenerate faces, a triangle with a side along their line x = 0 (through A and M), a band
// crossing the face (B, A, M) twice (two chords in one face: the constrained triangulation,
// not the single-chord path), and a triangle with a corner on A itself.
const std::vector<std::vector<Vec2>> kPolygons = {
    {{-0.6, -0.45}, {0.45, -0.45}, {0.45, 0.55}, {-0.6, 0.55}},
    {{0.0, -0.7}, {0.8, 0.2}, {0.0, 0.9}},
    {{-0.5, 0.15}, {0.5, 0.15}, {0.5, 0.35}, {-0.5, 0.35}},
    {{0.0, 0.0}, {0.7, -0.3}, {0.5, 0.6}},
};

TEST(CutDegenerateFaces, OverlayIsFiniteAndTilesEveryTouchedFace) {
  for (const Case& c : kCases) {
    for (size_t k = 0; k < kPolygons.size(); ++k) {
      SCOPED_TRACE(std::string(c.name) + " polygon " + std::to_string(k));
      const DegenerateGrid d = make_degenerate_grid(c.defect, 3, c.eps);
      const MeshGeometry g = make_mesh_geometry(d.mesh);
      const auto contour = outline(g, d, kPolygons[k]);
      const std::vector<const MappedContour*> contours{contour.get()};
      const CutOverlay ov = embed_contours(d.mesh, contours);
      for (const CutVertex& v : ov.vertices) {
        EXPECT_TRUE(finite(v.position));
        EXPECT_TRUE(finite(v.bary));
        EXPECT_TRUE(std::isfinite(v.t));
      }
      // The touched faces include the defect's faces the outline crosses.
      int defect_touched = 0;
      for (int f : d.defect_faces)
        defect_touched += std::binary_search(ov.touched_faces.begin(), ov.touched_faces.end(), f);
      if (k < 3) {
        EXPECT_GT(defect_touched, 0) << "the outline misses the defect";
      }
      std::map<int, double> area;
      for (const CutTriangle& t : ov.triangles) {
        const Vec3 &a = ov.vertices[t.v[0]].position, &b = ov.vertices[t.v[1]].position,
                   &e = ov.vertices[t.v[2]].position;
        ASSERT_TRUE(finite(a) && finite(b) && finite(e));
        // Oriented like the base face: never against the plane's normal.
        EXPECT_GT(glm::dot(glm::cross(b - a, e - a), d.normal()), -1e-15);
        area[t.base_face] += tri_area(a, b, e);
      }
      for (int f : ov.touched_faces) {
        const auto& fc = g.corners[f];
        EXPECT_NEAR(area[f], tri_area(g.positions[fc[0]], g.positions[fc[1]], g.positions[fc[2]]), 1e-12)
            << "face " << f;
      }
    }
  }
}

TEST(CutDegenerateFaces, TextRegionHasThePolygonsArea) {
  for (const Case& c : kCases) {
    for (size_t k = 0; k < kPolygons.size(); ++k) {
      SCOPED_TRACE(std::string(c.name) + " polygon " + std::to_string(k));
      const DegenerateGrid d = make_degenerate_grid(c.defect, 3, c.eps);
      const MeshGeometry g = make_mesh_geometry(d.mesh);
      const auto contour = outline(g, d, kPolygons[k]);
      const std::vector<const MappedContour*> contours{contour.get()};
      const CutOverlay ov = embed_contours(d.mesh, contours);
      const TextRegion r = label_winding(d.mesh, ov, contours);
      EXPECT_TRUE(r.winding_consistent);
      EXPECT_TRUE(r.outside_found);
      double text = 0.0;
      for (size_t i = 0; i < r.triangles.size(); ++i) {
        const Vec3 &a = r.vertices[r.triangles[i][0]].position, &b = r.vertices[r.triangles[i][1]].position,
                   &e = r.vertices[r.triangles[i][2]].position;
        ASSERT_TRUE(finite(a) && finite(b) && finite(e));
        if (r.inside[i]) {
          EXPECT_EQ(r.winding[i], 1);
          text += tri_area(a, b, e);
        }
      }
      EXPECT_NEAR(text, test::polygon_area(kPolygons[k]), c.area_tol);
      EXPECT_FALSE(r.boundary_edges.empty());
    }
  }
}

}  // namespace
}  // namespace geotext
