// Layout benchmark: 'B' and "GeoText", static and dynamic mapping (control point
// mapping + geodesic outlines + self-intersection and collision avoidance), on a ~16k and a
// ~350k-face mesh, in the paper's columns. The placement curve is built once, outside the
// timed loop, and measured on its own. Results: docs/BENCHMARKS.md, section "Layout".
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "core/font/shape_text.h"
#include "core/geodesic/surface_query.h"
#include "core/layout/layout_text.h"
#include "core/mesh/make_shapes.h"

namespace geotext {
namespace {

// Noisy UV spheres of radius 1: 2 * segments * (rings - 1) faces.
struct Scene {
  Mesh mesh;
  MeshGeometry geom;
  std::vector<SurfacePoint> points;
  PlacementCurve curve;
};

const Scene& scene(int faces_k) {
  static std::map<int, std::unique_ptr<Scene>> cache;
  auto& s = cache[faces_k];
  if (!s) {
    s = std::make_unique<Scene>();
    const int segments = faces_k == 16 ? 128 : 600, rings = faces_k == 16 ? 64 : 292;
    s->mesh = make_uv_sphere({.radius = 1.0, .segments = segments, .rings = rings});
    displace_noise(s->mesh, {.amplitude = 0.01, .frequency = 3, .seed = 1});
    s->geom = make_mesh_geometry(s->mesh);
    const SurfaceQuery q(s->mesh);
    for (double a : {-0.5, 0.0, 0.5})
      s->points.push_back(q.closest_point(Vec3(std::cos(a), std::sin(a), 0.25) * 1.2).point);
    s->curve = make_placement_curve(s->geom, s->points);
  }
  return *s;
}

const GlyphRun& run(const std::string& text) {
  static const Font font = load_font("");
  static std::map<std::string, GlyphRun> cache;
  auto it = cache.find(text);
  if (it == cache.end()) it = cache.emplace(text, shape_text(font, text)).first;
  return it->second;
}

void BM_Layout(benchmark::State& state, int faces_k, std::string text, Mapping mapping) {
  const Scene& sc = scene(faces_k);
  LayoutOptions opt;
  opt.size = 0.15;
  opt.mapping = mapping;
  opt.align = Align::Center;
  LayoutTimings sum;
  int n = 0;
  for (auto _ : state) {
    LayoutTimings tm;
    MappedText mt = layout_text(sc.geom, sc.curve, run(text), opt, &tm);
    benchmark::DoNotOptimize(mt);
    sum.mapping_ms += tm.mapping_ms;
    sum.curves_ms += tm.curves_ms;
    sum.self_intersection_ms += tm.self_intersection_ms;
    sum.collision_ms += tm.collision_ms;
    sum.outline_points = tm.outline_points;
    sum.shifted_glyphs = tm.shifted_glyphs;
    ++n;
  }
  state.counters["faces"] = sc.geom.num_faces;
  state.counters["mapping_ms"] = sum.mapping_ms / n;
  state.counters["curves_ms"] = sum.curves_ms / n;
  state.counters["selfint_ms"] = sum.self_intersection_ms / n;
  state.counters["collision_ms"] = sum.collision_ms / n;
  state.counters["points"] = sum.outline_points;
  state.counters["shifted"] = sum.shifted_glyphs;
}

void BM_PlacementCurve(benchmark::State& state, int faces_k) {
  const Scene& sc = scene(faces_k);
  for (auto _ : state) benchmark::DoNotOptimize(make_placement_curve(sc.geom, sc.points));
  state.counters["faces"] = sc.geom.num_faces;
  state.counters["length"] = sc.curve.length;
}

}  // namespace

BENCHMARK_CAPTURE(BM_PlacementCurve, 16k, 16)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlacementCurve, 350k, 350)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Layout, B_static_16k, 16, "B", Mapping::Static)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Layout, B_dynamic_16k, 16, "B", Mapping::Dynamic)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Layout, GeoText_static_16k, 16, "GeoText", Mapping::Static)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Layout, GeoText_dynamic_16k, 16, "GeoText", Mapping::Dynamic)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Layout, B_static_350k, 350, "B", Mapping::Static)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Layout, B_dynamic_350k, 350, "B", Mapping::Dynamic)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Layout, GeoText_static_350k, 350, "GeoText", Mapping::Static)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Layout, GeoText_dynamic_350k, 350, "GeoText", Mapping::Dynamic)->Unit(benchmark::kMillisecond);

}  // namespace geotext

BENCHMARK_MAIN();
