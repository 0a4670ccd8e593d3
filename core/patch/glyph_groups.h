// Glyphs that can be built apart (docs/ARCHITECTURE.md, "Glyphs on both cores"): contours
// are grouped so that no two groups' outlines touch a common face of the mesh. Two glyphs
// whose outlines pass through one face must share one cut of it; the faces a glyph replaces
// without cutting them (those it encloses) are compared after the build.
#pragma once

#include <vector>

#include "core/geodesic/mesh_geometry.h"
#include "core/layout/mapped_text.h"

namespace geotext {

// Groups of indices into `contours`: a glyph's contours (same MappedContour::glyph; every
// contour without a glyph, glyph < 0, in one group) stay together, and groups whose outlines
// meet a common face (a point's own face, both faces of the edge it lies on, every face
// around the vertex it is on) are joined. Groups are ordered by their first contour, each
// group's contours in the given order: the grouping depends on the geometry alone.
std::vector<std::vector<int>> group_glyph_contours(const MeshGeometry& geom,
                                                   const std::vector<const MappedContour*>& contours);

}  // namespace geotext
