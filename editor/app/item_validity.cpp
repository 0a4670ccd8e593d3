#include "editor/app/item_validity.h"

#include <algorithm>

namespace geotext::editor {

ItemValidity item_validity(const Report& report, const std::vector<size_t>& built, size_t item) {
  ItemValidity v;
  const auto at = std::find(built.begin(), built.end(), item);
  const size_t k = static_cast<size_t>(at - built.begin());
  if (at == built.end() || k >= report.items.size()) return v;
  const ItemReport& r = report.items[k];
  if (r.self_intersections < 0) return v;  // the exact check did not run
  if (!r.valid_solid) {
    v.state = ItemValidity::State::Invalid;
    v.reason = !r.invalid_reason.empty() ? r.invalid_reason
               : !report.invalid_reason.empty()
                   ? report.invalid_reason
                   : "the text is not a closed manifold solid (the local seam or fan check failed)";
    v.max_valid_offset = r.max_valid_offset;
    return v;
  }
  const bool all_items_valid = std::all_of(report.items.begin(), report.items.end(),
                                           [](const ItemReport& o) { return o.valid_solid; });
  if (!report.valid_solid && all_items_valid) {
    // Each item is valid alone, but the items intersect each other (another item's own
    // failure is that item's, not this one's).
    v.state = ItemValidity::State::Invalid;
    v.reason = report.invalid_reason;
    return v;
  }
  v.state = ItemValidity::State::Valid;
  return v;
}

}  // namespace geotext::editor
