// Turning a TextPatch into meshes: the output mesh (base minus the replaced faces plus the
// patch) and the text-only solid. This is the final O(mesh) step, an array copy of the base;
// everything before it costs only the size of the text region.
#pragma once

#include <functional>
#include <vector>

#include "core/patch/text_patch.h"
#include "core/mesh/mesh.h"

namespace geotext {

// The output mesh: the base faces not replaced and the patch faces, over the vertices some
// face uses (base vertices no face uses any more, and unused patch vertices, are dropped).
// Order: every kept base face and vertex keeps its base index unless it is among the last
// ones; the slots of replaced faces and dropped vertices are refilled with the last elements
// (mostly patch faces and vertices), so indices are not "base, then patch". text_faces, when
// given, receives one flag per output face (true = text top or wall) in the output's order.
// Cost: a copy of the base's arrays plus the size of the patch. A patch built on another
// mesh throws AssertionError; so does one that cannot be stitched (leaving `out` empty).
Mesh apply_patch(const Mesh& base, const TextPatch& patch, std::vector<bool>* text_faces = nullptr);
// The same, built straight into `out` (cleared first). OpenMesh meshes have no move
// assignment, so a caller keeping the result in a field saves a whole-mesh copy this way.
void apply_patch(const Mesh& base, const TextPatch& patch, Mesh& out,
                 std::vector<bool>* text_faces = nullptr);

// apply_patch in two steps, so that the copy (the O(mesh) part) can run before the patch is
// known, beside its build: copy_base puts the base's arrays into `out` with room for that
// many more vertices and faces (a larger patch only makes the arrays grow once);
// apply_patch_to_copy, given the base's vertices no face uses, ascending (unused_vertices: a pass over
// every vertex, which a caller applying many patches to one base makes once,
// core/project/pipeline.h), then does what apply_patch does to that copy in the size of the
// patch (a text-only patch replaces it). `beside`, when given, is other work of the caller's
// run on another core while the patch is applied (queued behind the deletion of the replaced
// faces, the part of the patch's own work that another core takes), and finished before this
// returns or throws; it must not throw.
void copy_base(const Mesh& base, Mesh& out, size_t more_vertices, size_t more_faces);
std::vector<int> unused_vertices(const Mesh& mesh);
void apply_patch_to_copy(const Mesh& base, const TextPatch& patch, Mesh& out,
                         const std::vector<int>& base_unused, std::vector<bool>* text_faces = nullptr,
                         const std::function<void()>& beside = {});

// The text-only solid of a patch built with text_only = true.
Mesh patch_to_mesh(const TextPatch& patch);
void patch_to_mesh(const TextPatch& patch, Mesh& out);  // into `out`, cleared first

}  // namespace geotext
