// Geodesic toolkit benchmarks: straightest-geodesic trace and local shortest path
// at 1 %, 5 % and 20 % of the bounding-box diagonal on icospheres of ~20k, ~330k and ~1.3M
// faces. Cost must follow the path's length, not the mesh size. Results: docs/BENCHMARKS.md.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>

#include "core/geodesic/shortest_path.h"
#include "core/geodesic/trace_geodesic.h"
#include "core/mesh/make_shapes.h"

namespace geotext {
namespace {

// Icosphere levels 5, 7, 8: 20,480, 327,680 and 1,310,720 faces.
const MeshGeometry& sphere(int level) {
  static std::map<int, std::unique_ptr<MeshGeometry>> cache;
  auto& g = cache[level];
  if (!g) g = std::make_unique<MeshGeometry>(make_mesh_geometry(make_icosphere({.radius = 1, .subdivisions = level})));
  return *g;
}

SurfacePoint random_point(const MeshGeometry& g, std::mt19937& rng) {
  std::uniform_int_distribution<int> face(0, g.num_faces - 1);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  SurfacePoint p;
  p.face = face(rng);
  p.bary = Vec3(u(rng), u(rng), u(rng));
  p.bary /= p.bary.x + p.bary.y + p.bary.z;
  return classify(g, p);
}

struct Query {
  SurfacePoint a, b;
  Vec2 dir;
};

// Pairs a geodesic distance `frac` * bbox diagonal apart (b traced from a).
std::vector<Query> queries(const MeshGeometry& g, double frac) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> ang(0.0, 6.283185307179586);
  std::vector<Query> q;
  const double len = frac * g.bbox.diagonal();
  while (q.size() < 256) {
    const SurfacePoint a = random_point(g, rng);
    const double t = ang(rng);
    const Vec2 d(std::cos(t), std::sin(t));
    const TraceResult r = trace_geodesic(g, a, d, len);
    q.push_back({a, r.end, d});
  }
  return q;
}

void BM_Trace(benchmark::State& state) {
  const MeshGeometry& g = sphere(static_cast<int>(state.range(0)));
  const double frac = state.range(1) / 100.0;
  const auto q = queries(g, frac);
  const double len = frac * g.bbox.diagonal();
  size_t i = 0;
  long steps = 0;
  for (auto _ : state) {
    const Query& x = q[i++ % q.size()];
    const TraceResult r = trace_geodesic(g, x.a, x.dir, len);
    steps += r.steps;
    benchmark::DoNotOptimize(r.end);
  }
  state.counters["faces"] = g.num_faces;
  state.counters["crossings"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
}

void BM_ShortestPath(benchmark::State& state) {
  const MeshGeometry& g = sphere(static_cast<int>(state.range(0)));
  const auto q = queries(g, state.range(1) / 100.0);
  size_t i = 0;
  long visited = 0, points = 0;
  for (auto _ : state) {
    const Query& x = q[i++ % q.size()];
    const PathResult r = shortest_path(g, x.a, x.b);
    visited += r.visited_faces;
    points += static_cast<long>(r.path.points.size());
    benchmark::DoNotOptimize(r.length);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["faces"] = g.num_faces;
  state.counters["visited"] = static_cast<double>(visited) / n;
  state.counters["path_points"] = static_cast<double>(points) / n;
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int level : {5, 7, 8})
    for (int pct : {1, 5, 20}) b->Args({level, pct});
  b->ArgNames({"level", "pct"})->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_Trace)->Apply(sizes);
BENCHMARK(BM_ShortestPath)->Apply(sizes);

}  // namespace
}  // namespace geotext

BENCHMARK_MAIN();
