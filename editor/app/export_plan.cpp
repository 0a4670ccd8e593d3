#include "editor/app/export_plan.h"

#include "core/base/errors.h"
#include "core/export/save_mesh.h"
#include "core/export/write_3mf.h"
#include "core/project/model_parts.h"

namespace geotext::editor {

std::vector<ProjectItem> text_only_items(std::vector<ProjectItem> items) {
  for (auto& it : items) {
    it.text_only = true;
    if (it.offset == 0) it.offset = 0.1 * it.size;  // a solid needs a thickness
  }
  return items;
}

BuildRequest export_request(std::shared_ptr<const PipelineMesh> mesh,
                            std::shared_ptr<const PipelineResult> built) {
  BuildRequest req;
  req.mesh = std::move(mesh);
  req.built = std::move(built);
  return req;
}

BuildRequest text_only_export_request(std::shared_ptr<const PipelineMesh> mesh,
                                      const std::vector<ProjectItem>& items,
                                      std::vector<ItemPreview> fronts) {
  if (items.empty()) throw InputError("there is no text to export: click a curve first");
  BuildRequest req;
  req.mesh = std::move(mesh);
  req.items = text_only_items(items);
  req.fronts = std::move(fronts);
  req.options.check_output = false;
  // The panel already shows the largest valid offset of the live build; the export only
  // needs the verdict, and the bisection would cost ten more builds per invalid item.
  req.options.find_max_valid_offset = false;
  return req;
}

BuildRequest model_export_request(std::shared_ptr<const PipelineMesh> mesh,
                                  const std::vector<ProjectItem>& items,
                                  std::vector<ItemPreview> fronts) {
  if (items.empty()) throw InputError("there is no text to export: click a curve first");
  BuildRequest req;
  req.mesh = std::move(mesh);
  req.items = items;
  req.fronts = std::move(fronts);
  req.options.text_parts = true;
  req.options.check_output = false;
  req.options.find_max_valid_offset = false;  // as for text only: the panel has it already
  return req;
}

ExportPlan export_plan(const std::filesystem::path& path, PipelineResult result) {
  ExportPlan plan;
  plan.path = path;
  plan.result = std::move(result);
  plan.has_text = true;
  plan.valid_solid = plan.result.report.valid_solid;
  plan.invalid_reason = plan.result.report.invalid_reason;
  return plan;
}

ExportPlan base_mesh_plan(const std::filesystem::path& path) {
  ExportPlan plan;
  plan.path = path;
  return plan;
}

void write_export(const PipelineMesh& mesh, const ExportPlan& plan) {
  if (is_3mf_path(plan.path)) {
    ModelParts parts;
    if (plan.has_text) {
      make_model_parts(mesh, plan.result, plan.items, plan.unit, parts);
    } else {
      parts.file.unit = plan.unit;
      parts.file.parts.push_back({.name = "base", .mesh = &mesh.mesh, .colour = {200, 200, 200}, .material = "base"});
    }
    save_3mf(plan.path, parts.file);
    return;
  }
  SaveOptions so;
  if (!plan.has_text) {
    save_mesh(plan.path, mesh.mesh, so);
    return;
  }
  so.text_faces = plan.result.output_text_faces;
  save_mesh(plan.path, plan.result.output, so);
}

}  // namespace geotext::editor
