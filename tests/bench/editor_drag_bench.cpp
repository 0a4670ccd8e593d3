// The editor's UI-thread work per step of a curve-point drag on a ~350k-face model
// (the layout preview must keep up with the mouse on a 350k-face model). One
// iteration is one mouse move of the drag, doing what EditorApp::frame() does on the UI
// thread without GL: the cursor ray and Embree pick, the move-point edit on the document
// (inside the drag's gesture), the layout preview (LivePreview: snap, placement curve,
// layout; the shaped text is kept), the build request's item list, and the overlay lines.
// The GPU upload of those lines and the draw are not here (the interactive frame log is:
// GEOTEXT_FRAME_LOG). BM_WorkerBuild times the build worker's run for the same item, from
// the preview's front (as BuildJob gets it) and from scratch. Results: docs/BENCHMARKS.md,
// "Editor: live preview on 350k faces".
//
// The model is the 346k armadillo of the paper benchmark (armadillo_43k.ply of the test meshes
// split once) when present, else a noisy icosphere of 327,680 faces. The cursor moves the
// middle of three curve points of "GeoText" along a small ellipse on screen (60 steps,
// 1600x1000 view framed on the model), so every step moves the point to a new surface spot.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numeric>

#include "core/base/errors.h"
#include "core/base/timing.h"
#include "core/font/shape_text.h"
#include "editor/app/build_job.h"
#include "editor/app/camera.h"
#include "editor/app/commands.h"
#include "editor/app/document.h"
#include "editor/app/frame_log.h"
#include "editor/app/live_preview.h"
#include "editor/app/preview_overlay.h"
#include "tests/bench/bench_models.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

constexpr double kWidth = 1600, kHeight = 1000;
constexpr int kSteps = 60;

struct DragScene {
  std::string model;
  std::shared_ptr<const PipelineMesh> mesh;
  ProjectItem item;  // "GeoText" on three points
  editor::Camera camera;
  std::vector<std::pair<double, double>> cursor;  // the drag's screen positions
};

const DragScene& scene() {
  static std::unique_ptr<DragScene> s;
  if (s) return *s;
  s = std::make_unique<DragScene>();
  const bool arm = std::filesystem::exists(test::test_meshes_dir() / "armadillo_43k.ply");
  bench::BenchModel m = bench::make_bench_model(arm ? "armadillo_346k" : "noisy_sphere_328k");
  s->model = m.name;
  s->mesh = make_pipeline_mesh(std::move(m.mesh), m.name);
  const PipelineMesh& pm = *s->mesh;
  s->item = editor::default_item(pm.geometry.bbox.diagonal());
  s->item.size = m.placement.word_size;
  s->item.align = Align::Center;
  for (const Vec3& p : m.placement.curve) {
    SnapResult snap = pm.query.closest_point(p);
    s->item.curve.push_back(editor::curve_point(snap.point, position(pm.geometry, snap.point)));
  }
  editor::frame_box(s->camera, pm.geometry.bbox);
  editor::set_standard_view(s->camera, editor::StandardView::Front);  // facing +z, like the rays
  const Vec3 mid = editor::project_to_screen(s->camera, s->item.curve[1].position, kWidth, kHeight);
  for (int k = 0; k < kSteps; ++k) {
    const double a = 2 * M_PI * k / kSteps;
    s->cursor.push_back({mid.x + 12 * std::sin(a), mid.y + 25 * (1 - std::cos(a))});
  }
  return *s;
}

// Per-step figures, milliseconds on the calling (UI) thread: wall time per stage, and the
// thread's CPU time for the whole step (on a loaded VM wall time includes waiting for a core).
struct StepTimes {
  std::vector<double> total, cpu, pick, edit, preview, overlay, request;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())));
  return v[i];
}

