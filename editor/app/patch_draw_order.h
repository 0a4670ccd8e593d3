// The order and colours in which the viewer draws a text patch (GL-free, so it is tested
// without a window): faces in an intersecting pair of the exact output check
// (TextPatch::face_intersects) first, in the warning colour, so the user sees where the
// solid intersects; then the other text faces; then the surface around the text.
#pragma once

#include <array>
#include <vector>

#include "core/patch/text_patch.h"

namespace geotext::editor {

enum class PatchColor { Intersecting = 0, Text = 1, Surface = 2 };

struct PatchDrawOrder {
  std::vector<int> faces;     // every patch face once, grouped by colour in enum order
  std::array<int, 3> count{};  // faces per colour (PatchColor as index)
};

PatchColor patch_face_color(const TextPatch& patch, size_t face);
PatchDrawOrder patch_draw_order(const TextPatch& patch);

}  // namespace geotext::editor
