// Several text items on one mesh: each item's TextPatch is built on the untouched base, and
// the patches are merged into one. Patches that replace a common base face would each
// retriangulate it differently, so such overlap is refused rather than guessed at.
#pragma once

#include <vector>

#include "core/patch/text_patch.h"

namespace geotext {

// Concatenates the patches (new vertices renumbered, replaced faces united). Throws
// InputError "items[0] and items[2] overlap ..." when two patches replace a common base
// face. All patches must come from the same base (same base_vertex_count). vertex_normals
// and face_kind are carried along when every patch has them, and left empty otherwise.
TextPatch merge_patches(const std::vector<const TextPatch*>& patches);

}  // namespace geotext
