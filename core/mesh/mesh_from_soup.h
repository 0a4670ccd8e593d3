// Turns a reader's polygon soup into the Mesh, repairing what can be repaired and counting
// it all in the LoadReport: exact-position welding of coincident vertices (so seams and
// per-face STL vertices do not split the surface), ear-clipping triangulation, consistent
// orientation per connected piece, and faces OpenMesh refuses (non-manifold) counted as dropped.
#pragma once

#include <string>

#include "core/mesh/load_mesh.h"
#include "core/mesh/polygon_soup.h"

namespace geotext {

// `source` names the file in error messages. Throws IoError for an index out of range, a
// non-finite coordinate, or when no face survives.
LoadedMesh mesh_from_soup(const PolygonSoup& soup, const std::string& source);
// The same, built straight into `out` (cleared first): OpenMesh meshes have no move
// constructor, so a caller keeping the mesh in a field saves a whole-mesh copy this way.
LoadReport mesh_from_soup(const PolygonSoup& soup, const std::string& source, Mesh& out);

}  // namespace geotext
