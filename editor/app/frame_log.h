// A per-frame timing record the editor writes on request (GEOTEXT_FRAME_LOG=path, see
// docs/USER_GUIDE.md), so "the preview keeps up with the mouse" is backed by a log: one CSV
// row per frame with the UI thread's wall and CPU milliseconds split into update (input,
// picking, document edits, layout previews, build bookkeeping, overlay), ui (ImGui
// windows), draw (issuing the GL calls) and swap (the buffer swap, where a software
// renderer such as llvmpipe does its rasterising).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace geotext::editor {

// CPU time this thread has used, milliseconds (CLOCK_THREAD_CPUTIME_ID).
double thread_cpu_ms();

struct FramePhase {
  double wall_ms = 0.0, cpu_ms = 0.0;
};

struct FrameRecord {
  FramePhase update, ui, draw, swap;
  bool dragging = false;      // a curve point is being dragged this frame
  bool loading = false;       // a mesh or project is loading in the background
  size_t previews = 0;        // items whose layout preview was recomputed this frame
  size_t overlay_vertices = 0;
  // Parts of update, thread CPU ms: the layout previews, and taking a finished build
  // (uploading its patch).
  double preview_cpu_ms = 0.0, patch_cpu_ms = 0.0;
};

// Measures consecutive phases of one frame: start() then lap(phase) after each.
class PhaseTimer {
 public:
  void start();
  void lap(FramePhase& into);  // adds the time since the previous lap to `into`

 private:
  std::chrono::steady_clock::time_point wall_;
  double cpu_ = 0.0;
};

class FrameLog {
 public:
  // Creates (truncates) `path` and writes the header; throws IoError naming the file.
  explicit FrameLog(const std::filesystem::path& path);
  ~FrameLog();
  FrameLog(const FrameLog&) = delete;
  FrameLog& operator=(const FrameLog&) = delete;
  // $GEOTEXT_FRAME_LOG, or null when it is unset or empty.
  static std::unique_ptr<FrameLog> from_env();

  void write(const FrameRecord& r);  // one row, flushed
  uint64_t frames() const { return frames_; }

 private:
  std::FILE* file_ = nullptr;
  std::chrono::steady_clock::time_point t0_;
  uint64_t frames_ = 0;
};

}  // namespace geotext::editor
