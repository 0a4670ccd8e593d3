// Text laid across zero-area and needle faces (tests/core/geodesic/degenerate_meshes.h): the
// grids are flat, so on a straight curve every mapped control point is where the 2D layout
// puts it, no glyph is flagged, and a glyph too tall for the grid is flagged at the boundary.
#include <gtest/gtest.h>

#include <cmath>

#include "core/layout/layout_text.h"
#include "tests/core/geodesic/degenerate_meshes.h"
#include "tests/core/layout/layout_test_util.h"

namespace geotext {
namespace {

using test::Defect;
using test::DegenerateGrid;
using test::make_degenerate_grid;

struct Case {
  const char* name;
  Defect defect;
  double eps;
};
const Case kCases[] = {{"collinear", Defect::Collinear, 0},
                       {"coincident", Defect::Coincident, 0},
                       {"triple", Defect::Triple, 0},
                       {"needle 1e-9", Defect::Needle, 1e-9},
                       {"needle 1e-7", Defect::Needle, 1e-7}};

TEST(LayoutDegenerateFaces, TextAcrossThemIsTheFlatLayout) {
  const GlyphRun run = test::shape("HOH");
  for (const Case& c : kCases) {
    const DegenerateGrid d = make_degenerate_grid(c.defect, 3, c.eps);
    const MeshGeometry g = make_mesh_geometry(d.mesh);
    // Along grid x at y = 0.3: the glyphs stand over the defect's line x = 0.
    const Vec2 origin(-2.0, 0.3);
    const PlacementCurve curve = make_placement_curve(g, test::surface_points(g, {d.at(-2.0, 0.3), d.at(2.0, 0.3)}));
    for (Mapping m : {Mapping::Static, Mapping::Dynamic}) {
      SCOPED_TRACE(std::string(c.name) + (m == Mapping::Static ? " static" : " dynamic"));
      LayoutOptions opt;
      opt.size = 0.9;
      opt.start = 0.8;
      opt.mapping = m;
      const MappedText mt = layout_text(g, curve, run, opt);
      ASSERT_EQ(mt.glyphs.size(), run.glyphs.size());
      bool over_defect = false;
      for (size_t k = 0; k < run.glyphs.size(); ++k) {
        const MappedGlyph& mg = mt.glyphs[k];
        EXPECT_FALSE(mg.hit_boundary || mg.trace_stopped || mg.outline_failed) << "glyph " << k;
        const std::vector<Vec2> em = test::em_control_points(run.glyphs[k]);
        ASSERT_EQ(mg.control_points.size(), em.size());
        for (size_t i = 0; i < em.size(); ++i) {
          const Vec2 flat = origin + Vec2(mg.start_s + em[i].x * mt.scale, em[i].y * mt.scale);
          const Vec3 p = position(g, mg.control_points[i]);
          EXPECT_LT(glm::length(Vec2(glm::dot(p, d.u), glm::dot(p, d.v)) - flat), 1e-8)
              << "glyph " << k << " point " << i;
        }
        for (const MappedContour& mc : mg.contours) {
          test::expect_connected(g, mc.path);
          for (size_t i = 0; i < mc.path.points.size(); ++i) {
            const Vec3 p = position(g, mc.path.points[i]);
            ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
            for (int f : d.defect_faces) over_defect = over_defect || face_contains(g, f, mc.path.points[i]);
          }
        }
      }
      EXPECT_TRUE(over_defect) << "no outline crosses the defect: the test does not test it";
      EXPECT_TRUE(mt.warnings.empty()) << mt.warnings.front();
    }
  }
}

// A glyph taller than the grid above the curve: its traces stop at the boundary, the glyph
// says so and a warning names it (the pipeline then refuses it).
TEST(LayoutDegenerateFaces, GlyphRunningOffTheGridIsFlagged) {
  const GlyphRun run = test::shape("HI");
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.name);
    const DegenerateGrid d = make_degenerate_grid(c.defect, 3, c.eps);
    const MeshGeometry g = make_mesh_geometry(d.mesh);
    const PlacementCurve curve = make_placement_curve(g, test::surface_points(g, {d.at(-2.8, 0.3), d.at(2.8, 0.3)}));
    LayoutOptions opt;
    opt.size = 4.0;  // reaches y = 0.3 + 4 * cap height > 3, the grid's edge
    const MappedText mt = layout_text(g, curve, run, opt);
    ASSERT_GE(mt.glyphs.size(), 1u);
    EXPECT_TRUE(mt.glyphs[0].hit_boundary);
    EXPECT_FALSE(mt.glyphs[0].trace_stopped);
    bool named = false;
    for (const auto& w : mt.warnings) named = named || (w.find("glyph 'H'") != std::string::npos && w.find("boundary") != std::string::npos);
    EXPECT_TRUE(named);
  }
}

}  // namespace
}  // namespace geotext
