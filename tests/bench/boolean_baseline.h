// The Boolean baseline of the paper's Fig. 17, for the benchmarks only:
// the classic way to put text on a model is to build the text as a flat extruded solid
// and merge it with the model by a mesh Boolean. Here: glyph outlines flattened ->
// CGAL constrained Delaunay triangulation of each glyph's nonzero-fill region -> a prism
// placed in the tangent plane at the curve's start (letters along the start tangent,
// extruded along the surface normal) -> CGAL corefinement union (emboss) or difference
// (engrave) with the model, on Surface_mesh with Exact_predicates_inexact_constructions.
// CGAL's Boolean needs closed, self-intersection-free input; anything else is reported
// as a status, never guessed around.
#pragma once

#include <string>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include "core/base/types.h"
#include "core/font/glyph_run.h"
#include "core/mesh/mesh.h"

namespace geotext::bench {

using BaselineKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using BaselineMesh = CGAL::Surface_mesh<BaselineKernel::Point_3>;

// Copies an OpenMesh mesh into a CGAL Surface_mesh (same vertex and face order).
BaselineMesh to_baseline_mesh(const Mesh& mesh);

struct BooleanBaselineOptions {
  double size = 1;       // em height in mesh units (the same as GeoText's text size)
  double depth = 0.1;    // signed offset: > 0 union (emboss), < 0 difference (engrave); != 0
  double sink = -1;      // how far the prism reaches past the tangent plane into the model
                         // (emboss) or out of it (engrave); < 0 means one em (= size)
  int samples = 4;       // straight pieces per quadratic/cubic segment (GeoText's `samples`)
  Vec3 origin{0.0};      // the curve's start point on the surface
  Vec3 normal{0, 0, 1};  // unit surface normal there
  Vec3 tangent{1, 0, 0}; // unit curve tangent there (made orthogonal to normal)
};

// A watertight, outward-oriented prism over the filled glyph regions of a run.
struct TextSolid {
  BaselineMesh mesh;
  int triangles_2d = 0;      // inside triangles of all glyph triangulations
  bool closed = false;       // CGAL::is_closed of the prism mesh
  double outline_ms = 0;     // flattening + constrained triangulation + nonzero labelling
  double solid_ms = 0;       // building the prism Surface_mesh
};
// Builds the text solid. Throws InputError when depth is 0 or not finite, or the frame is
// degenerate (normal and tangent parallel).
TextSolid make_text_solid(const GlyphRun& run, const BooleanBaselineOptions& opt);

struct BooleanBaselineResult {
  bool ok = false;           // the Boolean ran and gave a closed output
  std::string status;        // "ok", "not closed" (model), "solid not closed",
                             // "self-intersection", "boolean failed", "output not closed",
                             // "exception: <what>"
  double outline_ms = 0, solid_ms = 0;  // from make_text_solid
  double boolean_ms = 0;     // corefine_and_compute_union / _difference alone
  double total_ms = 0;       // outline + solid + boolean (model conversion excluded)
  long solid_faces = 0;
  long output_faces = 0;
  bool output_closed = false;
};
// Runs the whole baseline against `model`, which corefinement modifies in place (pass a
// fresh copy per run). `model_closed` is CGAL::is_closed(model), computed once by the
// caller: a non-closed model is reported as "not closed" without running the Boolean.
// `output` receives the result mesh when non-null.
BooleanBaselineResult run_boolean_baseline(BaselineMesh& model, bool model_closed,
                                           const GlyphRun& run,
                                           const BooleanBaselineOptions& opt,
                                           BaselineMesh* output = nullptr);

}  // namespace geotext::bench
