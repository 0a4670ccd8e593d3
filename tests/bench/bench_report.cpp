#include "tests/bench/bench_report.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "core/base/errors.h"

namespace geotext::bench {
namespace {

using nlohmann::json;

// The paper's own reported times (GeoText paper; i9-14900K), keyed by our row.
struct PaperNumber {
  const char* model_prefix;  // our model row whose setup matches the paper's
  const char* text;
  const char* mapping;       // "" when the quote does not say
  double ms;
  const char* what;
};
const std::vector<PaperNumber>& paper_numbers() {
  static const std::vector<PaperNumber> numbers = {
      {"bunny", "B", "", 28.0, "'B' on the 16.6k-face Bunny"},
      {"armadillo_346k", "GeoText", "static", 6050.0, "\"GeoText\" static, 346k-face Armadillo"},
      {"armadillo_346k", "GeoText", "dynamic", 7306.0, "\"GeoText\" dynamic, 346k-face Armadillo"},
  };
  return numbers;
}

// Paper columns first, then our extra stages.
const std::vector<std::pair<const char*, const char*>>& stage_names() {
  static const std::vector<std::pair<const char*, const char*>> names = {
      {"outline_mapping", "outline mapping"},   {"curve_generation", "curve generation"},
      {"text_generation", "text generation"},   {"self_intersection", "self-intersection"},
      {"collision", "collision"},               {"snap", "curve point snap"},
      {"placement_curve", "placement curve"},   {"shaping", "shaping"},
      {"output_copy", "output copy"},           {"total_without_copy", "total without output copy"},
      {"total", "total"},                       {"cpu_total", "total, CPU time"},
  };
  return names;
}

std::string fmt(double v) {
  char buf[64];
  if (!std::isfinite(v)) return "n/a";
  if (v < 1) std::snprintf(buf, sizeof buf, "%.3f", v);
  else if (v < 100) std::snprintf(buf, sizeof buf, "%.2f", v);
  else std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

std::string faces_str(const json& model) {
  const long f = model.value("faces", 0L);
  char buf[32];
  if (f >= 1000000) std::snprintf(buf, sizeof buf, "%.2fM", f / 1e6);
  else if (f >= 1000) std::snprintf(buf, sizeof buf, "%.1fk", f / 1e3);
  else std::snprintf(buf, sizeof buf, "%ld", f);
  return buf;
}

const json* find_row(const json& model, const std::string& text, const std::string& mapping) {
  if (!model.contains("rows")) return nullptr;
  for (const json& r : model["rows"])
    if (r.value("text", "") == text && r.value("mapping", "") == mapping) return &r;
  return nullptr;
}

const json* find_baseline(const json& model, const std::string& text) {
  if (!model.contains("baseline")) return nullptr;
  for (const json& b : model["baseline"])
    if (b.value("text", "") == text) return &b;
  return nullptr;
}

double stage(const json& row, const char* key, const char* medians = "median_ms") {
  if (!row.value("ok", false) || !row.contains(medians)) return NAN;
  return row[medians].value(key, NAN);
}

// The runs of a row that made no output (bench_worker.cpp): the patch work alone.
constexpr const char* kNoOutput = "median_ms_no_output";

std::string paper_cell(const std::string& model, const std::string& text, const std::string& mapping) {
  for (const PaperNumber& p : paper_numbers())
    if (model.rfind(p.model_prefix, 0) == 0 && text == p.text &&
        (std::string(p.mapping).empty() || mapping == p.mapping))
      return fmt(p.ms) + (std::string(p.mapping).empty() ? " (mapping not quoted)" : "");
  return "";
}

bool is_large(const std::string& name) {
  return name == "armadillo_346k" || name == "noisy_sphere_328k";
}

// The rows of one series: models sorted by face count.
std::vector<const json*> series_models(const json& results, const std::string& series) {
  std::vector<const json*> out;
  for (const json& m : results["models"]) {
    if (!m.contains("faces")) continue;
    const std::string role = m.value("role", ""), name = m.value("model", "");
    if (series == "table" ? role == "table" : (role == "scaling" || name == "bunny"))
      out.push_back(&m);
  }
  std::sort(out.begin(), out.end(), [](const json* a, const json* b) {
    return (*a)["faces"].get<long>() < (*b)["faces"].get<long>();
  });
  return out;
}

double fit_slope(const std::vector<std::pair<double, double>>& pts) {
  std::vector<std::pair<double, double>> l;
  for (auto [x, y] : pts)
    if (x > 0 && y > 0 && std::isfinite(y)) l.emplace_back(std::log10(x), std::log10(y));
  if (l.size() < 2) return NAN;
  double sx = 0, sy = 0;
  for (auto [x, y] : l) sx += x, sy += y;
  const double mx = sx / l.size(), my = sy / l.size();
  double sxy = 0, sxx = 0;
  for (auto [x, y] : l) sxy += (x - mx) * (y - my), sxx += (x - mx) * (x - mx);
  return sxx > 0 ? sxy / sxx : NAN;
}

// A gnuplot data value; missing ones as NaN, which gnuplot skips.
std::string num(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string check(bool ok) { return ok ? "**met**" : "**missed**"; }

}  // namespace

void add_fits_and_targets(json& results) {
  json fits = json::object();
  for (const char* series : {"far", "table"}) {
    const auto models = series_models(results, series);
    for (const char* mapping : {"static", "dynamic"})
      for (const char* medians : {"median_ms", kNoOutput}) {
        json per = json::object();
        for (const auto& [key, label] : stage_names()) {
          std::vector<std::pair<double, double>> pts;
          for (const json* m : models)
            if (const json* r = find_row(*m, "GeoText", mapping))
              pts.emplace_back((*m)["faces"].get<double>(), stage(*r, key, medians));
          const double s = fit_slope(pts);
          per[key] = std::isfinite(s) ? json(s) : json(nullptr);
        }
        fits[series][std::string(mapping) + (medians == kNoOutput ? "_no_output" : "")] = per;
      }
    std::vector<std::pair<double, double>> pts;
    for (const json* m : models)
      if (const json* b = find_baseline(*m, "GeoText"); b && b->value("ok", false))
        pts.emplace_back((*m)["faces"].get<double>(), (*b)["median_ms"].value("total", NAN));
    const double s = fit_slope(pts);
    fits[series]["baseline_total"] = std::isfinite(s) ? json(s) : json(nullptr);
  }
  results["fits"] = fits;

  json targets = json::array();
  for (const json& m : results["models"]) {
    const std::string name = m.value("model", "");
    if (!is_large(name)) continue;
    const json* s = find_row(m, "GeoText", "static");
    const json* d = find_row(m, "GeoText", "dynamic");
    const json* b = find_baseline(m, "GeoText");
    const double ts = s ? stage(*s, "total") : NAN;
    auto time_target = [&](const json* row, const std::string& what, double limit) {
      const double wall = row ? stage(*row, "total") : NAN;
      const double cpu = row ? stage(*row, "cpu_total") : NAN;
      const std::string lim = std::to_string(static_cast<int>(limit));
      targets.push_back({{"what", what + " end to end <= " + lim + " ms on " + name},
                         {"value_ms", wall}, {"cpu_ms", cpu}, {"met", wall <= limit}});
      const double no_copy = row ? stage(*row, "total_without_copy") : NAN;
      targets.push_back({{"what", what + " without the output copy (patch only) <= " + lim +
                                      " ms on " + name},
                         {"value_ms", no_copy}, {"met", no_copy <= limit}});
    };
    time_target(s, "\"GeoText\" static", 30);
    time_target(d, "\"GeoText\" dynamic", 80);
    const double tb = b && b->value("ok", false) ? (*b)["median_ms"].value("total", NAN) : NAN;
    const double ratio = tb / ts;
    targets.push_back({{"what", "Boolean baseline / GeoText static >= 80 on " + name},
                       {"value", std::isfinite(ratio) ? json(ratio) : json(nullptr)},
                       {"met", std::isfinite(ratio) && ratio >= 80}});
  }
  // Flat: the patch work, from the runs that make no output. With output, the second core
  // also copies the base beside the build (the one step linear in the mesh, shown as the
  // output copy), and the stages that share its cores grow by their share of it; results
  // saved before those runs existed are judged on the runs with output.
  for (const char* mapping : {"static", "dynamic"}) {
    const std::string bare = std::string(mapping) + "_no_output";
    bool have_bare = false;
    for (const auto& [key, label] : stage_names()) have_bare = have_bare || !fits["far"][bare][key].is_null();
    const json& per = have_bare ? fits["far"][bare] : fits["far"][mapping];
    const std::string how = have_bare ? std::string(mapping) + ", no output" : std::string(mapping);
    for (const auto& [key, label] : stage_names()) {
      const std::string k = key;
      // Without output the whole run is the patch work: its total stands for the total
      // without the copy.
      const bool whole = have_bare && k == "total";
      if (k == "output_copy" || k == "cpu_total" || (k == "total" && !whole) || per[k].is_null()) continue;
      const double slope = per[k].get<double>();
      targets.push_back({{"what", (whole ? std::string("total") : std::string(label)) + " (" + how +
                                      ") flat: slope <= 0.1"},
                         {"value", slope}, {"met", slope <= 0.1}});
    }
  }
  results["targets"] = targets;
}

ReportText make_report(const json& results, const std::string& png_path, const std::string& png_link) {
  ReportText out;
  std::ostringstream p;
  const json& machine = results["machine"];
  if (results.contains("note"))
    p << "**Not for the record:** " << results.value("note", "") << "\n\n";
  p << "Generated by `" << results.value("command", "") << "` on " << results.value("date", "")
    << " at commit `" << results.value("commit", "") << "`.\n"
    << "Machine: " << machine.value("cpu", "") << ", " << machine.value("cores", 0) << " cores, "
    << fmt(machine.value("memory_gib", 0.0)) << " GiB; build type Release. The paper's machine: "
    << "Intel Core i9-14900K. Load average (1, 5, 15 min) before the run: "
    << results.value("load_before", "") << ", after: " << results.value("load_after", "")
    << " (the machine is shared; with a load above its 2 cores every wall-clock number "
       "stretches, so the CPU time of each whole run is given too).\n\n"
    << "Each cell is the median of " << results.value("runs", 0)
    << " timed runs of `run_pipeline` (core/project/pipeline.h) after one warm-up run that also "
       "checks the output; wall-clock ms on all cores (glyph groups are built in parallel; "
       "the rest runs on one thread), mesh loading and cache building excluded. "
       "Columns are the paper's (Tables 3-6); *self-intersection* and *collision* are the "
       "whole search per run (the paper's \"avg\"), *total* is the whole call, including "
       "curve-point snapping, the placement curve, shaping and the copy of the output mesh, "
       "which is also shown on its own. Default font (Liberation Sans), 4 samples per curved "
       "outline segment, emboss offset 0.08 em.\n\n";
  const std::string head =
      "| model | faces | text | mapping | outline mapping | curve generation | text generation | "
      "self-intersection | collision | total | output copy | total CPU | paper total |\n"
      "|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  auto line = [&](const json& m, const std::string& text, const std::string& mapping) {
    const json* r = find_row(m, text, mapping);
    if (!r) return std::string();
    std::ostringstream l;
    l << "| " << m.value("model", "") << " | " << faces_str(m) << " | " << text << " | " << mapping;
    if (!r->value("ok", false)) {
      l << " | failed: " << r->value("error", "") << " |||||||| |\n";
      return l.str();
    }
    for (const char* k : {"outline_mapping", "curve_generation", "text_generation",
                          "self_intersection", "collision", "total", "output_copy", "cpu_total"})
      l << " | " << fmt(stage(*r, k));
    l << " | " << paper_cell(m.value("model", ""), text, mapping) << " |\n";
    return l.str();
  };
  p << "### Table 3: 'B', 'L', 'O' on the bunny\n\n" << head;
  for (const json& m : results["models"])
    if (m.value("model", "") == "bunny")
      for (const char* t : {"B", "L", "O"})
        for (const char* map : {"static", "dynamic"}) p << line(m, t, map);
  p << "\n### Table 4: 'B' on models from 3k to 1.4M faces\n\n" << head;
  for (const json& m : results["models"])
    if (m.value("role", "") == "table")
      for (const char* map : {"static", "dynamic"}) p << line(m, "B", map);
  for (const char* map : {"static", "dynamic"}) {
    p << "\n### Table " << (std::string(map) == "static" ? 5 : 6) << ": \"GeoText\", " << map
      << " mapping\n\n" << head;
    for (const json& m : results["models"])
      if (m.value("role", "") == "table") p << line(m, "GeoText", map);
  }
  p << "\n### Targets: time on the large models and speed-up over the Boolean baseline"
       "\n\nWall-clock median; the CPU time of the same runs in "
       "brackets where it is measured.\n\n| target | measured | |\n|---|---:|---|\n";
  for (const json& t : results["targets"]) {
    const std::string w = t.value("what", "");
    if (w.find("slope") != std::string::npos) continue;  // listed under Scaling
    const std::string v = t.contains("value_ms")
                              ? fmt(t.value("value_ms", NAN)) + " ms" +
                                    (t.contains("cpu_ms") ? " (CPU " + fmt(t.value("cpu_ms", NAN)) + " ms)" : "")
                          : t["value"].is_null() ? std::string("n/a")
                                                 : fmt(t["value"].get<double>()) + "x";
    p << "| " << w << " | " << v << " | " << check(t.value("met", false)) << " |\n";
  }
  for (const json& m : results["models"]) {
    if (!m.contains("thread_rows")) continue;
    p << "\n### Glyphs on both cores\n\nStatic mapping on " << m.value("model", "")
      << ", the same curve: \"GeoText\" at the table's size and a 40-character line fitted to the "
         "curve, on one thread (`tbb::global_control`) and on all; median wall-clock ms. Glyph "
         "groups: groups of glyphs whose outlines share no face, built apart "
         "(core/patch/build_text_groups.cpp).\n\n"
         "| text | glyphs | glyph groups | threads | text generation | total | total CPU | "
         "speed-up, text generation | speed-up, total |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const json& r : m["thread_rows"]) {
      if (!r.value("ok", false)) {
        p << "| " << r.value("text", "") << " | failed: " << r.value("error", "") << " ||||||||\n";
        continue;
      }
      const json* one = nullptr;  // the same text on one thread
      for (const json& o : m["thread_rows"])
        if (o.value("threads", 0) == 1 && o.value("text", "") == r.value("text", "") && o.value("ok", false))
          one = &o;
      auto speedup = [&](const char* k) {
        return one && r.value("threads", 0) > 1 ? fmt(stage(*one, k) / stage(r, k)) + "x" : std::string();
      };
      p << "| " << r.value("text", "") << " | " << r["counts"].value("glyphs", 0) << " | "
        << r["counts"].value("glyph_groups", 0) << " | " << r.value("threads", 0) << " | "
        << fmt(stage(r, "text_generation")) << " | " << fmt(stage(r, "total")) << " | "
        << fmt(stage(r, "cpu_total")) << " | " << speedup("text_generation") << " | "
        << speedup("total") << " |\n";
    }
  }
  p << "\n### Models and placements\n\n| model | faces | made from | curve points (rays) | word / letter em |\n"
       "|---|---:|---|---|---|\n";
  for (const json& m : results["models"]) {
    if (!m.contains("placement")) {
      p << "| " << m.value("model", "") << " | | failed: " << m.value("error", "") << " | | |\n";
      continue;
    }
    const json& pl = m["placement"];
    p << "| " << m.value("model", "") << " | " << faces_str(m) << " | " << m.value("source", "")
      << (m.value("fallback", false) ? " **(stand-in)**" : "") << " | " << pl.value("how", "")
      << " | " << fmt(pl.value("word_size", 0.0)) << " / " << fmt(pl.value("letter_size", 0.0))
      << " |\n";
  }
  out.paper_comparison = p.str();

