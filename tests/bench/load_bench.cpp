// Opening a model, stage by stage: reading a binary PLY into the mesh (parse, weld, orient,
// connectivity), the geodesic cache, the picking BVH, the base's exact check, and the whole
// of load_pipeline_mesh as the CLI and the editor call it. Icospheres of 20k to 1.3M faces
// (written once as binary PLY) show how each stage scales; the 346k and 1.4M armadillo
// (docs/BENCHMARKS.md) are added when ../shared/meshes is present.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "core/export/save_mesh.h"
#include "core/geodesic/mesh_geometry.h"
#include "core/geodesic/surface_query.h"
#include "core/mesh/load_mesh.h"
#include "core/mesh/make_shapes.h"
#include "core/project/base_check.h"
#include "core/project/pipeline.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

namespace fs = std::filesystem;

// Model k: icospheres of level 5..8 (0..3), then the armadillo split once (4) and twice (5).
const fs::path& model(int k) {
  static std::map<int, fs::path> files;
  auto& f = files[k];
  if (f.empty()) {
    const fs::path dir = test::make_temp_dir("load_bench");
    Mesh m;
    if (k < 4) {
      m = make_icosphere({.radius = 1, .subdivisions = 5 + k});
    } else {
      const fs::path arm = test::test_meshes_location() / "armadillo_43k.ply";
      if (!fs::exists(arm)) return f;
      m = subdivide_midpoint(load_mesh(arm).mesh);
      if (k == 5) m = subdivide_midpoint(m);
    }
    f = dir / ("model_" + std::to_string(k) + ".ply");
    save_mesh(f, m);
  }
  return f;
}

bool skip_missing(benchmark::State& state, const fs::path& f) {
  if (!f.empty()) return false;
  state.SkipWithError("../shared/meshes/armadillo_43k.ply is not here");
  return true;
}

void faces_counter(benchmark::State& state, const Mesh& m) {
  state.counters["faces"] = static_cast<double>(m.n_faces());
}

void BM_ReadMesh(benchmark::State& state) {
  const fs::path& f = model(static_cast<int>(state.range(0)));
  if (skip_missing(state, f)) return;
  Mesh m;
  for (auto _ : state) load_mesh(f, m);
  faces_counter(state, m);
}

void BM_MeshGeometry(benchmark::State& state) {
  const fs::path& f = model(static_cast<int>(state.range(0)));
  if (skip_missing(state, f)) return;
  const LoadedMesh m = load_mesh(f);
  for (auto _ : state) benchmark::DoNotOptimize(make_mesh_geometry(m.mesh));
  faces_counter(state, m.mesh);
}

void BM_SurfaceQuery(benchmark::State& state) {
  const fs::path& f = model(static_cast<int>(state.range(0)));
  if (skip_missing(state, f)) return;
  const LoadedMesh m = load_mesh(f);
  for (auto _ : state) SurfaceQuery q(m.mesh);
  faces_counter(state, m.mesh);
}

void BM_BaseCheck(benchmark::State& state) {
  const fs::path& f = model(static_cast<int>(state.range(0)));
  if (skip_missing(state, f)) return;
  const LoadedMesh m = load_mesh(f);
  for (auto _ : state) {
    BaseCheckTask task(m.mesh);
    benchmark::DoNotOptimize(task.result().intersecting.size());
  }
  faces_counter(state, m.mesh);
}

// What `times_ms.load` measures: the file to a mesh with its caches (load_ms, the counter),
// alone or with the base check started once they are built, as emboss and build do (the
// check is cancelled after each run, which the wall time includes; its own time is
// BM_BaseCheck).
void load_pipeline_mesh_timed(benchmark::State& state, bool start_base_check) {
  const fs::path& f = model(static_cast<int>(state.range(0)));
  if (skip_missing(state, f)) return;
  double faces = 0, load_ms = 0;
  for (auto _ : state) {
    auto pm = load_pipeline_mesh(f, start_base_check);
    faces = static_cast<double>(pm->mesh.n_faces());
    load_ms = pm->load_ms;
  }
  state.counters["faces"] = faces;
  state.counters["load_ms"] = load_ms;
}
void BM_LoadPipelineMesh(benchmark::State& state) { load_pipeline_mesh_timed(state, false); }
void BM_LoadPipelineMeshStartingBaseCheck(benchmark::State& state) { load_pipeline_mesh_timed(state, true); }

// At least a second per row, so that even the 1.3M-face rows time a batch of several
// iterations after Google Benchmark's first trial one, like the small rows: the ratios then
// show how the work grows, not the first touch of fresh pages (one trial iteration of the
// 1.3M icosphere took 500-750 ms, the batches after it 332).
#define LOAD_MODELS(bm) \
  BENCHMARK(bm)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0)
LOAD_MODELS(BM_ReadMesh);
LOAD_MODELS(BM_MeshGeometry);
LOAD_MODELS(BM_SurfaceQuery);
LOAD_MODELS(BM_BaseCheck);
LOAD_MODELS(BM_LoadPipelineMesh);
LOAD_MODELS(BM_LoadPipelineMeshStartingBaseCheck);

}  // namespace
}  // namespace geotext

BENCHMARK_MAIN();
