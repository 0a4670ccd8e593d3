// Exporting from the editor (File > Export..., Export text only..., Ctrl+E) without any
// pipeline stage on the UI thread (docs/ARCHITECTURE.md, "The editor's threads"): the export
// worker (a second BuildJob) gets an export_request, either the build on screen (only its
// output mesh is made) or a text-only build started from the previews; what it delivers
// becomes a plan that says whether the file is a valid solid (the exact check of
// core/patch, as the CLI's refuse_invalid_solid uses it). The editor asks when it is not,
// and write_export writes the planned file.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/project/pipeline.h"
#include "editor/app/build_job.h"
#include "editor/app/live_preview.h"

namespace geotext::editor {

struct ExportPlan {
  std::filesystem::path path;  // where it goes; the extension picks the format
  bool has_text = false;       // false: no buildable text, the base mesh is written as it is
  PipelineResult result;       // has_text: the built output and its report
  bool valid_solid = true;     // has_text: report.valid_solid (the plain base is not judged)
  std::string invalid_reason;  // !valid_solid: report.invalid_reason (one sentence)
  // A 3MF's parts and metadata come from the items as built, its unit from the project.
  std::vector<ProjectItem> items;
  LengthUnit unit = LengthUnit::Millimeter;
};


// The items of a text-only export: each a separate text solid, an imprint one 0.1 x its size
// thick. Their fronts stay current (text_only and the offset are the patch stage's alone).
std::vector<ProjectItem> text_only_items(std::vector<ProjectItem> items);

// Exporting the build on screen: `built` (BuildJob's result, without the output mesh) gets
// its output made on the worker; nothing is rebuilt, so the file is the solid the editor
// shows.
BuildRequest export_request(std::shared_ptr<const PipelineMesh> mesh,
                            std::shared_ptr<const PipelineResult> built);
// Exporting text only: `items` (buildable ones, with their previews in `fronts`) built as
// text solids from their fronts. Throws InputError when there is no text.
BuildRequest text_only_export_request(std::shared_ptr<const PipelineMesh> mesh,
                                      const std::vector<ProjectItem>& items,
                                      std::vector<ItemPreview> fronts);

// Exporting a 3MF of text on the mesh: `items` (buildable, previews in `fronts`) built from
// their fronts with their text parts (PipelineOptions::text_parts), since the build on
// screen has none. Throws InputError when there is no text.
BuildRequest model_export_request(std::shared_ptr<const PipelineMesh> mesh,
                                  const std::vector<ProjectItem>& items,
                                  std::vector<ItemPreview> fronts);

// The plan for what the export worker delivered (its output built).
ExportPlan export_plan(const std::filesystem::path& path, PipelineResult result);
// The plan for a document without buildable text: the base mesh as it is, not judged.
ExportPlan base_mesh_plan(const std::filesystem::path& path);

// Writes the planned file (text faces marked, save_mesh's formats; a .3mf with its parts).
// Throws IoError as save_mesh does; nothing is left behind then.
void write_export(const PipelineMesh& mesh, const ExportPlan& plan);

}  // namespace geotext::editor
