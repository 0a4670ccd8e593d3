// What the editor shows of the exact validity check of the last build (core/patch:
// BuildReport::valid_solid; core/project: Report::valid_solid), per document item: valid,
// or why not and the largest offset of the same sign that is valid (docs/USER_GUIDE.md,
// "Every output a valid solid").
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/project/report.h"

namespace geotext::editor {

struct ItemValidity {
  enum class State { Unchecked, Valid, Invalid };
  State state = State::Unchecked;  // Unchecked: the item was not built (or not checked)
  std::string reason;              // Invalid: the item's invalid_reason, or the report's when
                                   // only the items together intersect (one sentence)
  std::optional<double> max_valid_offset;  // Invalid: the largest valid offset of the same
                                           // sign (0 = none), when it was searched
};

// The validity of document item `item` in `report`, whose items were built from the
// document items at positions `built` (buildable_items' index, in report order).
ItemValidity item_validity(const Report& report, const std::vector<size_t>& built, size_t item);

}  // namespace geotext::editor
