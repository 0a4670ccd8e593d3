// Exporting from the editor (File > Export..., Export text only..., Ctrl+E) in two steps,
// so that an invalid solid is never written without the user's word: a plan holds the
// output and says whether it is a valid solid (the exact check of core/patch, as the CLI's
// refuse_invalid_solid uses it); the editor asks when it is not, and write_export writes
// the planned file. Export takes the worker's build (export_plan_from_build); a text-only
// export, whose items differ from the ones shown, is built by make_export_plan.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/project/pipeline.h"

namespace geotext::editor {

struct ExportPlan {
  std::filesystem::path path;  // where it goes; the extension picks the format
  bool has_text = false;       // false: no buildable text, the base mesh is written as it is
  PipelineResult result;       // has_text: the built output and its report
  bool valid_solid = true;     // has_text: report.valid_solid (the plain base is not judged)
  std::string invalid_reason;  // !valid_solid: report.invalid_reason (one sentence)
};

// Builds what exporting `items` (buildable ones) of `mesh` to `path` writes. text_only:
// every item becomes a separate text solid, an imprint one 0.1 x its size thick. Throws
// InputError as run_pipeline does, and when text_only has no text; an invalid solid is
// returned, not thrown.
ExportPlan make_export_plan(const PipelineMesh& mesh, std::vector<ProjectItem> items,
                            bool text_only, const std::filesystem::path& path, FontCache& fonts);

// The plan for exporting a result the worker built (BuildJob, without the output mesh):
// its merged patch applied to the base, the verdict from its report. Nothing is rebuilt,
// so the file is the solid the editor shows.
ExportPlan export_plan_from_build(const PipelineMesh& mesh, PipelineResult built,
                                  const std::filesystem::path& path);

// Writes the planned file (text faces marked, save_mesh's formats). Throws IoError as
// save_mesh does; nothing is left behind then.
void write_export(const PipelineMesh& mesh, const ExportPlan& plan);

}  // namespace geotext::editor
