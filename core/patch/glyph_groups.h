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

// Calls touch(face) for every face `contour` meets as group_glyph_contours counts it (faces
// may repeat); `around` is scratch.
template <class Touch>
void for_each_touched_face(const MeshGeometry& geom, const MappedContour& contour,
                           std::vector<int>& around, Touch&& touch) {
  for (const SurfacePoint& p : contour.path.points) {
    if (p.face < 0) continue;
    touch(p.face);
    if (p.kind == SurfacePointKind::Edge && p.element >= 0) {
      const int across = geom.neighbor[p.face][p.element];
      if (across >= 0) touch(across);
    } else if (p.kind == SurfacePointKind::Vertex && p.element >= 0) {
      around.clear();
      vertex_faces(geom, geom.corners[p.face][p.element], around);
      for (int f : around) touch(f);
    }
  }
}

}  // namespace geotext
