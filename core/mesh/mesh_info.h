// Summary figures of a mesh for `geotext info` and the tests: counts, topology (components,
// boundary loops, closedness, non-manifold elements, genus) and geometry (bbox, area,
// enclosed volume, mean edge length).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/mesh/load_mesh.h"

namespace geotext {

struct MeshInfo {
  int vertices = 0, faces = 0, edges = 0;
  int welded_vertices = 0;        // from the LoadReport (0 without one)
  int dropped_faces = 0;          // from the LoadReport
  int degenerate_faces = 0;       // zero-area faces in the mesh, plus those the loader skipped
  int triangulated_polygons = 0;  // from the LoadReport
  int flipped_faces = 0;          // from the LoadReport
  bool reversed_inside_out = false;  // from the LoadReport
  int isolated_vertices = 0;      // vertices without a face
  int components = 0;             // edge-connected pieces of faces
  int boundary_loops = 0;         // closed chains of boundary edges
  bool closed = false;            // has faces and no boundary edge
  int non_manifold_vertices = 0;  // vertices whose faces form more than one fan
  int non_manifold_edges = 0;     // edges of the input with > 2 faces (OpenMesh holds none)
  int euler_characteristic = 0;   // V - E + F (isolated vertices excluded)
  std::optional<int> genus;       // sum over components of (2 - chi) / 2, when closed
  BBox bbox;
  double area = 0;
  std::optional<double> volume;   // enclosed volume (divergence theorem), when closed
  double mean_edge_length = 0;
  std::vector<std::string> warnings;  // from the LoadReport
};

// All figures of `mesh`; pass the LoadReport to include what the loader repaired.
MeshInfo compute_mesh_info(const Mesh& mesh, const LoadReport* report = nullptr);

}  // namespace geotext
