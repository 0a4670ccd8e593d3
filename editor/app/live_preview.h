// The layout preview of every text item, kept up to date with the document by core's
// staged items (core/project/staged_items.h): per edit only the stages it touched re-run,
// and an offset change re-runs nothing here (it is the build's). This is what the UI thread
// does per frame while a point is dragged, so nothing here is O(mesh) (docs/BENCHMARKS.md,
// "Editor: live preview on 350k faces"). The build worker starts from these fronts.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "core/project/pipeline.h"
#include "core/project/staged_items.h"

namespace geotext::editor {

// What the editor draws for an item: its front half as far as it got.
using ItemPreview = std::shared_ptr<const ItemFront>;

// The stage options of the live preview: missing glyphs are data (a warning while editing,
// refused by the build), too few points is an empty preview rather than an error.
FrontOptions preview_front_options();

class LivePreview {
 public:
  LivePreview() : staged_(preview_front_options()) {}
  // Brings previews() up to date with `items` on `mesh`; returns how many items were
  // recomputed. Call clear() first when the mesh changes.
  size_t update(const PipelineMesh& mesh, const std::vector<ProjectItem>& items) {
    return staged_.update(mesh, items, fonts_);
  }
  void clear() { staged_.clear(); }  // forget every preview (a new mesh or document)

  const std::vector<ItemPreview>& previews() const { return staged_.fronts(); }
  const StageRuns& counters() const { return staged_.runs(); }

 private:
  StagedItems staged_;
  FontCache fonts_;  // the UI thread's own (the build worker has another)
};

// The items the build worker gets: those whose preview laid the text out without an error
// or a missing glyph (the others show their message instead). `index` receives their
// positions in `items`, `fronts` their previews (the worker starts from them).
std::vector<ProjectItem> buildable_items(const std::vector<ProjectItem>& items,
                                         const std::vector<ItemPreview>& previews,
                                         std::vector<size_t>* index = nullptr,
                                         std::vector<ItemPreview>* fronts = nullptr);

}  // namespace geotext::editor
