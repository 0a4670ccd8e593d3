// The editor's files apart from export (exporter.h): opening a mesh or a project off the UI
// thread, and the recent-files list. GL-free; EditorApp shows what they return.
#pragma once

#include <chrono>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geodesic/crease_normals.h"
#include "core/project/pipeline.h"
#include "core/project/project.h"

namespace geotext::editor {

// What opening a file gives the editor.
struct LoadedScene {
  std::shared_ptr<const PipelineMesh> mesh;
  Project project;
  std::optional<std::filesystem::path> project_file;
  bool unsaved = false;  // a recovered session
  std::string error;     // why it could not be opened ("" when it was)
  // The mesh's shading normals for the renderer (O(mesh), so made off the UI thread too).
  std::optional<CreaseNormals> crease;
};

// A project file (.json) with its mesh, or a mesh with one new text item, and its crease
// normals at `crease_degrees`. Throws InputError (IoError, ...) as load_project and
// load_mesh do.
LoadedScene load_scene(const std::filesystem::path& path, double crease_degrees);

// One open at a time on a background thread (a 1.4M-face mesh takes seconds).
class SceneLoader {
 public:
  // Starts opening `path`; false when an open is already running.
  bool start(const std::filesystem::path& path, double crease_degrees);
  bool loading() const { return future_.valid(); }
  // The finished open, once (bad input and internal errors become LoadedScene::error).
  std::optional<LoadedScene> take();
  const std::string& path() const { return path_; }
  double seconds() const;  // since start()

 private:
  std::future<LoadedScene> future_;
  std::string path_;
  std::chrono::steady_clock::time_point since_;
};

// The recent files, newest first, at most ten, kept in a text file (one path a line).
class RecentFiles {
 public:
  explicit RecentFiles(std::filesystem::path file) : file_(std::move(file)) {}
  void load();  // a missing file is an empty list
  // Moves `p` (made absolute) to the front and stores the list; a failure to store it is
  // ignored (the list is a convenience).
  void push(const std::filesystem::path& p);
  const std::vector<std::filesystem::path>& list() const { return list_; }

 private:
  std::filesystem::path file_;
  std::vector<std::filesystem::path> list_;
};

}  // namespace geotext::editor
