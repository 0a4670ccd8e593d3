// The models and text placements of the paper comparison (paper Tables 3-6): which mesh
// each benchmark row runs on, how it is made (bundled, the test meshes of
// GEOTEXT_TEST_MESHES, or generated when those are absent), and where the placement curve
// goes. Every choice is deterministic, so two runs of the benchmark time exactly the same
// work.
#pragma once

#include <string>
#include <vector>

#include "core/base/types.h"
#include "core/mesh/mesh.h"

namespace geotext::bench {

// What a model row is for: the paper's tables, or the far-component scaling series.
enum class ModelRole { Table, Scaling };

struct ModelSpec {
  std::string name;                // row key, e.g. "bunny", "far_328k"
  ModelRole role = ModelRole::Table;
  std::vector<std::string> texts;  // strings timed on it ('B', 'L', 'O', "GeoText")
  bool baseline = true;            // also run the CGAL Boolean baseline
  bool threads = false;            // also time "GeoText" and a 40-character line, static, on
                                   // one thread and on all (glyph groups in parallel)
};

// Every model of a full run, in order: the Table 3-6 models, then the scaling series.
// `quick` keeps the small models only (a smoke run of the whole harness).
std::vector<ModelSpec> benchmark_models(bool quick);

// Where the text goes on a model, in mesh units.
struct Placement {
  std::vector<Vec3> curve;  // the clicked curve points, on the surface, left to right
  std::string how;          // how they were chosen, for BENCHMARKS.md
  double word_size = 1;     // em height for "GeoText"
  double letter_size = 1;   // em height for 'B', 'L', 'O'
  double depth_em = 0.08;   // emboss offset as a fraction of the em height
};

struct BenchModel {
  std::string name;
  std::string source;        // how it was made, for the tables ("assets/bunny.ply", ...)
  bool fallback = false;     // a generated stand-in for a missing test mesh
  Mesh mesh;
  Placement placement;
};

// Builds model `name` (one of benchmark_models()). Throws InputError for an unknown name
// and IoError when a bundled or shared file is missing.
BenchModel make_bench_model(const std::string& name);

}  // namespace geotext::bench
