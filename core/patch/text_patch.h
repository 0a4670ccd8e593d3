// The result of building text: an overlay on the untouched base mesh (docs/ARCHITECTURE.md,
// "The data"). It names the base faces it replaces and brings new vertices and faces;
// applying it gives the output mesh, and the editor draws base-minus-replaced plus the
// patch, so a live update costs the size of the text region, not of the model.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/base/types.h"
#include "core/geodesic/crease_normals.h"

namespace geotext {

// What a patch face is, for shading: surface and tops are smooth pieces of (a copy of) the
// base surface; walls meet them at a crease and shade with their own face normal.
enum class PatchFaceKind : uint8_t {
  Surface = 0,  // base surface around (or, imprinted, under) the text: not text
  Top = 1,      // text face with the base's orientation: the top of an embossing, the floor of
                // an engraving, the imprinted text, the outer side of a text-only solid
  Wall = 2,     // side wall between the surface and the offset copy
  Bottom = 3,   // text-only solid: the reversed copy on the other side of the solid
};

struct TextPatch {
  int base_vertex_count = 0;               // vertex count of the base mesh it was built on
  std::vector<int> replaced_faces;         // base face indices removed by the patch (sorted)
  // New vertices. A patch vertex index v < base_vertex_count is base vertex v; otherwise it
  // is vertices[v - base_vertex_count].
  std::vector<Vec3> vertices;
  // Unit shading normal, one per vertices[i] (or empty for a patch made by hand): the base
  // surface's normal interpolated at a cut vertex, the normal of its source for an offset
  // copy (the top is the surface moved along its normals, or translated, GlyphAverage, and
  // either way keeps them), negated on a text-only solid's bottom. Base vertices use the
  // base mesh's own vertex normals. Wall faces ignore these: they shade flat.
  std::vector<Vec3> vertex_normals;
  std::vector<std::array<int, 3>> faces;   // in patch vertex indices, oriented like the base
  std::vector<uint8_t> face_is_text;       // per patch face: 1 = text (top or wall), 0 = base surface
  std::vector<PatchFaceKind> face_kind;    // per patch face (or empty for a patch made by hand)
  std::vector<int> face_glyph;             // per patch face: the glyph (MappedContour::glyph) it
                                           // belongs to, -1 for the surface around the text
                                           // (or empty for a patch made by hand)
  std::vector<uint8_t> face_intersects;    // per patch face: 1 = in an intersecting pair of the
                                           // exact output check (empty = none or unchecked)
  bool text_only = false;                  // true: faces form a separate watertight text solid
                                           // (replaced_faces empty, no base vertices referenced)
};

// Shading normals for drawing a patch: three per face (corner k of face f at 3 f + k), unit
// length. Surface and top corners take the smooth normal of their vertex (base_normals for
// base vertices, patch.vertex_normals for new ones), so they shade exactly like the base;
// wall corners take the wall's face normal, a crease at the top edge. A patch without
// vertex_normals / face_kind (made by hand) falls back to face normals for new vertices and
// for text faces. base_positions / base_normals are the base mesh's (MeshGeometry's).
// With `crease` (the base's crease normals, core/geodesic/crease_normals.h) sharp edges
// stay sharp across the patch too: a corner at a base vertex takes, of that vertex's
// classes, the normal closest to its face's, and any corner whose normal is further than the
// crease angle from its face's normal shades with the face's.
std::vector<Vec3> patch_corner_normals(const TextPatch& patch, const std::vector<Vec3>& base_positions,
                                       const std::vector<Vec3>& base_normals,
                                       const CreaseNormals* crease = nullptr);

}  // namespace geotext
