// Geodesic Bézier curves by de Casteljau's algorithm with glerp (geodesic linear
// interpolation) in place of the affine lerp, as in the GeoText paper (Symmetry 2025, §3.3,
// Fig. 7) after Morera, Carvalho & Velho, "Modeling on triangulations with geodesic curves"
// (2008). Degree 1 (the shortest path), 2 (quadratic) and 3 (cubic).
#pragma once

#include <span>
#include <string>

#include "core/geodesic/shortest_path.h"

namespace geotext {

enum class BezierSampling {
  Uniform,   // `samples` equal parameter steps per curve, each evaluated by de Casteljau
  Adaptive,  // recursive de Casteljau subdivision until each piece is flat (tolerances below)
};

struct BezierOptions {
  BezierSampling sampling = BezierSampling::Uniform;
  int samples = 4;                      // Uniform: parameter intervals (paper's Fig. 7: 2, 3, 4)
  double edge_tolerance = 0.05;         // Adaptive: flatness tolerance, times mean edge length
  double size_tolerance = 1e-3;         // Adaptive: flatness tolerance, times control polygon length
  int max_depth = 12;                   // Adaptive: subdivision depth limit
  PathOptions path = {};                // for every glerp / joining path
};

struct BezierResult {
  SurfacePath path;                  // consecutive points share a face (crossings inserted)
  std::vector<int> sample_indices;   // index in path.points of each curve sample (first = 0)
  std::vector<double> sample_params; // curve parameter t of each sample, increasing 0..1
  bool ok = true;                    // false if some glerp or joining path failed (path then partial)
  std::string failure;               // shortest_path's reason, when !ok
};

// Evaluates the geodesic Bézier with 2, 3 or 4 control points at parameter t in [0, 1].
// A glerp of the pyramid without a path gives path_failed (point then control.front()).
GlerpResult eval_geodesic_bezier(const MeshGeometry& geom,
                                 std::span<const SurfacePoint> control, double t,
                                 const PathOptions& options = {});

// Samples the curve and joins consecutive samples by shortest paths. Throws InputError when
// control has not 2, 3 or 4 points.
BezierResult geodesic_bezier(const MeshGeometry& geom, std::span<const SurfacePoint> control,
                             const BezierOptions& options = {});

}  // namespace geotext
