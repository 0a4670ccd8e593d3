// `geotext curve`: the placement curve through clicked points, printed as its samples with
// arc length, frame and geodesic curvature, so core/curve can be inspected without the rest
// of the pipeline.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/base/errors.h"
#include "core/project/item_stages.h"
#include "core/project/pipeline.h"
#include "editor/cli/verb.h"

namespace geotext::cli {
namespace {

using nlohmann::json;

json v3(const Vec3& v) { return json::array({v.x, v.y, v.z}); }

int run_curve(Args& args) {
  const std::string mesh_path = args.required("--mesh");
  const std::string points_text = args.required("--points");
  const bool closed = args.flag("--closed");
  const bool as_json = args.flag("--json");
  const int samples = args.integer("--samples", CurveOptions{}.samples_per_span);
  args.finish();

  const std::vector<ProjectCurvePoint> given = parse_curve_points(points_text, "--points");
  if (given.size() < 2)
    throw InputError("--points needs at least 2 points \"X,Y,Z;X,Y,Z\", got " + std::to_string(given.size()));
  ProjectItem item;
  item.closed = closed;
  item.curve = given;
  const auto pm = load_pipeline_mesh(mesh_path, /*start_base_check=*/false);
  const MeshGeometry& geom = pm->geometry;
  SnapOptions snap_opt;
  snap_opt.point_name = [](size_t i) { return "--points point " + std::to_string(i + 1); };
  const ItemCurve ic = make_item_curve(*pm, item, snap_opt, samples);
  const SnapCurveResult& snapped = ic.snapped;
  const std::vector<SurfacePoint>& pts = ic.points;
  const PlacementCurve& curve = ic.curve;
  const std::vector<std::string> warnings = ic.warnings();

  if (!as_json) {
    for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    std::printf("curve through %zu points%s: length %.9g, %zu samples\n", pts.size(), closed ? " (closed)" : "",
                curve.length, curve.path.points.size());
    for (size_t i = 0; i < snapped.points.size(); ++i)
      std::printf("point %zu snapped %.3g from the given position, at arc length %.9g\n", i + 1,
                  snapped.points[i].distance, curve.arc[curve.knots[i]]);
    std::printf("%14s %14s %14s %14s %10s %10s %10s %12s\n", "s", "x", "y", "z", "Tx", "Ty", "Tz", "kappa_g");
    for (size_t i = 0; i < curve.path.points.size(); ++i) {
      const CurveFrame f = eval_curve(geom, curve, curve.arc[i]);
      const Vec3& p = curve.positions[i];
      std::printf("%14.9g %14.9g %14.9g %14.9g %10.6f %10.6f %10.6f %12.6g\n", curve.arc[i], p.x, p.y, p.z, f.T.x,
                  f.T.y, f.T.z, f.kappa_g);
    }
    return 0;
  }

  json out;
  out["mesh"] = mesh_path;
  out["closed"] = closed;
  out["length"] = curve.length;
  out["points"] = json::array();
  for (size_t i = 0; i < snapped.points.size(); ++i) {
    const auto& s = snapped.points[i];
    out["points"].push_back({{"given", v3(given[i].position)}, {"xyz", v3(s.position)}, {"face", s.point.face},
                             {"bary", v3(s.point.bary)}, {"distance", s.distance},
                             {"s", curve.arc[curve.knots[i]]}, {"sample", curve.knots[i]}});
  }
  out["samples"] = json::array();
  std::vector<bool> leaf(curve.path.points.size(), false);
  for (int l : curve.leaves) leaf[l] = true;
  for (size_t i = 0; i < curve.path.points.size(); ++i) {
    const CurveFrame f = eval_curve(geom, curve, curve.arc[i]);
    const SurfacePoint& p = curve.path.points[i];
    out["samples"].push_back({{"s", curve.arc[i]}, {"xyz", v3(curve.positions[i])}, {"face", p.face},
                              {"bary", v3(p.bary)}, {"T", v3(f.T)}, {"N", v3(f.N)}, {"n", v3(f.n)},
                              {"kappa_g", f.kappa_g}, {"bezier_sample", static_cast<bool>(leaf[i])}});
  }
  out["warnings"] = warnings;
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

}  // namespace

GEOTEXT_VERB("curve", "the placement curve through surface points (samples, arc length, frames)",
             "usage: geotext curve --mesh M --points \"X,Y,Z;X,Y,Z;...\" [--closed] [--samples N] [--json]\n"
             "\n"
             "Builds the placement curve text is laid out on: a geodesic centripetal Catmull-Rom\n"
             "spline through the points (two points give the geodesic segment), each span a cubic\n"
             "geodesic Bezier, C1 at the points. Points snap to the closest surface point; one farther\n"
             "than 5% of the bounding-box diagonal is an error.\n"
             "\n"
             "  --mesh M        mesh file (OBJ, PLY, STL, OFF, glTF, GLB)\n"
             "  --points P      the points, \"X,Y,Z;X,Y,Z;...\" (at least 2; 3 with --closed)\n"
             "  --closed        a loop: the last point joins back to the first\n"
             "  --samples N     de Casteljau samples per span (default 16)\n"
             "  --json          print the curve as JSON (keys in docs/CLI.md, \"curve\"): every sample\n"
             "                  with arc length s, xyz, face, barycentrics, T, N, n and kappa_g\n"
             "\n"
             "Without --json: the length, each point's snap distance and arc length, and one line per\n"
             "sample: s, x, y, z, T and kappa_g (positive: turning toward N = n x T).",
             &run_curve);

}  // namespace geotext::cli
