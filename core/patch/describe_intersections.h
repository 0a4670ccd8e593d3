// Intersections of a built patch in words: which glyph, what it collides with, and what to
// change (the refusal message of an invalid solid; docs/ARCHITECTURE.md, "Output checks").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geodesic/mesh_geometry.h"
#include "core/layout/mapped_text.h"
#include "core/patch/build_text.h"
#include "core/patch/check_patch.h"

namespace geotext {


// The pairs grouped by glyph and by what the glyph meets: the same glyph ("itself"), another
// glyph, a kept base face facing away from the glyph ("the far side of a thin part") or
// towards it ("a nearby surface"), or a degenerate triangle. Sorted by glyph, then `with`.
std::vector<GlyphCollision> describe_intersections(const Mesh& base, const MeshGeometry& geom,
                                                   const TextPatch& patch,
                                                   const std::vector<PatchIntersection>& pairs,
                                                   const MappedText* text = nullptr);

// One sentence for the user: the glyphs and what each collides with, the pair count, and the
// largest valid offset of the same sign when it was searched.
std::string intersection_message(const std::vector<GlyphCollision>& collisions,
                                 const MappedText* text, double offset,
                                 std::optional<double> max_valid_offset);

}  // namespace geotext
