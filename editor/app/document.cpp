#include "editor/app/document.h"

namespace geotext::editor {

bool same_item(const ProjectItem& a, const ProjectItem& b) {
  return !stage_changes(a, b).any() && a.extra == b.extra;
}

bool same_project(const Project& a, const Project& b) {
  if (a.mesh != b.mesh || a.unit != b.unit || a.items.size() != b.items.size() || a.extra != b.extra)
    return false;
  for (size_t i = 0; i < a.items.size(); ++i)
    if (!same_item(a.items[i], b.items[i])) return false;
  return true;
}

void EditorDocument::reset(Project project, std::optional<std::filesystem::path> file,
                           bool unsaved) {
  project_ = std::move(project);
  file_ = std::move(file);
  undo_.clear();
  redo_.clear();
  gesture_.reset();
  state_ = next_state_++;
  saved_state_ = unsaved ? 0 : state_;
  ++revision_;
}

void EditorDocument::changed() {
  ++revision_;
  state_ = next_state_++;
}

void EditorDocument::edit(const std::string& label, const std::function<void(Project&)>& change) {
  Project before = project_;
  change(project_);
  if (same_project(before, project_)) return;
  if (!gesture_) {
    undo_.push_back({label, std::move(before), state_});
    redo_.clear();
  }
  changed();
}

void EditorDocument::begin_gesture(const std::string& label) {
  if (gesture_) end_gesture();
  gesture_ = Step{label, project_, state_};
}

void EditorDocument::end_gesture() {
  if (!gesture_) return;
  Step step = std::move(*gesture_);
  gesture_.reset();
  if (same_project(step.before, project_)) return;
  undo_.push_back(std::move(step));
  redo_.clear();
}

bool EditorDocument::undo() {
  if (gesture_) end_gesture();
  if (undo_.empty()) return false;
  Step step = std::move(undo_.back());
  undo_.pop_back();
  redo_.push_back({step.label, project_, state_});
  project_ = std::move(step.before);
  state_ = step.before_state;
  ++revision_;
  return true;
}

bool EditorDocument::redo() {
  if (gesture_) end_gesture();
  if (redo_.empty()) return false;
  Step step = std::move(redo_.back());
  redo_.pop_back();
  undo_.push_back({step.label, project_, state_});
  project_ = std::move(step.before);
  state_ = step.before_state;
  ++revision_;
  return true;
}

void EditorDocument::mark_saved(const std::filesystem::path& file) {
  file_ = file;
  saved_state_ = state_;
}

}  // namespace geotext::editor
