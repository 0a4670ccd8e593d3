// Cut + build for a fixed 'B'-like glyph (outer outline and two holes) on planes of growing
// size with the same cell size, so the text covers the same faces: every step but the final
// copy (apply_patch) and the face-box scan of the self-intersection check must stay flat.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "core/patch/apply_patch.h"
#include "core/patch/build_text.h"
#include "core/mesh/make_shapes.h"
#include "tests/core/cut/contour_fixture.h"

namespace geotext {
namespace {

struct Scene {
  Mesh mesh;
  std::unique_ptr<test::ContourFixture> fx;
};

// Planes of n x n cells of 0.25 (2 n^2 faces), the glyph in the middle: about 24 x 16 cells.
Scene& scene(int n) {
  static std::map<int, std::unique_ptr<Scene>> cache;
  auto& s = cache[n];
  if (!s) {
    s = std::make_unique<Scene>();
    s->mesh = make_plane({0.25 * n, 0.25 * n, n, n, 0.0, 1});
    s->fx = std::make_unique<test::ContourFixture>(s->mesh);
    s->fx->polygon(test::at_height(test::b_outer(), 0), +1);
    s->fx->polygon(test::at_height(test::b_hole_low(), 0), -1);
    s->fx->polygon(test::at_height(test::b_hole_high(), 0), -1);
  }
  return *s;
}

void report(benchmark::State& state, const Scene& s, const BuildReport& rep) {
  state.counters["mesh_faces"] = static_cast<double>(s.mesh.n_faces());
  state.counters["faces_cut"] = rep.faces_cut;
  state.counters["T_F"] = rep.text_faces;
  state.counters["V_pair"] = rep.v_pair;
  state.counters["ms_cut"] = rep.ms_cut;
  state.counters["ms_label"] = rep.ms_label;
  state.counters["ms_offset"] = rep.ms_offset;
  state.counters["ms_checks"] = rep.ms_checks;
  state.counters["ms_selfx"] = rep.ms_self_intersection;
}

// Cut, label, offset and the local checks (no self-intersection scan).
void BM_CutAndBuild(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  BuildOptions opt;
  opt.offset = 0.1;
  opt.check_self_intersections = false;
  BuildReport rep;
  for (auto _ : state) benchmark::DoNotOptimize(build_text(s.mesh, s.fx->geom, s.fx->all(), opt, &rep));
  report(state, s, rep);
}

// The same with the self-intersection test (scans the face boxes of the whole mesh).
void BM_CutAndBuildChecked(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  BuildOptions opt;
  opt.offset = 0.1;
  BuildReport rep;
  for (auto _ : state) benchmark::DoNotOptimize(build_text(s.mesh, s.fx->geom, s.fx->all(), opt, &rep));
  report(state, s, rep);
}

// The final copy: base minus replaced plus patch, as an OpenMesh mesh.
void BM_ApplyPatch(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  BuildOptions opt;
  opt.offset = 0.1;
  opt.check_self_intersections = false;
  TextPatch patch = build_text(s.mesh, s.fx->geom, s.fx->all(), opt);
  for (auto _ : state) benchmark::DoNotOptimize(apply_patch(s.mesh, patch));
  state.counters["mesh_faces"] = static_cast<double>(s.mesh.n_faces());
}

BENCHMARK(BM_CutAndBuild)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CutAndBuildChecked)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ApplyPatch)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace geotext

BENCHMARK_MAIN();
