// A thin plate (a box 3 x 2 x kPlateThickness, top face at z = +kPlateThickness / 2) and a
// text item on its top face: engraving deeper than the plate is thick goes through its
// bottom, so the exact check must fail, and the largest valid engraving is the thickness.
#pragma once

#include <memory>

#include "core/mesh/make_shapes.h"
#include "core/project/pipeline.h"
#include "editor/app/commands.h"

namespace geotext::editor::test {

inline constexpr double kPlateThickness = 0.1;

inline std::shared_ptr<const PipelineMesh> thin_plate_ptr() {
  static auto m =
      make_pipeline_mesh(make_box({.size = {3.0, 2.0, kPlateThickness}, .subdivisions = 24}));
  return m;
}
inline const PipelineMesh& thin_plate() { return *thin_plate_ptr(); }

// "HI" 0.4 high along the x axis on the top face, offset `offset`. Vertex normals: +z on
// the whole flat top, so the engraving goes straight down (the smooth field would lean
// toward the plate's sides near its rim).
inline ProjectItem plate_item(double offset) {
  ProjectItem it = default_item(thin_plate().geometry.bbox.diagonal());
  it.text = "HI";
  it.size = 0.4;
  it.align = Align::Center;
  it.offset = offset;
  it.normal_mode = OffsetNormals::Vertex;
  for (double x : {-0.6, 0.0, 0.6}) {
    ProjectCurvePoint p;
    p.position = {x, -0.1, kPlateThickness / 2};  // snapped by the pipeline
    it.curve.push_back(p);
  }
  return it;
}

}  // namespace geotext::editor::test