  std::ostringstream b;
  b << "The same string, font, size, samples and depth as the GeoText row, built the classic "
       "way (paper Fig. 17): each glyph's outline flattened, its nonzero-fill region "
       "triangulated by CGAL's constrained Delaunay triangulation, extruded into a prism "
       "from one em below the tangent plane at the curve's start to the offset above it "
       "(letters along the start tangent, straight), and united with the model by "
       "`CGAL::Polygon_mesh_processing::corefine_and_compute_union` on `Surface_mesh` with "
       "`Exact_predicates_inexact_constructions_kernel` (tests/bench/boolean_baseline.cpp). "
       "Timed: triangulation + prism + corefinement, median of "
    << results.value("baseline_runs", 0)
    << " runs, each on a fresh copy of the model (the copy and the OpenMesh -> Surface_mesh "
       "conversion are not timed, which favours the baseline). A model that is not closed "
       "cannot be united; that is reported, not timed.\n\n"
       "| model | faces | closed | text | baseline | text solid | corefinement | baseline total | "
       "GeoText static total | ratio | output faces |\n"
       "|---|---:|---|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (const json& m : results["models"]) {
    if (!m.contains("baseline")) continue;
    for (const json& bl : m["baseline"]) {
      const std::string text = bl.value("text", "");
      const json* r = find_row(m, text, "static");
      const double g = r ? stage(*r, "total") : NAN;
      b << "| " << m.value("model", "") << " | " << faces_str(m) << " | "
        << (m.value("closed", false) ? "yes" : "no") << " | " << text << " | "
        << bl.value("status", "");
      if (bl.value("ok", false)) {
        const json& md = bl["median_ms"];
        const double total = md.value("total", NAN);
        b << " | " << fmt(md.value("outline", NAN) + md.value("solid", NAN)) << " | "
          << fmt(md.value("boolean", NAN)) << " | " << fmt(total) << " | " << fmt(g) << " | "
          << fmt(total / g) << "x | " << bl.value("output_faces", 0L) << " |\n";
      } else {
        b << " | | | | " << fmt(g) << " | | |\n";
      }
    }
  }
  out.boolean_baseline = b.str();