void report(benchmark::State& state, const StepTimes& t, const editor::LivePreview& live,
            int64_t steps) {
  state.counters["faces"] = static_cast<double>(scene().mesh->geometry.num_faces);
  state.counters["median_ms"] = percentile(t.total, 0.5);
  state.counters["p95_ms"] = percentile(t.total, 0.95);
  state.counters["max_ms"] = percentile(t.total, 1.0);
  state.counters["cpu_median_ms"] = percentile(t.cpu, 0.5);
  state.counters["cpu_p95_ms"] = percentile(t.cpu, 0.95);
  state.counters["pick_ms"] = percentile(t.pick, 0.5);
  state.counters["edit_ms"] = percentile(t.edit, 0.5);
  state.counters["preview_ms"] = percentile(t.preview, 0.5);
  state.counters["overlay_ms"] = percentile(t.overlay, 0.5);
  state.counters["request_ms"] = percentile(t.request, 0.5);
  // Per step: 1 curve and 1 layout, and no re-shaping after the first step.
  state.counters["curves_per_step"] = static_cast<double>(live.counters().curves) / double(steps);
  state.counters["shapes"] = static_cast<double>(live.counters().shapes);
  const auto& pv = live.previews();
  state.counters["text_ok"] = !pv.empty() && pv[0]->complete();
  state.SetLabel(scene().model);
}

// with_worker: the build worker gets a request every step, as in the editor, so its
// cut-and-offset runs compete with the UI thread for the machine's cores.
void BM_DragStep(benchmark::State& state, bool with_worker) {
  const DragScene& sc = scene();
  const PipelineMesh& pm = *sc.mesh;
  editor::EditorDocument doc;
  Project project;
  project.items.push_back(sc.item);
  doc.reset(project);
  editor::LivePreview live;
  live.update(pm, doc.project().items);  // the state before the drag
  editor::OverlayLines overlay;
  editor::OverlayView view;
  view.selected_point = 1;
  std::unique_ptr<editor::BuildJob> job;
  if (with_worker) job = std::make_unique<editor::BuildJob>();
  doc.begin_gesture("move curve point");
  StepTimes t;
  int64_t step = 0;
  for (auto _ : state) {
    const auto [x, y] = sc.cursor[static_cast<size_t>(step % kSteps)];
    const double c0 = editor::thread_cpu_ms();
    auto t0 = Clock::now();
    const editor::Ray ray = editor::cursor_ray(sc.camera, x, y, kWidth, kHeight);
    auto hit = pm.query.pick(ray.origin, ray.dir);
    auto t1 = Clock::now();
    if (!hit) state.SkipWithError("the drag left the model");
    if (hit) editor::move_point(doc, 0, 1, editor::curve_point(hit->point, hit->position));
    auto t2 = Clock::now();
    live.update(pm, doc.project().items);
    auto t3 = Clock::now();
    editor::BuildRequest req;
    req.mesh = sc.mesh;
    req.items = editor::buildable_items(doc.project().items, live.previews(), nullptr, &req.fronts);
    req.options.build_output = false;
    req.options.check_output = false;
    req.revision = doc.revision();
    if (job) job->request(std::move(req));
    auto t4 = Clock::now();
    if (hit) view.hover = hit->position;
    editor::build_overlay_lines(pm.geometry, doc.project().items, live.previews(), view, overlay);
    benchmark::DoNotOptimize(overlay.lines.data());
    auto t5 = Clock::now();
    t.cpu.push_back(editor::thread_cpu_ms() - c0);
    auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    t.total.push_back(ms(t0, t5));
    t.pick.push_back(ms(t0, t1));
    t.edit.push_back(ms(t1, t2));
    t.preview.push_back(ms(t2, t3));
    t.request.push_back(ms(t3, t4));
    t.overlay.push_back(ms(t4, t5));
    ++step;
  }
  doc.end_gesture();
  if (job) job->cancel();
  report(state, t, live, step);
  state.counters["undo_steps"] = doc.can_undo() ? 1 : 0;
}

