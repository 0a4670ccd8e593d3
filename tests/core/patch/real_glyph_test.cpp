// The real 'B' of the default font, laid out by core/layout on a box plate: emboss and
// engrave add and remove exactly the outline's area times the depth (mirror images).
#include <gtest/gtest.h>

#include "core/patch/apply_patch.h"
#include "core/patch/build_text.h"
#include "core/base/errors.h"
#include "core/font/font.h"
#include "core/font/shape_text.h"
#include "core/layout/layout_text.h"
#include "core/mesh/make_shapes.h"
#include "core/mesh/mesh_info.h"

namespace geotext {
namespace {

TEST(RealGlyph, LetterBOnAPlateAtPlusAndMinusD) {
  GlyphRun run;
  try {
    run = shape_text(load_font(""), "B");
  } catch (const FontError& e) {
    GTEST_SKIP() << "no default font: " << e.what();
  }
  Mesh plate = make_box({{10, 10, 2}, 10});
  MeshGeometry geom = make_mesh_geometry(plate);
  auto at = [&](double x, double y) {
    for (auto f : plate.faces()) {  // the top face's triangle under (x, y)
      auto c = face_corners(plate, f);
      Vec3 a = point(plate, c[0]), b = point(plate, c[1]), d = point(plate, c[2]);
      if (a.z < 0.99 || b.z < 0.99 || d.z < 0.99) continue;
      double det = (b.x - a.x) * (d.y - a.y) - (d.x - a.x) * (b.y - a.y);
      double u = ((x - a.x) * (d.y - a.y) - (d.x - a.x) * (y - a.y)) / det;
      double v = ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / det;
      if (u > 0 && v > 0 && u + v < 1) return classify(geom, SurfacePoint{f.idx(), {1 - u - v, u, v}});
    }
    return SurfacePoint{};
  };
  PlacementCurve curve = make_placement_curve(geom, {at(-2.13, -1.61), at(3.07, -1.58)});
  LayoutOptions lo;
  lo.size = 3.5;
  MappedText text = layout_text(geom, curve, run, lo);
  ASSERT_EQ(text.glyphs.size(), 1u);
  ASSERT_GE(text.glyphs[0].contours.size(), 3u);  // outer outline and two counters
  // Nonzero-rule area of the mapped outlines: on the flat top it is the signed shoelace sum.
  double area = 0;
  for (const auto* c : text.all_contours()) {
    const auto& pts = c->path.points;
    for (size_t i = 0; i < pts.size(); ++i) {
      Vec3 p = position(geom, pts[i]), q = position(geom, pts[(i + 1) % pts.size()]);
      area += 0.5 * (p.x * q.y - q.x * p.y);
    }
  }
  ASSERT_GT(area, 1.0);
  double changes[2];
  int k = 0;
  for (double d : {0.2, -0.2}) {
    BuildOptions opt;
    opt.offset = d;
    BuildReport rep;
    TextPatch patch = build_text(plate, geom, text, opt, &rep);
    EXPECT_NEAR(rep.text_area, area, 1e-9 * area);
    EXPECT_NEAR(rep.volume_change, area * d, 1e-6 * area * std::abs(d));
    EXPECT_TRUE(rep.seamless && rep.manifold && rep.winding_consistent);
    EXPECT_EQ(rep.self_intersections, 0);
    Mesh out = apply_patch(plate, patch);
    MeshInfo info = compute_mesh_info(out);
    EXPECT_TRUE(info.closed);
    EXPECT_EQ(info.non_manifold_vertices, 0);
    changes[k++] = rep.volume_change;
  }
  EXPECT_NEAR(changes[0], -changes[1], 1e-9 * std::abs(changes[0]));
}

}  // namespace
}  // namespace geotext
