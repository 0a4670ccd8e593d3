// The offset of a cut text region (paper §3.3, "text generation"): what every offset of one
// cut shares (prepare), a field of offset directions (make_directions, among the fields
// OffsetNormals chooses from: fields_for) and the patch for an offset along it (make_patch).
// build_text (core/patch/build_text.h) picks the field by the exact check.
#pragma once

#include <map>
#include <unordered_map>
#include <vector>

#include "core/patch/build_text.h"

namespace geotext::offset_patch {

// What every offset of the same cut shares: the fans and pieces of T_F, each triangle's
// glyph and the base surface's normal at each region vertex.
struct Prepared {
  const TextRegion* region = nullptr;
  std::vector<int> fan;           // per corner 3 tri + k of a T_F triangle: its fan class
  std::vector<int> piece;         // per triangle: its connected piece of T_F
  std::vector<int> glyph;         // per triangle: glyph of a T_F triangle, else -1
  std::vector<Vec3> surface;      // per region vertex: unit base surface normal
  // Per fan class at a pinch (a vertex where T_F touches itself, so that its fans get
  // separate copies): a small step from the vertex into that fan. Coincident copies would
  // touch, which is an intersection of the solid; stepped apart, each fan's walls meet the
  // others only at the shared surface vertex.
  std::unordered_map<int, Vec3> pinch_step;
};
Prepared prepare(const Mesh& mesh, const MeshGeometry& geom, const TextRegion& region,
                 const std::vector<const MappedContour*>& contours);

// One way of choosing offset directions (OffsetNormals, with Smooth's fallbacks).
struct Field {
  OffsetNormals mode = OffsetNormals::Vertex;
  double radius_factor = 0;  // Smooth: times |d|
  const char* name = "vertex";
};

// Offset direction per region vertex (Vertex, Smooth) or per piece of T_F (GlyphAverage).
struct Directions {
  std::vector<Vec3> at_vertex;
  std::unordered_map<int, Vec3> at_piece;
  bool per_piece = false;
};

Directions make_directions(const Mesh& mesh, const MeshGeometry& geom, const Prepared& p,
                           const Field& field, double d);
// Corners of offset faces of T_F that would turn over take their mean direction, for a few
// rounds (see make_directions).
void relax_folds(const Prepared& p, Directions& dir, double d);

// Per piece of T_F (indexed by its representative triangle, Prepared::piece) the directions
// it is offset along.
using PieceDirections = std::vector<const Directions*>;
PieceDirections every_piece(const Prepared& p, const Directions& dir);

// A patch made along some directions, and what the choice between fields needs of it.
struct Built {
  TextPatch patch;
  std::vector<int> face_piece;  // per patch face: its piece of T_F (walls: the piece they bound), -1 surface
  int folded_faces = 0;
  std::map<int, int> folded_by_glyph;
  int wall_faces = 0;
  double text_area = 0;
  std::vector<int> source;  // per patch vertex (patch.vertices): its region vertex
};

Built make_patch(const Mesh& mesh, const Prepared& p, const PieceDirections& dirs, double d,
                 bool text_only);

// The fields tried in order for a mode: Smooth falls back to a wider radius, then the average.
std::vector<Field> fields_for(OffsetNormals mode, double smooth_radius, double d);

}  // namespace geotext::offset_patch
