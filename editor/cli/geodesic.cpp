// `geotext geodesic trace|path`: the geodesic toolkit from the command line:
// a straightest geodesic (exponential map) from a point, or the shortest geodesic between
// two points, printed with every edge crossing so core/geodesic can be checked headless.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/base/errors.h"
#include "core/geodesic/shortest_path.h"
#include "core/geodesic/surface_query.h"
#include "core/geodesic/trace_geodesic.h"
#include "core/mesh/load_mesh.h"
#include "core/project/snap_curve_points.h"
#include "editor/cli/verb.h"

namespace geotext::cli {
namespace {

using nlohmann::json;

json v3(const Vec3& v) { return json::array({v.x, v.y, v.z}); }

const char* kind_name(SurfacePointKind k) {
  switch (k) {
    case SurfacePointKind::Vertex: return "vertex";
    case SurfacePointKind::Edge: return "edge";
    default: return "face";
  }
}

json point_json(const MeshGeometry& geom, const SurfacePoint& p) {
  return {{"xyz", v3(position(geom, p))}, {"face", p.face}, {"bary", v3(p.bary)},
          {"kind", kind_name(p.kind)}};
}

json snapped_json(const Vec3& given, const SnappedPoint& s) {
  return {{"given", v3(given)}, {"xyz", v3(s.position)}, {"face", s.point.face},
          {"bary", v3(s.point.bary)}, {"distance", s.distance}};
}

void print_point(const char* label, const MeshGeometry& geom, const SurfacePoint& p) {
  const Vec3 x = position(geom, p);
  std::printf("%s %.12g %.12g %.12g  face %d  bary %.12g %.12g %.12g  (%s)\n", label, x.x, x.y, x.z, p.face,
              p.bary.x, p.bary.y, p.bary.z, kind_name(p.kind));
}

void print_polyline(const MeshGeometry& geom, const SurfacePath& path) {
  std::printf("polyline (%zu points):\n", path.points.size());
  for (const auto& p : path.points) {
    const Vec3 x = position(geom, p);
    std::printf("  %.12g %.12g %.12g  face %d  %s\n", x.x, x.y, x.z, p.face, kind_name(p.kind));
  }
}

struct Loaded {
  LoadedMesh mesh;
  MeshGeometry geom;
};

Loaded load(const std::string& path) {
  Loaded l{load_mesh(path), {}};
  l.geom = make_mesh_geometry(l.mesh.mesh);
  return l;
}

int run_trace(Args& args) {
  const std::string mesh_path = args.required("--mesh");
  const Vec3 from = parse_vec3(args.required("--from"), "--from");
  const Vec3 dir = parse_vec3(args.required("--dir"), "--dir");
  const std::string length_text = args.required("--length");
  const bool as_json = args.flag("--json");
  args.finish();
  const double length = parse_number(length_text, "--length");
  if (!std::isfinite(length) || length < 0.0)
    throw InputError("--length must be a finite number >= 0, got " + length_text);
  if (!(glm::length(dir) > 0.0)) throw InputError("--dir must be a nonzero vector");

  const Loaded l = load(mesh_path);
  const SurfaceQuery query(l.mesh.mesh);
  SnapOptions snap_opt;
  snap_opt.point_name = [](size_t) { return std::string("--from"); };
  const SnappedPoint start = snap_positions(l.geom, query, {from}, snap_opt).points[0];
  // The direction is projected onto the start face's plane.
  const Vec2 d = to_face(l.geom, start.point.face, dir);
  if (!(glm::length(d) > 1e-12 * glm::length(dir)))
    throw InputError("--dir is perpendicular to the surface at --from; give a tangent direction");
  const TraceResult r = trace_geodesic(l.geom, start.point, d, length);
  const Vec3 dir_world = glm::normalize(to_world(l.geom, start.point.face, d));

  if (!as_json) {
    std::printf("from snapped %.3g from the given position\n", start.distance);
    print_point("end", l.geom, r.end);
    std::printf("length traced %.12g of %.12g (remaining %.12g), hit_boundary %s, %d crossings\n",
                r.length_traced, length, r.remaining_length, r.hit_boundary ? "yes" : "no", r.steps);
    std::printf("end direction %.9g %.9g %.9g\n", r.end_direction_world.x, r.end_direction_world.y,
                r.end_direction_world.z);
    print_polyline(l.geom, r.path);
    return 0;
  }
  json out;
  out["mesh"] = mesh_path;
  out["from"] = snapped_json(from, start);
  out["direction"] = v3(dir_world);
  out["length"] = length;
  out["length_traced"] = r.length_traced;
  out["remaining_length"] = r.remaining_length;
  out["hit_boundary"] = r.hit_boundary;
  out["hit_step_limit"] = r.hit_step_limit;
  out["steps"] = r.steps;
  out["end"] = point_json(l.geom, r.end);
  out["end_direction"] = v3(r.end_direction_world);
  out["path"] = json::array();
  for (const auto& p : r.path.points) out["path"].push_back(point_json(l.geom, p));
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

int run_path(Args& args) {
  const std::string mesh_path = args.required("--mesh");
  const Vec3 from = parse_vec3(args.required("--from"), "--from");
  const Vec3 to = parse_vec3(args.required("--to"), "--to");
  const bool as_json = args.flag("--json");
  const int budget = args.integer("--max-faces", PathOptions{}.max_visited_faces);
  args.finish();
  if (budget < 1) throw InputError("--max-faces must be at least 1");

  const Loaded l = load(mesh_path);
  const SurfaceQuery query(l.mesh.mesh);
  SnapOptions snap_opt;
  snap_opt.point_name = [](size_t i) { return std::string(i == 0 ? "--from" : "--to"); };
  const SnapCurveResult snapped = snap_positions(l.geom, query, {from, to}, snap_opt);
  PathOptions opt;
  opt.max_visited_faces = budget;
  const PathResult r = shortest_path(l.geom, snapped.points[0].point, snapped.points[1].point, opt);
  if (!r.ok) throw InputError(r.failure + " (from " + mesh_path + ")");

  if (!as_json) {
    std::printf("from snapped %.3g, to snapped %.3g from the given positions\n", snapped.points[0].distance,
                snapped.points[1].distance);
    print_point("start", l.geom, r.path.points.front());
    print_point("end", l.geom, r.path.points.back());
    std::printf("length %.12g, %d faces searched, %d straightening reroutes\n", r.length, r.visited_faces,
                r.straighten_rounds);
    print_polyline(l.geom, r.path);
    return 0;
  }
  json out;
  out["mesh"] = mesh_path;
  out["from"] = snapped_json(from, snapped.points[0]);
  out["to"] = snapped_json(to, snapped.points[1]);
  out["length"] = r.length;
  out["visited_faces"] = r.visited_faces;
  out["straighten_rounds"] = r.straighten_rounds;
  out["start"] = point_json(l.geom, r.path.points.front());
  out["end"] = point_json(l.geom, r.path.points.back());
  out["path"] = json::array();
  for (const auto& p : r.path.points) out["path"].push_back(point_json(l.geom, p));
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

int run_geodesic(Args& args) {
  const std::optional<std::string> sub = args.positional();
  if (!sub) throw InputError("geodesic needs a subcommand: trace or path (see geotext geodesic --help)");
  if (*sub == "trace") return run_trace(args);
  if (*sub == "path") return run_path(args);
  throw InputError("unknown geodesic subcommand '" + *sub + "': use trace or path");
}

}  // namespace

GEOTEXT_VERB("geodesic", "straightest geodesic (trace) or shortest geodesic (path) on a mesh",
             "usage: geotext geodesic trace --mesh M --from X,Y,Z --dir X,Y,Z --length L [--json]\n"
             "       geotext geodesic path  --mesh M --from X,Y,Z --to X,Y,Z [--max-faces N] [--json]\n"
             "\n"
             "trace: the straightest geodesic (Polthier & Schmies; the exponential map) from --from\n"
             "  along --dir for arc length --length: straight within faces, unfolded across edges,\n"
             "  leaving a vertex with half its angle sum on each side. It stops at a mesh boundary\n"
             "  (hit_boundary, with the remaining length). --dir is projected onto the surface at\n"
             "  the start point.\n"
             "path: the shortest geodesic between --from and --to, found locally (a strip of faces\n"
             "  searched from one point towards the other, shortened and straightened); the search\n"
             "  gives up after --max-faces faces (default 200000) rather than sweep the whole mesh.\n"
             "\n"
             "Points snap to the closest surface point; one farther than 5% of the bounding-box\n"
             "diagonal is an error.\n"
             "\n"
             "  --mesh M        mesh file (OBJ, PLY, STL, OFF, glTF, GLB)\n"
             "  --from X,Y,Z    start point\n"
             "  --dir X,Y,Z     (trace) initial direction, any length\n"
             "  --length L      (trace) arc length to travel, mesh units, >= 0\n"
             "  --to X,Y,Z      (path) end point\n"
             "  --max-faces N   (path) search budget in faces\n"
             "  --json          print JSON (keys in docs/CLI.md, \"geodesic\")\n"
             "\n"
             "Without --json: the end point (xyz, face, barycentrics), the length, hit_boundary\n"
             "(trace), and the polyline with every edge and vertex crossing.",
             &run_geodesic);

}  // namespace geotext::cli
