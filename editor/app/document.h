// The editor's document: the project being edited (core/project's Project) with undo/redo
// and the saved/unsaved state. GL-free, so every edit is testable without a window.
// Every change goes through edit(); changes made between begin_gesture() and
// end_gesture() (a drag, a slider) become one undo step.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/project/item_stages.h"
#include "core/project/project.h"

namespace geotext::editor {

// Which stages an edit makes stale: stage_changes (core/project/item_stages.h).

class EditorDocument {
 public:
  EditorDocument() = default;
  // Starts over on `project` (just opened or created): history cleared. `file` is the
  // project file it came from, if any; `unsaved` marks work not saved anywhere yet (a
  // recovered session), otherwise the state counts as saved (nothing to lose yet).
  void reset(Project project, std::optional<std::filesystem::path> file = std::nullopt,
             bool unsaved = false);

  const Project& project() const { return project_; }
  // The project file this document was opened from or last saved to.
  const std::optional<std::filesystem::path>& file() const { return file_; }

  // Applies `change` to the project as one undo step named `label` (merged into the
  // current gesture if one is open). A change that leaves the project equal is dropped.
  void edit(const std::string& label, const std::function<void(Project&)>& change);
  void begin_gesture(const std::string& label);  // a drag or slider starts
  void end_gesture();                            // ... and ends: one undo step if it changed
  bool in_gesture() const { return gesture_.has_value(); }

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  std::string undo_label() const { return undo_.empty() ? "" : undo_.back().label; }
  std::string redo_label() const { return redo_.empty() ? "" : redo_.back().label; }
  bool undo();
  bool redo();

  // Increments on every change of the project (edits, undo, redo, reset).
  uint64_t revision() const { return revision_; }
  // True when the project differs from what was last opened or saved.
  bool dirty() const { return state_ != saved_state_; }
  void mark_saved(const std::filesystem::path& file);

 private:
  struct Step {
    std::string label;
    Project before;       // the project before the step
    uint64_t before_state;  // its state id
  };
  void changed();
  Project project_;
  std::optional<std::filesystem::path> file_;
  std::vector<Step> undo_, redo_;
  std::optional<Step> gesture_;
  uint64_t revision_ = 0;
  uint64_t state_ = 0, saved_state_ = 0, next_state_ = 1;  // state ids, for dirty()
};

bool same_item(const ProjectItem& a, const ProjectItem& b);
bool same_project(const Project& a, const Project& b);

}  // namespace geotext::editor
