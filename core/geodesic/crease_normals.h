// Shading normals that keep sharp edges sharp (docs/ARCHITECTURE.md, "The data"): the
// vertex normals average across every edge, so a CAD part's 90-degree edges shade as if
// rounded. Here each face corner averages only the faces around its vertex that it reaches
// without crossing an edge whose dihedral angle exceeds the crease angle: the corners of a
// vertex fall into classes (one per smooth fan between creases), each with its own normal.
// A smooth scan, whose edges all bend less than the crease angle, keeps one class per vertex
// and the plain vertex normal.
#pragma once

#include <vector>

#include "core/geodesic/mesh_geometry.h"

namespace geotext {

struct CreaseNormals {
  double crease_degrees = 180;
  std::vector<int> corner_class;   // per face corner (3 f + k): its class
  std::vector<Vec3> class_normal;  // per class: unit, angle-weighted over its faces
  std::vector<int> class_vertex;   // per class: the vertex
  std::vector<int> vertex_first;   // per vertex + 1: its classes are
                                   // class_of_vertex[vertex_first[v] .. vertex_first[v + 1])
  std::vector<int> class_of_vertex;
  const Vec3& at(int face, int k) const { return class_normal[corner_class[3 * face + k]]; }
};

// Classes and normals for `crease_degrees` in [0, 180]: 180 (or more) joins every fan (the
// vertex normals), 0 splits every edge that is not exactly flat. Degenerate faces take no
// weight; a class of them alone takes the vertex normal.
CreaseNormals crease_normals(const MeshGeometry& geom, double crease_degrees);

}  // namespace geotext
