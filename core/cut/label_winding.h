// Region labelling by the nonzero winding rule (paper §3.3 and Fig. 8: the enclosed faces T_F
// and the boundary vertex pairs V_pair). Crossing a contour piece from its right to its left
// raises the winding number by one; a flood fill over the overlay triangles and the untouched
// faces around them assigns every face its winding. The fill is bounded: a region of
// untouched faces larger than the contours could enclose (isoperimetric bound) is the
// outside (winding 0), so the cost follows the text, never the mesh.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/cut/embed_contours.h"
#include "core/geodesic/mesh_geometry.h"

namespace geotext {

struct LabelOptions {
  // A region of untouched faces whose area exceeds this factor times sum(L_i^2) / (4 pi)
  // over the contour lengths L_i cannot be enclosed by them: it is taken as the outside.
  double outside_area_factor = 2.0;
  // A connected piece of T_F whose mean width (twice its area over its perimeter) is below
  // this is no text: it is the sliver between two outline pieces that cross or run within
  // rounding of each other (a mapped outline's tiny twist). Its two sides would make walls
  // back to back, which no offset can keep apart, so it is left outside, with a warning.
  // Mesh units; 0 keeps every piece.
  double min_piece_width = 0.0;
};

// The text region: the overlay triangles plus the untouched faces the contours enclose.
struct TextRegion {
  std::vector<CutVertex> vertices;           // overlay vertices, then base vertices of enclosed faces
  std::vector<std::array<int, 3>> triangles;  // every face the patch replaces, in region vertices
  std::vector<int> source_face;               // per triangle: the base face it lies in
  std::vector<int> winding;                   // per triangle: winding number
  std::vector<uint8_t> inside;                // per triangle: 1 = in T_F (nonzero winding)
  std::vector<int> contour_of_triangle;       // per T_F triangle: a contour bounding its region, else -1
  std::vector<int> replaced_faces;            // sorted base faces: touched and enclosed
  // Directed edges (u -> v as in the T_F triangle) between T_F and the rest: the side walls.
  std::vector<std::array<int, 2>> boundary_edges;
  std::vector<int> boundary_triangle;         // per boundary edge: its T_F triangle
  std::vector<uint8_t> boundary_has_outer;    // per boundary edge: 1 = a face lies on the other side
  std::vector<int> boundary_vertices;         // V_pair: the region vertices on those edges, unique
  int text_triangle_count = 0;                // |T_F| in region triangles
  int enclosed_base_faces = 0;                // untouched faces inside the text
  int explored_faces = 0;                     // untouched faces the flood fill visited (locality)
  bool winding_consistent = true;             // false: contours do not bound a region (see warnings)
  std::vector<int> inconsistent_contours;     // contours of the regions where it failed, sorted
  bool outside_found = true;                  // false: the outside had to be guessed (text covers most)
  std::vector<std::string> warnings;          // human-readable, name the contour
};

// Labels the overlay. Never throws for inconsistent contours: the result says so. The
// flood over untouched faces walks `geom`'s flat arrays (areas, corners, neighbours) rather
// than the mesh's halfedges; without it, one is built (O(mesh): for tests and one-off calls).
TextRegion label_winding(const Mesh& mesh, const MeshGeometry& geom, const CutOverlay& overlay,
                         const std::vector<const MappedContour*>& contours, const LabelOptions& opt = {});
TextRegion label_winding(const Mesh& mesh, const CutOverlay& overlay,
                         const std::vector<const MappedContour*>& contours,
                         const LabelOptions& opt = {});

}  // namespace geotext