  std::ostringstream s;
  s << "![stage time against face count, log-log](" << png_link << ")\n\n"
    << "Left: the far-component series, the bunny alone and then with an icosphere of "
       "5k to 1.3M faces ten bunny diagonals away (the text region is identical in every "
       "row, so any growth is work that depends on the mesh size). Right: the "
       "table models (different shapes and densities; denser meshes put more faces under "
       "the same text, so the cut and build stages grow with the local density there, not "
       "with the mesh size). Slope of the least-squares line through log10(ms) against "
       "log10(faces); 0 is flat, 1 is linear.\n\n"
    << "The far series is timed twice: as the other rows (the output made, its copy of the base "
       "on the second core beside the build: a time linear in the mesh, which the stages beside "
       "it share their cores with) and making no output (the patch work alone, on which the "
       "flatness targets are judged).\n\n"
    << "| stage | far series, static | far series, dynamic | far, no output, static | far, no output, dynamic "
       "| table models, static | table models, dynamic |\n"
       "|---|---:|---:|---:|---:|---:|---:|\n";
  const json& fits = results["fits"];
  auto slope = [](const json& v) { return v.is_null() ? std::string("n/a") : fmt(v.get<double>()); };
  auto fit = [&](const char* series, const std::string& mapping, const char* key) -> std::string {
    if (!fits.contains(series) || !fits[series].contains(mapping)) return "n/a";
    return slope(fits[series][mapping].value(key, json()));
  };
  for (const auto& [key, label] : stage_names())
    s << "| " << label << " | " << fit("far", "static", key) << " | " << fit("far", "dynamic", key) << " | "
      << fit("far", "static_no_output", key) << " | " << fit("far", "dynamic_no_output", key) << " | "
      << fit("table", "static", key) << " | " << fit("table", "dynamic", key) << " |\n";
  s << "| Boolean baseline total | | | | | " << slope(fits["table"]["baseline_total"]) << " | |\n\n"
    << "| flatness target | slope | |\n|---|---:|---|\n";
  for (const json& t : results["targets"]) {
    const std::string w = t.value("what", "");
    if (w.find("slope") == std::string::npos) continue;
    s << "| " << w << " | " << fmt(t["value"].get<double>()) << " | " << check(t.value("met", false)) << " |\n";
  }
  s << "\nMemory: resident set after the mesh and its caches are built, and the peak (VmHWM, "
       "reset before each row) during the GeoText rows and during the Boolean runs, MiB. "
       "Model build = loading/generating the mesh; caches = `make_pipeline_mesh` (geometry "
       "cache and Embree BVH, once per mesh load).\n\n"
       "| model | faces | model build ms | caches ms | RSS after caches | peak, GeoText rows | peak, Boolean |\n"
       "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const json& m : results["models"]) {
    if (!m.contains("rows")) continue;
    double peak = 0, bpeak = 0;
    for (const json& r : m["rows"]) peak = std::max(peak, r.value("peak_rss_mib", 0.0));
    for (const json& bl : m["baseline"]) bpeak = std::max(bpeak, bl.value("peak_rss_mib", 0.0));
    s << "| " << m.value("model", "") << " | " << faces_str(m) << " | " << fmt(m.value("model_ms", NAN))
      << " | " << fmt(m.value("prepare_ms", NAN)) << " | " << fmt(m.value("rss_prepared_mib", NAN))
      << " | " << fmt(peak) << " | " << (bpeak > 0 ? fmt(bpeak) : std::string("")) << " |\n";
  }
  out.scaling = s.str();

  // The plot: one panel per series, each stage's medians and its fitted line.
  std::ostringstream g;
  g << "set terminal pngcairo size 1500,760 font 'DejaVu Sans,10'\nset output '" << png_path << "'\n"
    << "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\nset grid\n"
    << "set key outside below center maxcols 3 font ',8' spacing 0.9\nset xlabel 'mesh faces'\nset ylabel 'ms (median)'\n"
    << "set multiplot layout 1,2\n";
  const std::vector<const char*> plotted = {"outline_mapping", "curve_generation", "text_generation",
                                            "self_intersection", "collision", "output_copy", "total"};
  for (const char* series : {"far", "table"}) {
    const char* mapping = std::string(series) == "far" ? "dynamic" : "static";
    const auto models = series_models(results, series);
    g << "$" << series << " << EOD\n";
    for (const json* m : models) {
      const json* r = find_row(*m, "GeoText", mapping);
      if (!r || !r->value("ok", false)) continue;
      g << (*m)["faces"].get<long>();
      for (const char* k : plotted) {
        const double v = stage(*r, k);
        g << " " << num(v > 0 ? v : NAN);
      }
      const json* bl = find_baseline(*m, "GeoText");
      g << " " << num(bl && bl->value("ok", false) ? (*bl)["median_ms"].value("total", NAN) : NAN);
      const double bare = stage(*r, "total", kNoOutput);
      g << " " << num(bare > 0 ? bare : NAN) << "\n";
    }
    g << "EOD\n";
    g << "set title '" << (std::string(series) == "far" ? "bunny + far component" : "table models")
      << ", \"GeoText\" " << mapping << "'\nplot ";
    int col = 2;
    for (const char* k : plotted) {
      std::string label = k;
      for (const auto& [key, l] : stage_names())
        if (label == key) label = l;
      const json& fv = results["fits"][series][mapping][k];
      g << "$" << series << " using 1:" << col << " with linespoints lw 2 pt 7 title '" << label
        << " (slope " << (fv.is_null() ? std::string("n/a") : fmt(fv.get<double>())) << ")', ";
      ++col;
    }
    const json& bf = results["fits"][series]["baseline_total"];
    const std::string bare_fits = std::string(mapping) + "_no_output";
    const json bare = results["fits"][series].contains(bare_fits) ? results["fits"][series][bare_fits].value("total", json())
                                                                  : json();
    if (!bare.is_null())
      g << "$" << series << " using 1:" << col + 1
        << " with linespoints lw 2 dt 3 pt 9 lc rgb 'dark-green' title 'total, no output (slope " << fmt(bare.get<double>())
        << ")', ";
    if (bf.is_null()) {
      g << "NaN notitle\n";
      continue;
    }
    g << "$" << series << " using 1:" << col << " with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total"
      << " (slope " << fmt(bf.get<double>()) << ")'\n";
  }
  g << "unset multiplot\n";
  out.gnuplot = g.str();
  return out;
}

void splice_section(const std::filesystem::path& doc, const std::string& heading,
                    const std::string& key, const std::string& body) {
  std::string text;
  if (std::ifstream in(doc); in) {
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  } else {
    text = "# GeoText benchmarks\n";
  }
  const std::string begin = "<!-- paper_bench:" + key + " begin (generated by scripts/run_benchmarks.sh) -->\n";
  const std::string end = "<!-- paper_bench:" + key + " end -->\n";
  const std::string block = begin + body + end;
  const size_t b = text.find(begin), e = text.find(end);
  if (b != std::string::npos && e != std::string::npos && e > b) {
    text.replace(b, e + end.size() - b, block);
  } else if (size_t h = text.find("\n" + heading + "\n"); h != std::string::npos) {
    h += heading.size() + 2;
    text.insert(h, "\n" + block);
  } else {
    if (!text.empty() && text.back() != '\n') text += "\n";
    text += "\n" + heading + "\n\n" + block;
  }
  const std::filesystem::path tmp = doc.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw IoError("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, doc);
}

}  // namespace geotext::bench
