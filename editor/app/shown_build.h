// The build the editor shows (docs/ARCHITECTURE.md, "The editor's threads"): the worker's
// last result for the document, asked for once per document revision with the buildable
// items' previews (the worker starts from their fronts), and taken when it arrives. A run
// for an older revision is cancelled or dropped by BuildJob, so what is shown is always the
// newest input's.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/project/pipeline.h"
#include "editor/app/build_job.h"
#include "editor/app/live_preview.h"

namespace geotext::editor {

class ShownBuild {
 public:
  // What a call did to the shown patch.
  enum class Change { None, Cleared, Result, Failed };

  // Asks for the build of `revision` (once per revision): its buildable items from their
  // previews. With none, the shown result is dropped at once (Cleared).
  Change request(std::shared_ptr<const PipelineMesh> mesh, uint64_t revision,
                 const std::vector<ProjectItem>& items, const std::vector<ItemPreview>& previews);
  // Takes a finished build, if any (wait: blocks until the worker is idle first, the
  // --screenshot run): Result, with result(); or Failed, with error().
  Change take(bool wait);
  // Printability checks of the builds (PipelineOptions::min_feature, min_height, mesh
  // units; 0: off). A change asks for the current revision again.
  void set_print_checks(double min_feature, double min_height, const std::string& unit_suffix);
  void reset();  // a new mesh or document: cancel the run, forget the result

  // A build was asked for and has not arrived yet.
  bool building() const { return job_.busy() || stale_; }
  // Everything asked for `revision` has arrived: result() (or error()) is its answer.
  bool settled(uint64_t revision) const { return requested_ == revision && !building(); }

  bool have_result() const { return have_result_; }
  const PipelineResult& result() const { return result_; }  // its patch and report
  // Document positions of result()'s items (report.items[k] is item result_items()[k]).
  const std::vector<size_t>& result_items() const { return result_items_; }
  const std::string& error() const { return error_; }  // the last build's InputError, or ""
  double wall_ms() const { return wall_ms_; }          // the worker's time for it

 private:
  BuildJob job_;
  uint64_t requested_ = ~uint64_t(0);
  std::vector<size_t> requested_items_;
  bool stale_ = false;  // requested, not taken yet
  bool have_result_ = false;
  PipelineResult result_;
  std::vector<size_t> result_items_;
  std::string error_;
  double wall_ms_ = 0.0;
  double min_feature_ = 0.0, min_height_ = 0.0;
  std::string unit_suffix_;
};

}  // namespace geotext::editor
