// paper_bench: the paper comparison in one program (run it through
// scripts/run_benchmarks.sh). It runs every model of bench_models.h in its own worker
// process (this program with --worker), collects their JSON, fits the scaling slopes,
// and writes docs/benchmarks/results.json, results.md, scaling.gp (the plot's gnuplot
// script) and its three sections of docs/BENCHMARKS.md.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/bench/bench_models.h"
#include "tests/bench/bench_report.h"
#include "tests/bench/bench_worker.h"
#include "tests/support/test_support.h"

extern char** environ;

namespace fs = std::filesystem;
using nlohmann::json;
using namespace geotext::bench;

namespace {

struct Args {
  fs::path out = geotext::test::source_dir() / "docs" / "benchmarks";
  fs::path doc = geotext::test::source_dir() / "docs" / "BENCHMARKS.md";
  bool update_doc = true;
  WorkerOptions worker;
  bool quick = false;
  std::vector<std::string> only;
  std::string command = "build/bench/paper_bench", commit = "unknown";
  std::optional<std::string> note;  // --note: printed above the tables (a run not for the record)
  fs::path from_json;        // regenerate the documents from a saved results.json
  std::string worker_model;  // internal: run one model and write worker_out
  fs::path worker_out;
};

const char* kHelp =
    "usage: paper_bench [--out DIR] [--doc FILE | --no-doc] [--runs N] [--baseline-runs N]\n"
    "                   [--quick] [--only MODEL,MODEL] [--command TEXT] [--commit SHA]\n"
    "                   [--note TEXT] [--from-json FILE]\n"
    "Runs the paper comparison: GeoText on the paper's setups, the CGAL Boolean\n"
    "baseline and the far-component scaling series; writes DIR/results.json, results.md and\n"
    "scaling.gp (run gnuplot on it for scaling.png) and splices its sections into FILE.\n"
    "  --out DIR            output folder (default docs/benchmarks)\n"
    "  --doc FILE           markdown file whose sections are regenerated (default docs/BENCHMARKS.md)\n"
    "  --no-doc             do not touch any markdown file but DIR/results.md\n"
    "  --runs N             timed GeoText runs per row, after one warm-up (default 25)\n"
    "  --baseline-runs N    timed Boolean runs per text (default 5)\n"
    "  --quick              small models only (a smoke run of the harness)\n"
    "  --only LIST          run only these models (names as in results.json)\n"
    "  --command, --commit  recorded in the results as the command and commit that made them\n"
    "  --note TEXT          recorded and printed above the tables (\"\" removes a saved one):\n"
    "                       scripts/run_benchmarks.sh marks a run on a busy machine with it\n"
    "  --from-json FILE     run nothing: rewrite the documents from a saved results.json\n";

int to_int(const std::string& flag, const std::string& v) {
  try {
    size_t used = 0;
    const int n = std::stoi(v, &used);
    if (used == v.size() && n >= 1) return n;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(flag + " needs a positive integer, got '" + v + "'");
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(f + " needs a value");
      return argv[++i];
    };
    if (f == "--help" || f == "-h") {
      std::cout << kHelp;
      std::exit(0);
    } else if (f == "--out") a.out = value();
    else if (f == "--doc") a.doc = value();
    else if (f == "--no-doc") a.update_doc = false;
    else if (f == "--runs") a.worker.runs = to_int(f, value());
    else if (f == "--baseline-runs") a.worker.baseline_runs = to_int(f, value());
    else if (f == "--quick") a.quick = true;
    else if (f == "--only") {
      std::stringstream ss(value());
      for (std::string n; std::getline(ss, n, ',');) a.only.push_back(n);
    } else if (f == "--command") a.command = value();
    else if (f == "--commit") a.commit = value();
    else if (f == "--note") a.note = value();
    else if (f == "--from-json") a.from_json = value();
    else if (f == "--worker") a.worker_model = value();
    else if (f == "--worker-out") a.worker_out = value();
    else throw std::invalid_argument("unknown option '" + f + "' (see --help)");
  }
  return a;
}

