// Triangles added to a mesh in one pass where they fill its holes exactly. OpenMesh's
// add_face, face by face, pays for its bookkeeping (a push onto every property array for each
// new face and edge, the boundary re-linking) on every face; a text patch of a few thousand
// faces filling the hole its replaced faces left is the common case of the output's surgery
// and needs none of that (docs/ARCHITECTURE.md, "Glyphs on both cores").
#pragma once

#include <array>
#include <vector>

#include "core/base/index_map.h"
#include "core/mesh/mesh.h"

namespace geotext {

// What the new faces say about themselves, found without the mesh (so it can be worked out
// while the mesh is being readied for them): their vertices numbered locally in order of
// first use, each side's opposite among them and how the sides turn around each vertex.
struct StitchPlan {
  bool usable = false;                    // false: the faces alone rule the one pass out
  IndexMap local_of;                      // mesh vertex -> local number
  std::vector<int> global;                // local number -> mesh vertex
  std::vector<std::array<int, 3>> corners;  // the faces in local numbers
  std::vector<int> twin;       // side 3 f + s -> the new side opposite it, -1: open
  std::vector<int> gaps;       // per local vertex: open sides out of it
  std::vector<int> turn_end;   // open side out of a vertex -> the open side into it its turn ends at
  std::vector<char> closed;    // per local vertex: its new sides close on themselves
};
StitchPlan plan_stitch(const std::vector<std::array<int, 3>>& faces);

// Adds `faces` (corners: vertices of `mesh`) as adding them in order with add_face would:
// the same face and edge numbering, each new edge's first halfedge the way its first face
// runs it, each face's halfedge the one into its first corner. Only done when every side of
// a new face either meets the opposite side of another new face or runs an existing boundary
// halfedge, every boundary loop such a halfedge is on is filled whole, no mesh edge gets a
// third face, and around each vertex the new faces close its gaps in one turn with the kept
// ones (or, at a vertex without faces, close on themselves once). Otherwise returns false and leaves `mesh` as it was: the caller adds the faces one
// by one, where add_face re-links or refuses what this does not decide.
bool stitch_faces(Mesh& mesh, const std::vector<std::array<int, 3>>& faces);
// The same with the faces' plan made beforehand (plan_stitch(faces)).
bool stitch_faces(Mesh& mesh, const std::vector<std::array<int, 3>>& faces, const StitchPlan& plan);

}  // namespace geotext
