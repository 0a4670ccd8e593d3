#include "core/project/write_outputs.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <chrono>
#include <string>
#include <vector>

#include "core/base/errors.h"
#include "core/export/save_file_atomic.h"
#include "core/export/save_mesh.h"
#include "core/mesh/load_mesh.h"
#include "core/export/write_3mf.h"
#include "core/project/model_parts.h"
#include "core/project/outlines_json.h"

namespace geotext {
namespace {

namespace fs = std::filesystem;

std::string lower_extension(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void check_one(const char* option, const fs::path& path) {
  if (path.empty()) return;
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw IoError(std::string(option) + " '" + path.string() + "' is a directory, not a file");
  fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  if (!fs::is_directory(folder, ec))
    throw IoError(std::string(option) + " '" + path.string() + "': folder '" + folder.string() +
                  "' does not exist");
  if (::access(folder.c_str(), W_OK) != 0)
    throw IoError(std::string(option) + " '" + path.string() + "': folder '" + folder.string() +
                  "' is not writable");
}

// Temporaries of the JSON outputs, renamed onto their targets once everything is written.
class Staged {
 public:
  ~Staged() {
    std::error_code ec;
    for (const auto& [tmp, target] : files_) fs::remove(tmp, ec);
  }
  void add(const fs::path& target, const std::string& bytes) {
    static std::atomic<unsigned> counter{0};
    fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".geotext-tmp-" +
                                           std::to_string(::getpid()) + "-" +
                                           std::to_string(counter++));
    files_.emplace_back(tmp, target);  // registered first, so a partial temp is removed too
    save_file_atomic(tmp, bytes);
  }
  // Renames every temporary onto its target. Renames within a folder do not fail for want
  // of space; if one still fails, the targets already renamed are removed.
  void commit() {
    std::vector<fs::path> done;
    for (const auto& [tmp, target] : files_) {
      std::error_code ec;
      fs::rename(tmp, target, ec);
      if (ec) {
        for (const auto& d : done) fs::remove(d, ec);
        throw IoError("cannot write '" + target.string() + "': " + ec.message());
      }
      done.push_back(target);
    }
    files_.clear();
  }

 private:
  std::vector<std::pair<fs::path, fs::path>> files_;
};

}  // namespace

void check_output_paths(const OutputPaths& paths) {
  if (!paths.mesh.empty()) {
    std::vector<std::string> exts = mesh_extensions();
    exts.push_back(".3mf");  // written, not read
    std::string ext = lower_extension(paths.mesh);
    if (std::find(exts.begin(), exts.end(), ext) == exts.end()) {
      std::string list;
      for (const auto& e : exts) list += (list.empty() ? "" : " ") + e;
      throw IoError("--out '" + paths.mesh.string() + "': unknown mesh format '" + ext +
                    "' (use one of " + list + ")");
    }
  }
  const std::pair<const char*, const fs::path*> all[] = {{"--out", &paths.mesh},
                                                         {"--outlines", &paths.outlines},
                                                         {"--report", &paths.report},
                                                         {"--save-project", &paths.project}};
  for (size_t i = 0; i < std::size(all); ++i) {
    check_one(all[i].first, *all[i].second);
    for (size_t j = 0; j < i; ++j)
      if (!all[i].second->empty() && !all[j].second->empty() &&
          fs::weakly_canonical(*all[i].second) == fs::weakly_canonical(*all[j].second))
        throw IoError(std::string(all[j].first) + " and " + all[i].first + " name the same file '" +
                      all[i].second->string() + "'");
  }
}

bool wants_text_parts(const OutputPaths& paths) { return is_3mf_path(paths.mesh); }

void write_outputs(const OutputPaths& paths, const PipelineMesh& mesh, PipelineResult& result,
                   const Project& project) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  Report& report = result.report;
  Staged staged;
  if (!paths.outlines.empty()) {
    std::vector<const MappedText*> texts;
    for (const auto& item : result.items) texts.push_back(&item.text);
    staged.add(paths.outlines, outlines_to_json(mesh.geometry, texts).dump(1) + "\n");
    report.outputs.push_back(paths.outlines.string());
  }
  if (!paths.project.empty()) {
    std::error_code ec;
    auto base = fs::absolute(paths.project, ec).parent_path();
    staged.add(paths.project, project_to_json(project, base).dump(2) + "\n");
    report.outputs.push_back(paths.project.string());
  }
  // The mesh goes straight to its target (save_mesh is atomic itself, and OBJ brings a .mtl
  // named after it); if anything after it fails, it is removed again.
  std::vector<fs::path> written;
  struct Cleanup {
    std::vector<fs::path>& files;
    bool armed = true;
    ~Cleanup() {
      std::error_code ec;
      if (armed)
        for (const auto& f : files) fs::remove(f, ec);
    }
  } cleanup{written};
  if (wants_text_parts(paths)) {
    ModelParts parts;
    make_model_parts(mesh, result, project.items, project.unit, parts);
    save_3mf(paths.mesh, parts.file);
    written.push_back(paths.mesh);
    report.outputs.push_back(paths.mesh.string());
  } else if (!paths.mesh.empty()) {
    std::error_code ec;
    fs::path mtl = paths.mesh;
    mtl.replace_extension(".mtl");
    const bool mtl_existed = fs::exists(mtl, ec);
    SaveOptions opt;
    opt.text_faces = result.output_text_faces;
    save_mesh(paths.mesh, result.output, opt);
    written.push_back(paths.mesh);
    if (!mtl_existed && fs::exists(mtl, ec)) written.push_back(mtl);
    report.outputs.push_back(paths.mesh.string());
  }
  if (!paths.report.empty()) {
    report.outputs.push_back(paths.report.string());
    report.times.export_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    staged.add(paths.report, to_json(report).dump(2) + "\n");
  }
  staged.commit();
  cleanup.armed = false;
  report.times.export_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string summary_line(const PipelineResult& result, const OutputPaths& paths) {
  const Report& r = result.report;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%d glyphs, %d text faces, %d output faces", r.counts.glyphs,
                r.counts.text_faces, r.counts.output_faces);
  std::string line = buf;
  if (r.output.checked)
    line += std::string(r.output.closed ? ", closed" : ", open") +
            (r.output.manifold ? ", manifold" : ", NOT manifold") +
            (r.output.oriented ? "" : ", NOT consistently oriented");
  line += r.valid_solid ? ", no self-intersection (exact check)" : ", SELF-INTERSECTING";
  std::snprintf(buf, sizeof buf, "; %.1f ms (load %.1f ms, export %.1f ms)", r.times.total_ms,
                r.times.load_ms, r.times.export_ms);
  line += buf;
  if (!paths.mesh.empty()) line += "; wrote " + paths.mesh.string();
  if (!r.warnings.empty()) line += "; " + std::to_string(r.warnings.size()) + " warnings";
  return line;
}

void refuse_invalid_solid(const PipelineResult& result, bool allow) {
  if (allow || result.report.valid_solid) return;
  throw InputError(result.report.invalid_reason +
                   "; nothing was written (--allow-intersections writes it anyway)");
}

}  // namespace geotext
