#include "core/project/staged_items.h"

#include <algorithm>

namespace geotext {

void StagedItems::clear() {
  inputs_.clear();
  fronts_.clear();
}

size_t StagedItems::update(const PipelineMesh& mesh, const std::vector<ProjectItem>& items,
                           FontCache& fonts) {
  // Items are matched by position: removing one re-runs those after it, which an edit of
  // the list rarely costs more than a frame.
  const size_t kept = std::min(inputs_.size(), items.size());
  inputs_.resize(kept);
  fronts_.resize(kept);
  size_t recomputed = 0;
  for (size_t i = 0; i < items.size(); ++i) {
    const bool have = i < kept;
    if (have && !stage_changes(inputs_[i], items[i]).layout) {
      inputs_[i] = items[i];  // an offset or normals edit: the same front
      continue;
    }
    ++recomputed;
    auto front = update_item_front(mesh, items[i], fonts, options_,
                                   have ? fronts_[i].get() : nullptr,
                                   have ? &inputs_[i] : nullptr, &runs_);
    if (have) {
      fronts_[i] = std::move(front);
      inputs_[i] = items[i];
    } else {
      fronts_.push_back(std::move(front));
      inputs_.push_back(items[i]);
    }
  }
  return recomputed;
}

}  // namespace geotext
