// A mesh's faces as corner triples, in face order: the input of the bulk builders
// (core/mesh/build_connectivity.h, core/mesh/pair_edges.h) in their tests.
#pragma once

#include <array>
#include <vector>

#include "core/mesh/mesh.h"

namespace geotext::test {

inline std::vector<std::array<int, 3>> triangles_of(const Mesh& m) {
  std::vector<std::array<int, 3>> t;
  t.reserve(m.n_faces());
  for (auto f : m.faces()) t.push_back(face_corners(m, f));
  return t;
}

}  // namespace geotext::test
