// The front half of every item of a document, kept between edits (docs/ARCHITECTURE.md,
// "The pipeline"): update() brings each item's front up to date doing only the work the
// edit needs (stage_changes): an unchanged item is skipped; a moved curve re-runs the
// placement curve and the layout but keeps the shaped text; a text or font change
// re-shapes; a layout option re-runs the layout alone; an offset change touches nothing
// (it is the patch stage's). The editor runs this per frame while a point is dragged, and
// hands the fronts to the build worker, which starts its patch from them (run_pipeline).
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "core/project/item_stages.h"

namespace geotext {

class StagedItems {
 public:
  // `options` for every stage run by update(); `fonts` is the caller's (one per thread).
  explicit StagedItems(FrontOptions options = {}) : options_(std::move(options)) {}

  // Brings fronts() up to date with `items` on `mesh`; returns how many items had a stage
  // re-run. Never throws InputError: a stage's message is its front's `error`. Call clear()
  // first when the mesh changes.
  size_t update(const PipelineMesh& mesh, const std::vector<ProjectItem>& items,
                FontCache& fonts);
  void clear();  // forget every front (a new mesh or document)

  // One per item of the last update, never null.
  const std::vector<std::shared_ptr<const ItemFront>>& fronts() const { return fronts_; }
  // The stages run since construction (never reset by clear).
  const StageRuns& runs() const { return runs_; }

 private:
  FrontOptions options_;
  std::vector<ProjectItem> inputs_;  // what fronts_[i] was computed from
  std::vector<std::shared_ptr<const ItemFront>> fronts_;
  StageRuns runs_;
};

}  // namespace geotext