void write_atomic(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

json machine() {
  std::string cpu = "unknown";
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  double mem_gib = 0;
  std::ifstream mem("/proc/meminfo");
  for (std::string key; mem >> key;) {
    if (key == "MemTotal:") {
      double kb = 0;
      mem >> kb;
      mem_gib = kb / (1024.0 * 1024.0);
      break;
    }
  }
  return {{"cpu", cpu}, {"cores", std::thread::hardware_concurrency()}, {"memory_gib", mem_gib}};
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  double one = 0, five = 0, fifteen = 0;
  in >> one >> five >> fifteen;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f %.2f %.2f", one, five, fifteen);
  return buf;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

int run_worker(const Args& a) {
  for (const ModelSpec& spec : benchmark_models(false)) {
    if (spec.name != a.worker_model) continue;
    json rec;
    try {
      rec = run_model_benchmark(spec, a.worker);
    } catch (const std::exception& e) {  // the model could not be made: a row that says why
      rec = {{"model", spec.name}, {"error", e.what()}};
    }
    write_atomic(a.worker_out, rec.dump(1));
    return 0;
  }
  std::cerr << "paper_bench: unknown model '" << a.worker_model << "'\n";
  return 1;
}

// Runs one model in a child process; its record, or one that says how the child failed.
json run_in_child(const Args& a, const ModelSpec& spec, const fs::path& dir) {
  const fs::path file = dir / (spec.name + ".json");
  fs::remove(file);
  std::vector<std::string> args = {"/proc/self/exe", "--worker", spec.name, "--worker-out",
                                   file.string(), "--runs", std::to_string(a.worker.runs),
                                   "--baseline-runs", std::to_string(a.worker.baseline_runs)};
  std::vector<char*> argv;
  for (std::string& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), environ) != 0)
    return {{"model", spec.name}, {"error", std::string("cannot start worker: ") + std::strerror(errno)}};
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFSIGNALED(status))
    return {{"model", spec.name}, {"error", "worker died from signal " + std::to_string(WTERMSIG(status))}};
  if (WEXITSTATUS(status) != 0 || !fs::exists(file))
    return {{"model", spec.name}, {"error", "worker failed with exit status " + std::to_string(WEXITSTATUS(status))}};
  std::ifstream in(file);
  return json::parse(in);
}

void write_documents(const Args& a, json& results) {
  add_fits_and_targets(results);
  if (a.note) {
    if (a.note->empty()) results.erase("note");
    else results["note"] = *a.note;
  }
  write_atomic(a.out / "results.json", results.dump(1) + "\n");
  const ReportText text =
      make_report(results, (a.out / "scaling.png").string(), "benchmarks/scaling.png");
  write_atomic(a.out / "scaling.gp", text.gnuplot);
  write_atomic(a.out / "results.md", "## Paper comparison\n\n" + text.paper_comparison +
                                          "\n## Boolean baseline\n\n" + text.boolean_baseline +
                                          "\n## Scaling\n\n" + text.scaling);
  if (a.update_doc) {
    splice_section(a.doc, "## Paper comparison", "paper", text.paper_comparison);
    splice_section(a.doc, "## Boolean baseline", "boolean", text.boolean_baseline);
    splice_section(a.doc, "## Scaling", "scaling", text.scaling);
  }
  std::cerr << "wrote " << (a.out / "results.json").string() << ", results.md, scaling.gp"
            << (a.update_doc ? " and " + a.doc.string() : std::string()) << "\n";
}

int run_all(const Args& a) {
  fs::create_directories(a.out);
  if (!a.from_json.empty()) {
    std::ifstream in(a.from_json);
    if (!in) throw std::runtime_error("cannot read " + a.from_json.string());
    json results = json::parse(in);
    write_documents(a, results);
    return 0;
  }
  const fs::path parts = a.out / "models";
  fs::create_directories(parts);
  json results = {{"machine", machine()}, {"command", a.command}, {"commit", a.commit},
                  {"date", utc_now()}, {"runs", a.worker.runs},
                  {"baseline_runs", a.worker.baseline_runs}, {"load_before", load_average()},
                  {"models", json::array()}};
  std::vector<ModelSpec> specs;
  for (const ModelSpec& s : benchmark_models(a.quick))
    if (a.only.empty() || std::find(a.only.begin(), a.only.end(), s.name) != a.only.end())
      specs.push_back(s);
  for (size_t i = 0; i < specs.size(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    std::cerr << "[" << i + 1 << "/" << specs.size() << "] " << specs[i].name << " ..." << std::flush;
    json rec = run_in_child(a, specs[i], parts);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cerr << " " << s << " s" << (rec.contains("error") ? " (" + rec["error"].get<std::string>() + ")" : "")
              << "\n";
    rec["wall_s"] = s;
    results["models"].push_back(std::move(rec));
  }
  fs::remove_all(parts);
  results["load_after"] = load_average();
  write_documents(a, results);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse(argc, argv);
    return a.worker_model.empty() ? run_all(a) : run_worker(a);
  } catch (const std::exception& e) {
    std::cerr << "paper_bench: " << e.what() << "\n";
    return 1;
  }
}
