// `geotext info MESH [--json]`: counts, topology and geometry of a mesh file, including
// what the loader had to repair (docs/CLI.md "info").
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/base/errors.h"
#include "core/base/format_number.h"
#include "core/mesh/load_mesh.h"
#include "core/mesh/mesh_info.h"
#include "core/patch/check_patch.h"
#include "core/project/base_check.h"
#include "editor/cli/verb.h"

namespace geotext::cli {
namespace {

nlohmann::json vec_json(const Vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

int run_info(Args& args) {
  const bool json = args.flag("--json");
  auto file = args.positional();
  if (!file) throw InputError("missing MESH argument (see geotext info --help)");
  args.finish();
  LoadedMesh loaded = load_mesh(*file);
  const MeshInfo i = compute_mesh_info(loaded.mesh, &loaded.report);
  // The exact check the builds use on the base (core/project/base_check.h): an output keeps
  // these pairs, so a mesh with any cannot give a valid solid.
  const auto pairs = find_self_intersections(loaded.mesh);
  std::vector<std::string> warnings = i.warnings;
  if (!pairs.empty()) warnings.push_back(describe_base_intersections(loaded.mesh, *file, pairs));
  if (json) {
    nlohmann::json out{
        {"file", *file},
        {"vertices", i.vertices},
        {"faces", i.faces},
        {"edges", i.edges},
        {"welded_vertices", i.welded_vertices},
        {"dropped_faces", i.dropped_faces},
        {"degenerate_faces", i.degenerate_faces},
        {"triangulated_polygons", i.triangulated_polygons},
        {"flipped_faces", i.flipped_faces},
        {"reversed_inside_out", i.reversed_inside_out},
        {"unreferenced_vertices", loaded.report.unreferenced_vertices},
        {"isolated_vertices", i.isolated_vertices},
        {"components", i.components},
        {"boundary_loops", i.boundary_loops},
        {"closed", i.closed},
        {"non_manifold_vertices", i.non_manifold_vertices},
        {"non_manifold_edges", i.non_manifold_edges},
        {"euler_characteristic", i.euler_characteristic},
        {"genus", i.genus ? nlohmann::json(*i.genus) : nlohmann::json(nullptr)},
        {"bbox", {{"min", vec_json(i.bbox.min)}, {"max", vec_json(i.bbox.max)},
                  {"size", vec_json(i.bbox.extent())}, {"diagonal", i.bbox.diagonal()}}},
        {"area", i.area},
        {"volume", i.volume ? nlohmann::json(*i.volume) : nlohmann::json(nullptr)},
        {"mean_edge_length", i.mean_edge_length},
        {"self_intersection_pairs", pairs.size()},
        {"warnings", warnings}};
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  std::printf("%s\n", file->c_str());
  auto row = [](const char* name, const std::string& value) {
    std::printf("  %-22s %s\n", name, value.c_str());
  };
  auto vec = [](const Vec3& v) {
    return format_number(v.x) + ", " + format_number(v.y) + ", " + format_number(v.z);
  };
  row("vertices", std::to_string(i.vertices));
  row("faces", std::to_string(i.faces));
  row("edges", std::to_string(i.edges));
  row("welded vertices", std::to_string(i.welded_vertices));
  row("dropped faces", std::to_string(i.dropped_faces));
  row("degenerate faces", std::to_string(i.degenerate_faces));
  row("triangulated polygons", std::to_string(i.triangulated_polygons));
  row("flipped faces", std::to_string(i.flipped_faces));
  row("reversed inside out", i.reversed_inside_out ? "yes" : "no");
  row("isolated vertices", std::to_string(i.isolated_vertices));
  row("components", std::to_string(i.components));
  row("boundary loops", std::to_string(i.boundary_loops));
  row("closed", i.closed ? "yes" : "no");
  row("non-manifold vertices", std::to_string(i.non_manifold_vertices));
  row("non-manifold edges", std::to_string(i.non_manifold_edges));
  row("euler characteristic", std::to_string(i.euler_characteristic));
  row("genus", i.genus ? std::to_string(*i.genus) : "- (not closed)");
  row("bbox min", vec(i.bbox.min));
  row("bbox max", vec(i.bbox.max));
  row("bbox size", vec(i.bbox.extent()));
  row("area", format_number(i.area));
  row("volume", i.volume ? format_number(*i.volume) : "- (not closed)");
  row("mean edge length", format_number(i.mean_edge_length));
  row("self-intersections", pairs.empty() ? std::string("none (exact check)")
                                          : std::to_string(pairs.size()) + " face pairs (exact check)");
  for (const std::string& w : warnings) std::printf("  warning: %s\n", w.c_str());
  return 0;
}

}  // namespace

GEOTEXT_VERB("info", "counts, bbox, boundary loops, closed, non-manifold, genus of a mesh",
             "usage: geotext info MESH [--json]\n"
             "\n"
             "Loads MESH (.obj .ply .stl .off .gltf .glb) the way the editor does and prints\n"
             "its figures: vertices, faces, edges; what loading repaired (welded coincident\n"
             "vertices, dropped non-manifold faces, degenerate faces, triangulated polygons,\n"
             "faces flipped to a consistent orientation, a closed surface that was inside out\n"
             "reversed); connected components, boundary\n"
             "loops, whether it is closed, non-manifold vertices and edges, Euler\n"
             "characteristic, genus (closed meshes only), bounding box, surface area,\n"
             "enclosed volume (closed meshes only), mean edge length, and the face pairs that\n"
             "intersect (CGAL's exact predicates; a mesh with any cannot give a valid solid).\n"
             "A file that cannot be read is reported with its name and, for text formats,\n"
             "the line; the exit code is then 1.\n"
             "\n"
             "options:\n"
             "  --json   print one JSON object instead (keys in docs/CLI.md, section info)",
             &run_info);

}  // namespace geotext::cli
