// The base mesh's own exact self-intersection check (see the header).
#include "core/project/base_check.h"

#include <algorithm>
#include <filesystem>
#include <utility>

#include "core/base/errors.h"
#include "core/base/format_number.h"
#include "core/base/timing.h"
#include "core/patch/find_intersections.h"

namespace geotext {

// The topology is read off the halfedges here, in one pass without a sort (the triangle-list
// check would sort every edge again on the check's thread); only the pair test needs a copy.
BaseCheckTask::BaseCheckTask(const Mesh& mesh) { copy(mesh); }

BaseCheckTask::BaseCheckTask(const Mesh& mesh, ReadWhenStarted) : unread_(&mesh) {}

void BaseCheckTask::copy(const Mesh& mesh) {
  topology_ = check_topology(mesh);
  positions_.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) positions_.push_back(to_glm(mesh.point(v)));
  triangles_.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) triangles_.push_back(face_corners(mesh, f));
}

BaseCheckTask::~BaseCheckTask() {
  cancel_ = true;
  if (future_.valid()) future_.wait();  // Cancelled is stored in the future, not rethrown
}

void BaseCheckTask::start() {
  std::call_once(started_, [this] {
    future_ = std::async(std::launch::async, [this] {
                const auto t0 = Clock::now();
                if (unread_) copy(*std::exchange(unread_, nullptr));
                BaseCheck check;
                check.topology = topology_;
                check.intersecting = find_intersections(positions_, triangles_, 0, &cancel_);
                check.ms = ms_since(t0);
                return check;
              }).share();
    has_future_.store(true, std::memory_order_release);
  });
}

bool BaseCheckTask::ready() const {
  return has_future_.load(std::memory_order_acquire) && future_.valid() &&
         future_.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

const BaseCheck& BaseCheckTask::result() {
  start();
  return future_.get();
}

std::vector<std::pair<int, int>> kept_base_intersections(const BaseCheck& check,
                                                         const std::vector<int>& replaced) {
  // Most bases have no pair at all: then nothing is looked up (this runs on every build).
  if (replaced.empty() || check.intersecting.empty()) return check.intersecting;
  std::vector<int> gone = replaced;
  if (!std::is_sorted(gone.begin(), gone.end())) std::sort(gone.begin(), gone.end());
  auto is_gone = [&](int f) { return std::binary_search(gone.begin(), gone.end(), f); };
  std::vector<std::pair<int, int>> out;
  for (const auto& p : check.intersecting)
    if (!is_gone(p.first) && !is_gone(p.second)) out.push_back(p);
  return out;
}

std::string describe_base_intersections(const Mesh& mesh, const std::string& file,
                                        const std::vector<std::pair<int, int>>& pairs) {
  GEOTEXT_ASSERT(!pairs.empty(), "describe_base_intersections needs a pair");
  const auto [a, b] = pairs.front();
  Vec3 c(0.0);
  for (auto v : mesh.fv_range(OpenMesh::FaceHandle(a))) c += to_glm(mesh.point(v)) / 3.0;
  std::string where = a == b ? "face " + std::to_string(a) + " is degenerate"
                             : "faces " + std::to_string(a) + " and " + std::to_string(b) +
                                   " intersect";
  const std::string name =
      file.empty() ? "the input mesh" : "the input mesh (" + std::filesystem::path(file).filename().string() + ")";
  return name + " is not a valid solid: " + std::to_string(pairs.size()) +
         (pairs.size() == 1 ? " pair" : " pairs") + " of its own faces intersect (exact check; " +
         where + " near " + format_number(c.x) + ", " + format_number(c.y) + ", " +
         format_number(c.z) + ")";
}

}  // namespace geotext
