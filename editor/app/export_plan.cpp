#include "editor/app/export_plan.h"

#include "core/base/errors.h"
#include "core/export/save_mesh.h"

namespace geotext::editor {

ExportPlan make_export_plan(const PipelineMesh& mesh, std::vector<ProjectItem> items,
                            bool text_only, const std::filesystem::path& path, FontCache& fonts) {
  ExportPlan plan;
  plan.path = path;
  if (text_only)
    for (auto& it : items) {
      it.text_only = true;
      if (it.offset == 0) it.offset = 0.1 * it.size;  // a solid needs a thickness
    }
  if (items.empty()) {
    if (text_only) throw InputError("there is no text to export: click a curve first");
    return plan;
  }
  PipelineOptions po;
  po.check_output = false;
  // The panel already shows the largest valid offset of the live build; the export only
  // needs the verdict, and the bisection would cost ten more builds per invalid item.
  po.find_max_valid_offset = false;
  plan.result = run_pipeline(mesh, items, fonts, po);
  plan.has_text = true;
  plan.valid_solid = plan.result.report.valid_solid;
  plan.invalid_reason = plan.result.report.invalid_reason;
  return plan;
}

ExportPlan export_plan_from_build(const PipelineMesh& mesh, PipelineResult built,
                                  const std::filesystem::path& path) {
  ExportPlan plan;
  plan.path = path;
  plan.result = std::move(built);
  build_output(mesh, plan.result);
  plan.has_text = true;
  plan.valid_solid = plan.result.report.valid_solid;
  plan.invalid_reason = plan.result.report.invalid_reason;
  return plan;
}

void write_export(const PipelineMesh& mesh, const ExportPlan& plan) {
  SaveOptions so;
  if (!plan.has_text) {
    save_mesh(plan.path, mesh.mesh, so);
    return;
  }
  so.text_faces = plan.result.output_text_faces;
  save_mesh(plan.path, plan.result.output, so);
}

}  // namespace geotext::editor
