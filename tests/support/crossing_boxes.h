// A mesh that is not a valid solid although every face of it is fine: two closed boxes whose
// sides cross. For the checks of the base mesh's own self-intersections.
#pragma once

#include "core/mesh/make_shapes.h"

namespace geotext::test {

// The closed 4 x 4 x 1 box of the pipeline tests (top face z = 0.5, faces first) and a closed
// 0.6 cube centred on its x = 2 side (faces after): the cube's four sides around x cross the
// box's side, well away from the top.
inline Mesh box_with_a_cube_through_its_side(int* box_faces = nullptr) {
  const Mesh box = make_box({.size = {4, 4, 1}, .subdivisions = 8});
  const Mesh cube = make_box({.size = {0.6, 0.6, 0.6}, .subdivisions = 2});
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  for (const Mesh* m : {&box, &cube}) {
    const int first = static_cast<int>(points.size());
    const Vec3 shift = m == &cube ? Vec3(2, 0, 0) : Vec3(0);
    for (auto v : m->vertices()) points.push_back(to_glm(m->point(v)) + shift);
    for (auto f : m->faces()) {
      auto c = face_corners(*m, f);
      triangles.push_back({c[0] + first, c[1] + first, c[2] + first});
    }
  }
  if (box_faces) *box_faces = static_cast<int>(box.n_faces());
  return mesh_from_triangles(points, triangles);
}

}  // namespace geotext::test
