// The cut-and-offset build on a worker thread (docs/ARCHITECTURE.md, "The editor's threads"):
// the editor has one for the build it shows and one for exports.
// request() replaces any pending request and cancels the running run through
// PipelineOptions::cancel: core stops at its next checkpoint (between stages, and between
// build_text's steps) and the newest request starts at once. A cancelled run delivers
// nothing; a run that finished before it noticed is discarded as stale, so the UI only ever
// sees results for its current inputs.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/project/pipeline.h"

namespace geotext::editor {

struct BuildRequest {
  std::shared_ptr<const PipelineMesh> mesh;
  std::vector<ProjectItem> items;  // items with enough curve points
  // Empty, or per item its preview (the worker starts from it: run_pipeline's `fronts`).
  std::vector<std::shared_ptr<const ItemFront>> fronts;
  // Set: a result built before (without its output mesh); the worker only builds its output
  // (build_output, the Output stage) instead of running the pipeline: an export of the
  // build on screen. `items` and `fronts` are unused then.
  std::shared_ptr<const PipelineResult> built;
  PipelineOptions options;         // build_output false for the live preview; `cancel` is
                                   // the job's own (any given one is replaced)
  uint64_t revision = 0;           // the document revision these inputs come from
};

struct BuildOutcome {
  uint64_t revision = 0;
  bool ok = false;
  std::string error;          // the InputError message when !ok
  PipelineResult result;      // when ok
  double wall_ms = 0.0;       // worker time for this run
};

// What the worker did since it started (the status bar, tests).
struct BuildJobStats {
  uint64_t requests = 0;   // request() calls
  uint64_t started = 0;    // runs begun
  uint64_t completed = 0;  // runs that ran to the end (a result or an InputError)
  uint64_t cancelled = 0;  // runs stopped at a checkpoint by a newer request or cancel()
  uint64_t delivered = 0;  // outcomes made available to take()
};

class BuildJob {
 public:
  BuildJob();
  ~BuildJob();  // cancels a running build (it stops at its next checkpoint) and joins
  BuildJob(const BuildJob&) = delete;
  BuildJob& operator=(const BuildJob&) = delete;

  // Replaces the pending request and cancels the running one.
  void request(BuildRequest req);
  // Drops a pending request and cancels the running one: neither delivers anything.
  void cancel();
  // The newest finished outcome not taken yet whose revision is the newest requested.
  std::optional<BuildOutcome> take();
  bool busy() const;  // a request is pending or running
  // Blocks until idle (tests, --screenshot); returns take().
  std::optional<BuildOutcome> wait();
  BuildJobStats stats() const;

 private:
  void loop();
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<BuildRequest> pending_;
  std::optional<BuildOutcome> done_;
  uint64_t latest_revision_ = 0;
  bool running_ = false, stop_ = false;
  // The running run's PipelineOptions::cancel. Written under mutex_: set by request(),
  // cancel() and the destructor while running_, cleared by the worker before each run.
  std::atomic<bool> cancel_run_{false};
  BuildJobStats stats_;
  FontCache fonts_;  // the worker's own: fonts are not shared across threads
  std::thread thread_;
};

}  // namespace geotext::editor