// What dominates a drag step: the two preview stages LivePreview runs per step, each in
// the thread's CPU time (the shaped run is made once, as LivePreview keeps it).
void BM_DragStages(benchmark::State& state) {
  const DragScene& sc = scene();
  const PipelineMesh& pm = *sc.mesh;
  ProjectItem item = sc.item;
  FontCache fonts;
  const GlyphRun run = shape_item(fonts, item, editor::preview_front_options().shape);
  std::vector<double> curve, layout, outline_points;
  int64_t step = 0;
  for (auto _ : state) {
    const auto [x, y] = sc.cursor[static_cast<size_t>(step++ % kSteps)];
    const editor::Ray ray = editor::cursor_ray(sc.camera, x, y, kWidth, kHeight);
    if (auto hit = pm.query.pick(ray.origin, ray.dir))
      item.curve[1] = editor::curve_point(hit->point, hit->position);
    double c0 = editor::thread_cpu_ms();
    const ItemCurve ic = make_item_curve(pm, item);
    double c1 = editor::thread_cpu_ms();
    const MappedText text = layout_item(pm, item, ic.curve, run);
    double c2 = editor::thread_cpu_ms();
    curve.push_back(c1 - c0);
    layout.push_back(c2 - c1);
    size_t n = 0;
    for (const auto& g : text.glyphs)
      for (const auto& c : g.contours) n += c.path.points.size();
    outline_points.push_back(static_cast<double>(n));
  }
  state.counters["curve_cpu_ms"] = percentile(curve, 0.5);
  state.counters["curve_cpu_p95_ms"] = percentile(curve, 0.95);
  state.counters["layout_cpu_ms"] = percentile(layout, 0.5);
  state.counters["layout_cpu_p95_ms"] = percentile(layout, 0.95);
  state.counters["outline_points"] = percentile(outline_points, 0.5);
  state.SetLabel(sc.model);
}

// A frame while the mouse rests: nothing changed, so nothing is recomputed but the
// overlay lines.
void BM_IdleFrame(benchmark::State& state) {
  const DragScene& sc = scene();
  const PipelineMesh& pm = *sc.mesh;
  std::vector<ProjectItem> items{sc.item};
  editor::LivePreview live;
  live.update(pm, items);
  editor::OverlayLines overlay;
  editor::OverlayView view;
  StepTimes t;
  for (auto _ : state) {
    const double c0 = editor::thread_cpu_ms();
    auto t0 = Clock::now();
    live.update(pm, items);
    editor::build_overlay_lines(pm.geometry, items, live.previews(), view, overlay);
    benchmark::DoNotOptimize(overlay.lines.data());
    t.total.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    t.cpu.push_back(editor::thread_cpu_ms() - c0);
  }
  report(state, t, live, 1);
}

// The build worker's run for the dragged item, as the editor requests it (no output mesh),
// started from the preview's front (what BuildJob gets) or from scratch (snap, curve,
// shaping and layout again): the difference is the front half the worker no longer repeats.
void BM_WorkerBuild(benchmark::State& state, bool from_preview) {
  const DragScene& sc = scene();
  const PipelineMesh& pm = *sc.mesh;
  const std::vector<ProjectItem> items{sc.item};
  editor::LivePreview live;
  live.update(pm, items);
  std::vector<editor::ItemPreview> fronts;
  editor::buildable_items(items, live.previews(), nullptr, &fronts);
  if (fronts.size() != 1) state.SkipWithError("the item does not lay out");
  PipelineOptions po;
  po.build_output = false;
  po.check_output = false;
  FontCache fonts;  // the worker's own
  std::vector<double> wall, cpu;
  bool valid = true;
  for (auto _ : state) {
    const double c0 = editor::thread_cpu_ms();
    auto t0 = Clock::now();
    PipelineResult r = run_pipeline(pm, items, fonts, po,
                                    from_preview ? fronts : std::vector<editor::ItemPreview>{});
    wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    cpu.push_back(editor::thread_cpu_ms() - c0);
    valid = valid && r.report.valid_solid;
    benchmark::DoNotOptimize(r.patch.faces.data());
  }
  state.counters["median_ms"] = percentile(wall, 0.5);
  state.counters["cpu_median_ms"] = percentile(cpu, 0.5);
  state.counters["cpu_p95_ms"] = percentile(cpu, 0.95);
  state.counters["valid_solid"] = valid ? 1 : 0;
  state.SetLabel(sc.model);
}

BENCHMARK_CAPTURE(BM_DragStep, ui_thread_only, false)->Unit(benchmark::kMillisecond)->Iterations(240);
BENCHMARK_CAPTURE(BM_DragStep, with_build_worker, true)->Unit(benchmark::kMillisecond)->Iterations(240);
BENCHMARK(BM_DragStages)->Unit(benchmark::kMillisecond)->Iterations(240);
BENCHMARK(BM_IdleFrame)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WorkerBuild, from_preview, true)->Unit(benchmark::kMillisecond)->Iterations(40);
BENCHMARK_CAPTURE(BM_WorkerBuild, from_scratch, false)->Unit(benchmark::kMillisecond)->Iterations(40);

}  // namespace
}  // namespace geotext

BENCHMARK_MAIN();
