// The base mesh's own exact check (docs/ARCHITECTURE.md, "Output checks"). An emboss,
// engraving or imprint keeps every base face the text does not replace, so its output is a
// valid solid only where the base is one: a base whose own faces intersect gives an output
// that intersects there too, however valid the text. The local patch check leaves pairs of
// two base faces out, so this is the one place they are found: the same exact pair test
// (core/patch/find_intersections.h) over the whole mesh, once per loaded mesh, on a thread of
// its own so that it overlaps the first build.
#pragma once

#include <array>
#include <atomic>
#include <future>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/check_topology.h"
#include "core/mesh/mesh.h"

namespace geotext {

struct BaseCheck {
  // Intersecting face pairs (i, j), i <= j, sorted; (i, i): face i is degenerate.
  std::vector<std::pair<int, int>> intersecting;
  // Closed, manifold, boundary edges, pieces: what the output check starts from, so that it
  // only looks at what the patch changes (check_output_local).
  TopologyCheck topology;
  double ms = 0.0;  // how long the check took
};

// Runs the check of one mesh at most once. Thread-safe. It keeps its own copy of the mesh's
// positions and triangles, so the mesh may move or go while the check runs.
class BaseCheckTask {
 public:
  // Copies the mesh now.
  explicit BaseCheckTask(const Mesh& mesh);
  // Reads `mesh` on the check's own thread once started, so that the caller's thread does not
  // wait for the copy: `mesh` must outlive the task and not change (PipelineMesh owns both).
  struct ReadWhenStarted {};
  BaseCheckTask(const Mesh& mesh, ReadWhenStarted);
  ~BaseCheckTask();  // a check still running is cancelled and waited for
  BaseCheckTask(const BaseCheckTask&) = delete;
  BaseCheckTask& operator=(const BaseCheckTask&) = delete;

  void start();              // begins the check in the background; later calls do nothing
  bool ready() const;        // started and finished: result() returns at once
  const BaseCheck& result();  // the check (started here when it was not); waits for it

 private:
  void copy(const Mesh& mesh);

  const Mesh* unread_ = nullptr;  // the mesh still to copy (ReadWhenStarted)
  TopologyCheck topology_;
  std::vector<Vec3> positions_;
  std::vector<std::array<int, 3>> triangles_;
  std::atomic<bool> cancel_{false};
  std::once_flag started_;
  std::shared_future<BaseCheck> future_;  // written once, inside started_
  std::atomic<bool> has_future_{false};   // future_ is written: ready() may read it
};

// The base's pairs that stay in an output replacing the faces `replaced` (neither face
// replaced), sorted as in BaseCheck.
std::vector<std::pair<int, int>> kept_base_intersections(const BaseCheck& check,
                                                         const std::vector<int>& replaced);

// "the input mesh (FILE) is not a valid solid: N pairs of its own faces intersect, faces A
// and B near (x, y, z) first" for `pairs` (not empty) of `mesh`; `file` may be "".
std::string describe_base_intersections(const Mesh& mesh, const std::string& file,
                                        const std::vector<std::pair<int, int>>& pairs);

}  // namespace geotext
