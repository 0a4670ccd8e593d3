#include "editor/app/scene_files.h"

#include <algorithm>
#include <fstream>
#include <system_error>

#include "core/base/errors.h"
#include "core/export/save_file_atomic.h"
#include "editor/app/commands.h"

namespace geotext::editor {
namespace fs = std::filesystem;

namespace {

bool is_project_file(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext == ".json";
}

}  // namespace

LoadedScene load_scene(const fs::path& path, double crease_degrees) {
  LoadedScene s;
  if (is_project_file(path)) {
    s.project = load_project(path);
    s.project_file = fs::absolute(path);
    s.mesh = load_pipeline_mesh(s.project.mesh);
  } else {
    s.mesh = load_pipeline_mesh(path);
    s.project.mesh = fs::absolute(path);
    s.project.items.push_back(default_item(s.mesh->geometry.bbox.diagonal()));
  }
  s.crease = crease_normals(s.mesh->geometry, crease_degrees);
  return s;
}

bool SceneLoader::start(const fs::path& path, double crease_degrees) {
  if (future_.valid()) return false;
  path_ = path.string();
  since_ = std::chrono::steady_clock::now();
  future_ = std::async(std::launch::async, [path, crease_degrees] {
    try {
      return load_scene(path, crease_degrees);
    } catch (const InputError& e) {
      LoadedScene s;
      s.error = e.what();
      return s;
    } catch (const std::exception& e) {
      LoadedScene s;
      s.error = std::string("internal error: ") + e.what();
      return s;
    }
  });
  return true;
}

std::optional<LoadedScene> SceneLoader::take() {
  if (!future_.valid() || future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return std::nullopt;
  return future_.get();
}

double SceneLoader::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since_).count();
}

void RecentFiles::load() {
  list_.clear();
  std::ifstream in(file_);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) list_.emplace_back(line);
}

void RecentFiles::push(const fs::path& p) {
  if (p.empty()) return;
  const fs::path a = fs::absolute(p);
  std::erase(list_, a);
  list_.insert(list_.begin(), a);
  if (list_.size() > 10) list_.resize(10);
  std::string text;
  for (const auto& r : list_) text += r.string() + "\n";
  try {
    std::error_code ec;
    fs::create_directories(file_.parent_path(), ec);
    save_file_atomic(file_, text);
  } catch (const InputError&) {
    // The recent list is a convenience; failing to store it must not disturb the user.
  }
}

}  // namespace geotext::editor
