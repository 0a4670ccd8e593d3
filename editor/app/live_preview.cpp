#include "editor/app/live_preview.h"

namespace geotext::editor {

FrontOptions preview_front_options() {
  FrontOptions o;
  o.shape.allow_missing = true;
  o.short_curve_is_empty = true;
  return o;
}

std::vector<ProjectItem> buildable_items(const std::vector<ProjectItem>& items,
                                         const std::vector<ItemPreview>& previews,
                                         std::vector<size_t>* index,
                                         std::vector<ItemPreview>* fronts) {
  std::vector<ProjectItem> out;
  for (size_t i = 0; i < items.size(); ++i) {
    const bool ok = i < previews.size() && previews[i] && previews[i]->complete() &&
                    previews[i]->text->missing.empty();
    if (!ok) continue;
    out.push_back(items[i]);
    if (index) index->push_back(i);
    if (fronts) fronts->push_back(previews[i]);
  }
  return out;
}

}  // namespace geotext::editor
