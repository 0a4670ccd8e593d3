#include "editor/app/patch_draw_order.h"

namespace geotext::editor {

PatchColor patch_face_color(const TextPatch& patch, size_t face) {
  if (face < patch.face_intersects.size() && patch.face_intersects[face]) return PatchColor::Intersecting;
  if (face < patch.face_is_text.size() && patch.face_is_text[face]) return PatchColor::Text;
  return PatchColor::Surface;
}

PatchDrawOrder patch_draw_order(const TextPatch& patch) {
  PatchDrawOrder order;
  std::array<std::vector<int>, 3> groups;
  for (size_t f = 0; f < patch.faces.size(); ++f)
    groups[static_cast<size_t>(patch_face_color(patch, f))].push_back(static_cast<int>(f));
  order.faces.reserve(patch.faces.size());
  for (size_t c = 0; c < groups.size(); ++c) {
    order.count[c] = static_cast<int>(groups[c].size());
    order.faces.insert(order.faces.end(), groups[c].begin(), groups[c].end());
  }
  return order;
}

}  // namespace geotext::editor
