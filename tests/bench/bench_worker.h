// One model's share of the paper comparison: builds the model, times the GeoText
// pipeline (run_pipeline, core/project) on every text of the model in static and dynamic
// mapping, then the CGAL Boolean baseline on the same text, size and depth, and measures
// the peak resident memory of each row. Runs in its own process (paper_bench --worker), so
// one model's memory or a crash never touches another's numbers.
#pragma once

#include <nlohmann/json.hpp>

#include "tests/bench/bench_models.h"

namespace geotext::bench {

struct WorkerOptions {
  int runs = 25;          // timed GeoText runs per row (after one checked warm-up run)
  int baseline_runs = 5;  // timed Boolean runs per text (each on a fresh copy of the model)
};

// The model's JSON record (keys documented in docs/BENCHMARKS.md "Scaling"): the model, its
// placement, one row per (text, mapping) with the median of every stage, and one baseline
// record per text. A row that throws is recorded with its message, not rethrown.
nlohmann::json run_model_benchmark(const ModelSpec& spec, const WorkerOptions& opt);

// Resident memory of this process, MiB: now (statm), and the peak since the last reset
// (VmHWM; reset through /proc/self/clear_refs where the kernel allows it, else the
// process peak from getrusage).
double current_rss_mib();
double peak_rss_mib();
void reset_peak_rss();

}  // namespace geotext::bench
