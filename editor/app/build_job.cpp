#include "editor/app/build_job.h"

#include <chrono>
#include <cstdint>

#include "core/base/errors.h"

namespace geotext::editor {

BuildJob::BuildJob() : thread_([this] { loop(); }) {}

BuildJob::~BuildJob() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    pending_.reset();
    if (running_) cancel_run_.store(true);
  }
  cv_.notify_all();
  thread_.join();
}

void BuildJob::request(BuildRequest req) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.requests;
    latest_revision_ = req.revision;
    pending_ = std::move(req);
    if (running_) cancel_run_.store(true);  // its inputs are stale: stop it, start this one
  }
  cv_.notify_all();
}

void BuildJob::cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.reset();
  latest_revision_ = ~uint64_t(0);  // whatever is running is stale now
  if (running_) cancel_run_.store(true);
}

std::optional<BuildOutcome> BuildJob::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<BuildOutcome> out;
  out.swap(done_);
  return out;
}

bool BuildJob::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_ || pending_.has_value();
}

std::optional<BuildOutcome> BuildJob::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [&] { return !running_ && !pending_; });
  std::optional<BuildOutcome> out;
  out.swap(done_);
  return out;
}

BuildJobStats BuildJob::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void BuildJob::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait(lock, [&] { return stop_ || pending_.has_value(); });
    if (stop_) return;
    BuildRequest req = std::move(*pending_);
    pending_.reset();
    running_ = true;
    cancel_run_.store(false);
    ++stats_.started;
    lock.unlock();

    req.options.cancel = &cancel_run_;
    BuildOutcome out;
    out.revision = req.revision;
    bool cancelled = false;
    auto t0 = std::chrono::steady_clock::now();
    try {
      if (req.built) {
        throw_if_cancelled(req.options.cancel);
        if (req.options.on_stage) req.options.on_stage(PipelineStage::Output, SIZE_MAX);
        out.result = *req.built;
        build_output(*req.mesh, out.result);
      } else {
        out.result = run_pipeline(*req.mesh, req.items, fonts_, req.options, req.fronts);
      }
      out.ok = true;
    } catch (const Cancelled&) {
      cancelled = true;
    } catch (const InputError& e) {
      out.error = e.what();
    } catch (const std::exception& e) {
      // A bug in core must not take the editor down with the user's work: show it.
      out.error = std::string("internal error: ") + e.what();
    }
    out.wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

    lock.lock();
    running_ = false;
    if (cancelled) {
      ++stats_.cancelled;
    } else {
      ++stats_.completed;
      if (out.revision == latest_revision_) {
        done_ = std::move(out);
        ++stats_.delivered;
      }
    }
    cv_.notify_all();
  }
}

}  // namespace geotext::editor
