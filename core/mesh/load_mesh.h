// Loading a triangle mesh from OBJ, PLY (ascii, binary little/big endian), STL (ascii,
// binary), OFF, glTF and GLB. Every format is read into a polygon soup by our own
// bounds-checked parser (tinygltf for glTF), then one builder welds coincident vertices,
// triangulates polygons, makes orientation consistent and builds the OpenMesh mesh;
// whatever it had to repair or drop is counted in the LoadReport, never lost silently.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace geotext {

struct LoadReport {
  int welded_vertices = 0;        // input vertices merged into an earlier one at the same position
  int dropped_faces = 0;          // triangles OpenMesh refused (non-manifold edge or vertex)
  int degenerate_faces = 0;       // zero-area triangles: with a repeated vertex (skipped, no
                                  // area lost) or three distinct collinear vertices (kept)
  int triangulated_polygons = 0;  // input polygons with more than 3 corners
  int flipped_faces = 0;          // faces reversed to agree with their neighbours' orientation
  bool reversed_inside_out = false;  // closed, enclosing a negative volume: every face reversed
  int unreferenced_vertices = 0;  // input vertices no face uses (not in the mesh)
  int non_manifold_edges = 0;     // input edges shared by more than two faces
  std::vector<std::string> warnings;  // human-readable notes on all of the above
};

struct LoadedMesh {
  Mesh mesh;
  LoadReport report;
};

// Loads the mesh at `path`; the format comes from the extension (case-insensitive):
// .obj .ply .stl .off .gltf .glb. Throws IoError naming the file and what is wrong (with
// the line number for text formats) for a missing, unreadable, empty, truncated or
// malformed file, an out-of-range index, a non-finite coordinate, or no faces at all.
LoadedMesh load_mesh(const std::filesystem::path& path);
// The same, read straight into `out` (cleared first; see mesh_from_soup).
LoadReport load_mesh(const std::filesystem::path& path, Mesh& out);

// The extensions load_mesh and save_mesh understand, with the dot, lower case.
const std::vector<std::string>& mesh_extensions();

}  // namespace geotext
