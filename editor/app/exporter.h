// File > Export in the editor (docs/ARCHITECTURE.md, "The editor's threads"): no pipeline
// stage runs on the UI thread. The build on screen is exported by making its output mesh on
// an export worker (asked while that build is still running, the export waits for it); a
// text-only export is built there from the previews. What the worker delivers is planned:
// a valid solid is written at once, an invalid one waits for the user's word (question(),
// answer()), as the CLI writes one only with --allow-intersections.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "editor/app/build_job.h"
#include "editor/app/export_plan.h"
#include "editor/app/live_preview.h"
#include "editor/app/shown_build.h"

namespace geotext::editor {

// A line for the status bar.
struct ExportEvent {
  std::string message;
  bool error = false;
};

class Exporter {
 public:
  // Exports the document (`items`, `previews`, at `revision`, shown by `shown`) to `path`.
  // Refused (an error line) while another export is running or waits for its question.
  // A .3mf is built from the previews with its text parts, in `unit`.
  ExportEvent request(const std::filesystem::path& path, bool text_only,
                      std::shared_ptr<const PipelineMesh> mesh,
                      const std::vector<ProjectItem>& items,
                      const std::vector<ItemPreview>& previews, const ShownBuild& shown,
                      uint64_t revision, LengthUnit unit = LengthUnit::Millimeter);
  // Per frame, after the shown build was taken: an export waiting for that build goes on
  // once it is in; the export worker's delivery is written or becomes the question.
  // wait: block for the worker (the --screenshot run).
  std::optional<ExportEvent> update(const ShownBuild& shown, uint64_t revision, bool wait);

  // An export whose solid is not valid, waiting for "Export anyway" or "Cancel".
  const ExportPlan* question() const { return question_ ? &*question_ : nullptr; }
  ExportEvent answer(bool write_anyway);

  bool busy() const { return after_build_.has_value() || exporting_.has_value(); }

 private:
  ExportEvent write(const ExportPlan& plan);
  std::shared_ptr<const PipelineMesh> mesh_;
  BuildJob job_;                                      // the export worker
  std::optional<std::filesystem::path> after_build_;  // waits for the shown build
  std::optional<std::filesystem::path> exporting_;    // the file job_ is making
  std::optional<ExportPlan> question_;
  std::vector<ProjectItem> items_;  // the items job_ builds (a 3MF's parts and metadata)
  LengthUnit unit_ = LengthUnit::Millimeter;
};

}  // namespace geotext::editor
