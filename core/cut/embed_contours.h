// Embeds closed surface polylines into a mesh as an overlay, without touching the mesh
// (paper §3.3, "text generation": the outline is inserted into the faces it crosses).
// Every contour point becomes an overlay vertex keyed by what it lies on: a base vertex, a
// base edge at parameter t (shared by both faces of the edge), or a face interior. Points
// within a small length tolerance of a vertex or edge snap to it, so no slivers appear.
// Each face the contours touch is retriangulated with its constraint segments: a fast path
// for a single chord, CGAL's constrained Delaunay triangulation for everything else. A face
// of (nearly) zero area, which has no plane of its own, is triangulated in its barycentric
// parameter triangle: the same connectivity, every position finite (zero-area triangles).
#pragma once

#include <array>
#include <vector>

#include "core/base/index_map.h"
#include "core/base/types.h"
#include "core/layout/mapped_text.h"
#include "core/mesh/mesh.h"

namespace geotext {

struct CutOptions {
  // Snap distance, relative to the longest edge of the face a point is given in. Larger than
  // kSnapRelativeTolerance on purpose: points that close to a vertex or edge would give
  // needle triangles, and moving them by 1e-6 of an edge is invisible.
  double snap_relative = 1e-6;
};

enum class CutVertexKind { Vertex, Edge, Face };

struct CutVertex {
  CutVertexKind kind = CutVertexKind::Face;
  int base_vertex = -1;  // Vertex: the base vertex index
  int edge = -1;         // Edge: base edge index
  double t = 0;          // Edge: fraction from from_vertex(halfedge(edge, 0)) to its to_vertex
  int face = -1;         // Face: base face index
  Vec3 bary{0.0};        // Face: barycentrics in face_corners() order
  Vec3 position{0.0};    // world position
};

struct CutTriangle {
  std::array<int, 3> v{};  // overlay vertex indices, oriented like the base face
  int base_face = -1;      // the base face this triangle is part of
};

// A directed piece of a contour between two overlay vertices; the text lies on its left
// (seen from outside, conventions.h) when the contour's winding is +1.
struct CutSegment {
  int a = -1, b = -1;
  int contour = -1;  // index into the contour list given to embed_contours
};

struct CutStats {
  int contour_points = 0;      // contour points read
  int snapped_to_vertex = 0;   // points that ended on a base vertex
  int snapped_to_edge = 0;     // points that ended on a base edge
  int faces_cut = 0;           // base faces retriangulated
  int fast_path_faces = 0;     // of which by the single-chord fast path
  int cdt_faces = 0;           // of which by the constrained Delaunay triangulation
  int crossing_points = 0;     // new vertices where contours cross inside a face
};

struct CutOverlay {
  std::vector<CutVertex> vertices;
  std::vector<int> touched_faces;       // sorted base faces replaced by `triangles`
  std::vector<CutTriangle> triangles;   // the retriangulated touched faces
  std::vector<CutSegment> segments;     // every contour piece, including pieces on base edges
  IndexMap vertex_of_base;  // base vertex -> overlay vertex, where one exists
  int contour_count = 0;
  CutStats stats;
};

// Embeds the contours. A pair of consecutive points that share no face, or a point that is
// not on its face (bad face index, NaN barycentrics), throws InputError naming the glyph.
CutOverlay embed_contours(const Mesh& mesh, const std::vector<const MappedContour*>& contours,
                          const CutOptions& opt = {});

// The vertex for base vertex v in `vertices`, appending it (and recording it in
// `vertex_of_base`) if needed.
int vertex_of_base(IndexMap& vertex_of_base, std::vector<CutVertex>& vertices,
                   const Mesh& mesh, int v);
// The overlay vertex for base vertex v, creating it if needed.
inline int overlay_vertex_of_base(CutOverlay& overlay, const Mesh& mesh, int v) {
  return vertex_of_base(overlay.vertex_of_base, overlay.vertices, mesh, v);
}

}  // namespace geotext
