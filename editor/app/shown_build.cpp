#include "editor/app/shown_build.h"

namespace geotext::editor {

ShownBuild::Change ShownBuild::request(std::shared_ptr<const PipelineMesh> mesh,
                                       uint64_t revision, const std::vector<ProjectItem>& items,
                                       const std::vector<ItemPreview>& previews) {
  if (!mesh || revision == requested_) return Change::None;
  requested_ = revision;
  BuildRequest req;
  req.mesh = std::move(mesh);
  requested_items_.clear();
  req.items = buildable_items(items, previews, &requested_items_, &req.fronts);
  req.options.build_output = false;  // the editor draws base + patch
  req.options.check_output = false;
  req.options.min_feature = min_feature_;
  req.options.min_height = min_height_;
  req.options.unit_suffix = unit_suffix_;
  req.revision = revision;
  if (req.items.empty()) {
    job_.cancel();
    stale_ = false;
    have_result_ = false;
    error_.clear();
    return Change::Cleared;
  }
  stale_ = true;
  job_.request(std::move(req));
  return Change::None;
}

ShownBuild::Change ShownBuild::take(bool wait) {
  auto out = wait ? job_.wait() : job_.take();
  if (!out) return Change::None;
  stale_ = false;
  wall_ms_ = out->wall_ms;
  if (!out->ok) {
    error_ = out->error;
    have_result_ = false;
    return Change::Failed;
  }
  error_.clear();
  result_ = std::move(out->result);
  result_items_ = requested_items_;  // take() only delivers the newest request
  have_result_ = true;
  return Change::Result;
}

void ShownBuild::set_print_checks(double min_feature, double min_height,
                                  const std::string& unit_suffix) {
  if (min_feature == min_feature_ && min_height == min_height_ && unit_suffix == unit_suffix_) return;
  min_feature_ = min_feature;
  min_height_ = min_height;
  unit_suffix_ = unit_suffix;
  requested_ = ~uint64_t(0);  // the shown result stays until the new one arrives
}

void ShownBuild::reset() {
  job_.cancel();
  requested_ = ~uint64_t(0);
  stale_ = false;
  have_result_ = false;
  error_.clear();
}

}  // namespace geotext::editor
