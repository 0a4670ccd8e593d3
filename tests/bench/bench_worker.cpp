#include "tests/bench/bench_worker.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <CGAL/boost/graph/helpers.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <optional>

#include "core/base/timing.h"
#include "core/curve/placement_curve.h"
#include "core/font/shape_text.h"
#include "core/project/pipeline.h"
#include "tests/bench/boolean_baseline.h"

namespace geotext::bench {
namespace {

using nlohmann::json;

// CPU time of the whole process (every thread), ms: unlike wall-clock time it barely moves
// when other jobs share the machine, so it is recorded beside the wall-clock stages.
double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The stage columns written for every GeoText row, in table order (json key, field).
const std::vector<std::pair<const char*, double StageTimes::*>>& stage_fields() {
  static const std::vector<std::pair<const char*, double StageTimes::*>> fields = {
      {"outline_mapping", &StageTimes::outline_mapping_ms},
      {"curve_generation", &StageTimes::curve_generation_ms},
      {"text_generation", &StageTimes::text_generation_ms},
      {"self_intersection", &StageTimes::self_intersection_ms},
      {"collision", &StageTimes::collision_ms},
      {"snap", &StageTimes::snap_ms},
      {"placement_curve", &StageTimes::placement_curve_ms},
      {"shaping", &StageTimes::shaping_ms},
      {"output_copy", &StageTimes::apply_ms},
      {"total", &StageTimes::total_ms},
  };
  return fields;
}

// Above this size the Boolean runs for "GeoText" only: a 1.4M-face corefinement takes
// seconds per run, and the whole benchmark must stay well inside ten minutes.
constexpr size_t kBaselineAllTextsMaxFaces = 1000000;

json vec3(Vec3 p) { return json::array({p.x, p.y, p.z}); }

ProjectItem make_item(const Placement& place, const std::string& text, Mapping mapping) {
  ProjectItem item;
  item.text = text;
  item.size = text.size() == 1 ? place.letter_size : place.word_size;
  item.offset = place.depth_em * item.size;
  item.mapping = mapping;
  item.samples = 4;
  for (const Vec3& p : place.curve) {
    ProjectCurvePoint cp;
    cp.position = p;
    item.curve.push_back(cp);
  }
  return item;
}

// One (text, mapping) row: a checked warm-up run, then `runs` timed runs without the check,
// and `runs` more that make no output.
json time_geotext(const PipelineMesh& pm, FontCache& fonts, const ProjectItem& item, int runs,
                  PlacementCurve* curve_out) {
  json row = {{"text", item.text}, {"mapping", to_string(item.mapping)}, {"size", item.size},
              {"offset", item.offset}, {"runs", runs}};
  try {
    reset_peak_rss();
    PipelineOptions checked;
    checked.check_output = true;
    PipelineResult warm = run_pipeline(pm, {item}, fonts, checked);
    const Report& rep = warm.report;
    if (curve_out) *curve_out = warm.items.at(0).curve;
    row["counts"] = to_json(rep.counts);
    row["warnings"] = rep.warnings;
    row["output_check"] = {{"closed", rep.output.closed}, {"manifold", rep.output.manifold},
                           {"oriented", rep.output.oriented},
                           {"input_closed", rep.output.input_closed},
                           {"self_intersections", rep.items.at(0).self_intersections},
                           {"volume_change", rep.items.at(0).volume_change}};
    int shifted = 0;
    for (const GlyphReport& g : rep.items.at(0).glyphs) shifted += g.shift != 0.0 ? 1 : 0;
    row["shifted_glyphs"] = shifted;

    // `runs` timed runs under `options`: their stage times and CPU times.
    auto time_runs = [&](const PipelineOptions& options, std::vector<StageTimes>& samples,
                         std::vector<double>& cpu) {
      for (int r = 0; r < runs; ++r) {
        const double c0 = cpu_ms();
        samples.push_back(run_pipeline(pm, {item}, fonts, options).report.times);
        cpu.push_back(cpu_ms() - c0);
      }
    };
    // The stage medians of those runs (the output copy's only when an output was made).
    auto medians = [](const std::vector<StageTimes>& samples, const std::vector<double>& cpu, bool output) {
      json med = json::object();
      for (const auto& [key, field] : stage_fields()) {
        if (!output && field == &StageTimes::apply_ms) continue;
        std::vector<double> v;
        for (const StageTimes& t : samples) v.push_back(t.*field);
        med[key] = median(v);
      }
      med["cpu_total"] = median(cpu);
      return med;
    };
    PipelineOptions timed;
    timed.check_output = false;
    std::vector<StageTimes> samples;
    std::vector<double> cpu;
    time_runs(timed, samples, cpu);
    json med = medians(samples, cpu, true), all_total = json::array();
    std::vector<double> without_copy;
    for (const StageTimes& t : samples) {
      without_copy.push_back(t.total_ms - t.apply_ms);
      all_total.push_back(t.total_ms);
    }
    med["total_without_copy"] = median(without_copy);
    row["median_ms"] = med;
    row["total_ms_runs"] = all_total;

    // The same runs making no output: the patch work alone, without the copy of the base that
    // a run with output makes on the second core beside it (a time linear in the mesh, which
    // the stages above share their cores with). The scaling's flatness is judged on these.
    PipelineOptions bare = timed;
    bare.build_output = false;
    std::vector<StageTimes> bare_samples;
    std::vector<double> bare_cpu;
    time_runs(bare, bare_samples, bare_cpu);
    row["median_ms_no_output"] = medians(bare_samples, bare_cpu, false);
    row["peak_rss_mib"] = peak_rss_mib();
    row["ok"] = true;
  } catch (const std::exception& e) {
    row["ok"] = false;
    row["error"] = e.what();
  }
  return row;
}

// The 40-character line of the thread rows, fitted to the same curve as "GeoText".
constexpr const char* kLongLine = "Geodesic text follows the surface, 40 ch";

// "GeoText" and the 40-character line, static, on all cores and then on one thread: the
// glyph groups' speed-up (core/patch/build_text_groups.cpp). Same runs and medians as the
// table rows. The one-thread rows come last: measured here with oneTBB 2021.8, parallel runs
// after a tbb::global_control limit was lifted took a third longer than the same runs before.
json time_threads(const PipelineMesh& pm, FontCache& fonts, const Placement& place, int runs) {
  json rows = json::array();
  for (int threads : {tbb::info::default_concurrency(), 1}) {
    for (const std::string& text : {std::string("GeoText"), std::string(kLongLine)}) {
      ProjectItem item = make_item(place, text, Mapping::Static);
      if (text != "GeoText") {
        item.fit = true;  // the size that spans the curve: about 7/40 of the word's
        item.offset = place.depth_em * place.word_size * 7.0 / static_cast<double>(text.size());
      }
      std::optional<tbb::global_control> limit;
      if (threads == 1) limit.emplace(tbb::global_control::max_allowed_parallelism, 1);
      json row = time_geotext(pm, fonts, item, runs, nullptr);
      row["threads"] = threads;
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

json time_baseline(const BaselineMesh& model, bool closed, const GlyphRun& run,
                   const BooleanBaselineOptions& opt, int runs) {
  json rec = {{"size", opt.size}, {"depth", opt.depth}};
  std::vector<double> outline, solid, boolean, total, copy, cpu;
  BooleanBaselineResult last;
  reset_peak_rss();
  try {
    for (int r = 0; r < runs; ++r) {
      const auto t0 = Clock::now();
      BaselineMesh fresh = model;  // corefinement changes its input: a new copy every run
      copy.push_back(ms_since(t0));
      const double c0 = cpu_ms();
      last = run_boolean_baseline(fresh, closed, run, opt);
      cpu.push_back(cpu_ms() - c0);
      if (!last.ok) break;
      outline.push_back(last.outline_ms);
      solid.push_back(last.solid_ms);
      boolean.push_back(last.boolean_ms);
      total.push_back(last.total_ms);
    }
    rec["status"] = last.status;
  } catch (const std::exception& e) {
    last.ok = false;
    rec["status"] = std::string("exception: ") + e.what();
  }
  rec["ok"] = last.ok;
  rec["runs"] = total.size();
  if (last.ok) {
    rec["median_ms"] = {{"outline", median(outline)}, {"solid", median(solid)},
                        {"boolean", median(boolean)}, {"total", median(total)},
                        {"cpu_total", median(cpu)}};
    rec["copy_ms"] = median(copy);
    rec["solid_faces"] = last.solid_faces;
    rec["output_faces"] = last.output_faces;
  }
  rec["peak_rss_mib"] = peak_rss_mib();
  return rec;
}

}  // namespace

double current_rss_mib() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  in >> pages >> resident;
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double peak_rss_mib() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;
}

void reset_peak_rss() {
  std::ofstream out("/proc/self/clear_refs");
  if (out) out << "5";  // Linux: reset the peak RSS (VmHWM) to the current RSS
}

json run_model_benchmark(const ModelSpec& spec, const WorkerOptions& opt) {
  json rec = {{"model", spec.name}, {"role", spec.role == ModelRole::Table ? "table" : "scaling"}};
  auto t0 = Clock::now();
  BenchModel model = make_bench_model(spec.name);
  rec["model_ms"] = ms_since(t0);
  rec["source"] = model.source;
  rec["fallback"] = model.fallback;
  rec["faces"] = model.mesh.n_faces();
  rec["vertices"] = model.mesh.n_vertices();
  const Placement place = model.placement;
  json curve_json = json::array();
  for (const Vec3& p : place.curve) curve_json.push_back(vec3(p));
  rec["placement"] = {{"curve", curve_json}, {"how", place.how}, {"word_size", place.word_size},
                      {"letter_size", place.letter_size}, {"depth_em", place.depth_em}};

  t0 = Clock::now();
  auto pm = make_pipeline_mesh(std::move(model.mesh), model.source);
  rec["prepare_ms"] = ms_since(t0);
  rec["rss_prepared_mib"] = current_rss_mib();

  FontCache fonts;
  json rows = json::array();
  std::vector<std::pair<std::string, PlacementCurve>> curves;  // per text, from its static row
  for (const std::string& text : spec.texts) {
    for (Mapping m : {Mapping::Static, Mapping::Dynamic}) {
      PlacementCurve curve;
      json row = time_geotext(*pm, fonts, make_item(place, text, m), opt.runs, &curve);
      if (m == Mapping::Static && row["ok"].get<bool>()) curves.emplace_back(text, curve);
      rows.push_back(std::move(row));
    }
  }
  rec["rows"] = rows;
  if (spec.threads) rec["thread_rows"] = time_threads(*pm, fonts, place, opt.runs);

  json baselines = json::array();
  if (spec.baseline) {
    t0 = Clock::now();
    const BaselineMesh base = to_baseline_mesh(pm->mesh);
    const bool closed = CGAL::is_closed(base);
    rec["baseline_convert_ms"] = ms_since(t0);
    rec["closed"] = closed;
    for (const auto& [text, curve] : curves) {
      if (pm->mesh.n_faces() > kBaselineAllTextsMaxFaces && text != "GeoText") {
        baselines.push_back({{"text", text}, {"ok", false},
                             {"status", "skipped: over 1M faces only \"GeoText\" is run (time budget)"}});
        continue;
      }
      const CurveFrame frame = eval_curve(pm->geometry, curve, 0.0);
      const ProjectItem item = make_item(place, text, Mapping::Static);
      BooleanBaselineOptions bo;
      bo.size = item.size;
      bo.depth = item.offset;
      bo.samples = item.samples;
      bo.origin = frame.position;
      bo.normal = frame.n;
      bo.tangent = frame.T;
      const GlyphRun run = shape_text(fonts.get(item.font), text);
      json b = time_baseline(base, closed, run, bo, opt.baseline_runs);
      b["text"] = text;
      baselines.push_back(std::move(b));
    }
  }
  rec["baseline"] = baselines;
  return rec;
}

}  // namespace geotext::bench
