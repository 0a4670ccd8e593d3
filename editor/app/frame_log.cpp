#include "editor/app/frame_log.h"

#include <time.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "core/base/errors.h"

namespace geotext::editor {

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

void PhaseTimer::start() {
  wall_ = std::chrono::steady_clock::now();
  cpu_ = thread_cpu_ms();
}

void PhaseTimer::lap(FramePhase& into) {
  auto now = std::chrono::steady_clock::now();
  double cpu = thread_cpu_ms();
  into.wall_ms += std::chrono::duration<double, std::milli>(now - wall_).count();
  into.cpu_ms += cpu - cpu_;
  wall_ = now;
  cpu_ = cpu;
}

FrameLog::FrameLog(const std::filesystem::path& path)
    : file_(std::fopen(path.c_str(), "w")), t0_(std::chrono::steady_clock::now()) {
  if (!file_)
    throw IoError("cannot write the frame log " + path.string() + ": " +
                  std::strerror(errno) + " (check GEOTEXT_FRAME_LOG)");
  std::fputs(
      "frame,t_s,update_ms,update_cpu_ms,ui_ms,ui_cpu_ms,draw_ms,draw_cpu_ms,swap_ms,"
      "swap_cpu_ms,dragging,loading,previews,overlay_vertices,preview_cpu_ms,patch_cpu_ms\n",
      file_);
}

FrameLog::~FrameLog() {
  if (file_) std::fclose(file_);
}

std::unique_ptr<FrameLog> FrameLog::from_env() {
  const char* p = std::getenv("GEOTEXT_FRAME_LOG");
  if (!p || !*p) return nullptr;
  return std::make_unique<FrameLog>(p);
}

void FrameLog::write(const FrameRecord& r) {
  double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  std::fprintf(file_, "%llu,%.4f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%d,%d,%zu,%zu,%.3f,%.3f\n",
               static_cast<unsigned long long>(frames_), t, r.update.wall_ms, r.update.cpu_ms,
               r.ui.wall_ms, r.ui.cpu_ms, r.draw.wall_ms, r.draw.cpu_ms, r.swap.wall_ms,
               r.swap.cpu_ms, r.dragging ? 1 : 0, r.loading ? 1 : 0, r.previews,
               r.overlay_vertices, r.preview_cpu_ms, r.patch_cpu_ms);
  ++frames_;
  std::fflush(file_);  // one small write per frame; lets a driver script follow the frames
}

}  // namespace geotext::editor
