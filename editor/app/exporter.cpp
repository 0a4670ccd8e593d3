#include "editor/app/exporter.h"

#include "core/base/errors.h"
#include "core/export/write_3mf.h"

namespace geotext::editor {

ExportEvent Exporter::write(const ExportPlan& plan) {
  try {
    write_export(*mesh_, plan);
    return {"exported " + plan.path.string() + (plan.valid_solid ? "" : " (not a valid solid)")};
  } catch (const InputError& e) {
    return {e.what(), true};
  }
}

ExportEvent Exporter::request(const std::filesystem::path& path, bool text_only,
                              std::shared_ptr<const PipelineMesh> mesh,
                              const std::vector<ProjectItem>& items,
                              const std::vector<ItemPreview>& previews, const ShownBuild& shown,
                              uint64_t revision, LengthUnit unit) {
  // One export at a time: a second one would cancel the first, whose file then never comes.
  const auto* running = after_build_ ? &*after_build_ : exporting_ ? &*exporting_ : nullptr;
  if (running)
    return {"not exported: " + path.string() + ": the export to " + running->string() +
                " is still running; export again when it is written",
            true};
  if (question_)
    return {"not exported: " + path.string() + ": answer the question about " +
                question_->path.string() + " first",
            true};
  mesh_ = mesh;
  unit_ = unit;
  try {
    std::vector<ItemPreview> fronts;
    const std::vector<ProjectItem> buildable = buildable_items(items, previews, nullptr, &fronts);
    items_ = text_only ? text_only_items(buildable) : buildable;
    if (text_only) {
      job_.request(text_only_export_request(mesh, buildable, std::move(fronts)));
    } else if (buildable.empty()) {
      ExportPlan plan = base_mesh_plan(path);  // no text: the mesh as it is
      plan.unit = unit;
      return write(plan);
    } else if (is_3mf_path(path)) {  // a 3MF needs the text parts (model_export_request)
      job_.request(model_export_request(mesh, buildable, std::move(fronts)));
    } else if (!shown.settled(revision)) {
      // The worker is building what the view will show: export that when it arrives.
      after_build_ = path;
      return {"exporting " + path.string() + " when the build in progress finishes"};
    } else if (!shown.have_result()) {
      return {"not exported: " +
                  (shown.error().empty() ? std::string("the text did not build") : shown.error()),
              true};
    } else {
      job_.request(export_request(mesh, std::make_shared<const PipelineResult>(shown.result())));
    }
  } catch (const InputError& e) {
    return {e.what(), true};
  }
  after_build_.reset();
  exporting_ = path;
  return {"exporting " + path.string() + "..."};
}

std::optional<ExportEvent> Exporter::update(const ShownBuild& shown, uint64_t revision,
                                            bool wait) {
  if (after_build_ && shown.settled(revision)) {
    const std::filesystem::path path = *after_build_;
    after_build_.reset();
    if (!shown.have_result())
      return ExportEvent{"not exported: " + (shown.error().empty()
                                                 ? std::string("the text did not build")
                                                 : shown.error()),
                         true};
    job_.request(export_request(mesh_, std::make_shared<const PipelineResult>(shown.result())));
    exporting_ = path;
  }
  if (!exporting_) return std::nullopt;
  auto out = wait ? job_.wait() : job_.take();
  if (!out) return std::nullopt;
  const std::filesystem::path path = *exporting_;
  exporting_.reset();
  if (!out->ok) return ExportEvent{"not exported: " + out->error, true};
  ExportPlan plan = export_plan(path, std::move(out->result));
  plan.items = items_;
  plan.unit = unit_;
  if (!plan.valid_solid) {
    question_ = std::move(plan);
    return ExportEvent{"not a valid solid: export " + path.string() + " anyway?"};
  }
  return write(plan);
}

ExportEvent Exporter::answer(bool write_anyway) {
  if (!question_) return {};
  ExportPlan plan = std::move(*question_);
  question_.reset();
  if (write_anyway) return write(plan);
  return {"export cancelled: " + plan.path.string() + " not written"};
}

}  // namespace geotext::editor
