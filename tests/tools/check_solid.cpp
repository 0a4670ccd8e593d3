// geotext_check_solid: an independent judge of whether a mesh file is a valid closed solid.
// It uses CGAL alone (no GeoText code), so GeoText's outputs are checked by code that did
// not build them. Prints one JSON line; exit 0 valid, 3 read but invalid, 2 not readable.
//
//   geotext_check_solid [--pairs] MESH     (.ply ascii/binary, .off, .obj, .stl)
//
// The file is read as a polygon soup by CGAL's own readers (CGAL::IO::read_polygon_mesh
// refuses a soup that is not an oriented 2-manifold, which would make a broken output look
// unreadable instead of invalid). Validity, with exact predicates (Epick), every key true:
//   oriented_manifold  PMP::is_polygon_soup_a_polygon_mesh: every edge in at most two faces,
//                      once each way, and every vertex a single fan
//   closed             CGAL::is_closed (no border edge)
//   self_intersection_pairs  PMP::self_intersections: faces that meet other than in their
//                      shared edge or vertex; a degenerate face counts as (f, f)
//   outward_oriented   PMP::is_outward_oriented (when closed; CGAL tests the component
//                      holding the extreme vertex, does_bound_a_volume covers every one)
//   bounds_volume      PMP::does_bound_a_volume (when closed and free of self-intersections):
//                      the components nest with alternating orientations
// A soup that is not an oriented manifold is made one by PMP::orient_polygon_soup (which
// splits the vertices at non-manifold spots) before closed and the pairs are counted, so
// faces that meet only at such a vertex count as a pair; the other two keys stay null.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cstddef>
#include <exception>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Face = Mesh::Face_index;
namespace PMP = CGAL::Polygon_mesh_processing;

constexpr int kValid = 0;
constexpr int kUnreadable = 2;
constexpr int kInvalid = 3;

int usage() {
  std::cerr << "usage: geotext_check_solid [--pairs] MESH (.ply .off .obj .stl)\n";
  return kUnreadable;
}

int check(const std::string& file, bool list_pairs) {
  if (!std::filesystem::is_regular_file(file)) {
    std::cerr << file << ": no such file\n";
    return kUnreadable;
  }
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_polygon_soup(file, points, polygons)) {
    std::cerr << file << ": CGAL cannot read it as a PLY, OFF, OBJ or STL mesh\n";
    return kUnreadable;
  }
  if (polygons.empty()) {
    std::cerr << file << ": the file has no faces\n";
    return kUnreadable;
  }
  for (const auto& polygon : polygons)
    for (std::size_t v : polygon)
      if (v >= points.size()) {
        std::cerr << file << ": a face uses vertex " << v << " of " << points.size() << "\n";
        return kUnreadable;
      }

  nlohmann::json out = {{"file", file}, {"faces", polygons.size()}, {"vertices", points.size()},
                        {"oriented_manifold", false}, {"closed", nullptr},
                        {"self_intersection_pairs", nullptr}, {"outward_oriented", nullptr},
                        {"bounds_volume", nullptr}, {"valid", false}};
  const bool oriented_manifold = PMP::is_polygon_soup_a_polygon_mesh(polygons);
  out["oriented_manifold"] = oriented_manifold;
  if (!oriented_manifold) {
    for (const auto& polygon : polygons)
      if (std::set<std::size_t>(polygon.begin(), polygon.end()).size() < 3) {
        std::cout << out.dump() << "\n";  // orient_polygon_soup needs distinct corners
        return kInvalid;
      }
    PMP::orient_polygon_soup(points, polygons);
    if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
      std::cout << out.dump() << "\n";
      return kInvalid;
    }
  }

  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (!CGAL::is_triangle_mesh(mesh)) {
    PMP::triangulate_faces(mesh);
    std::cerr << file << ": polygons triangulated; face indices refer to the triangles\n";
    out["faces"] = mesh.number_of_faces();
  }

  const bool closed = CGAL::is_closed(mesh);
  std::vector<std::pair<Face, Face>> pairs;
  PMP::self_intersections(mesh, std::back_inserter(pairs));
  out["closed"] = closed;
  out["self_intersection_pairs"] = pairs.size();
  bool valid = oriented_manifold && closed && pairs.empty();
  if (closed && oriented_manifold) {
    const bool outward = PMP::is_outward_oriented(mesh);
    out["outward_oriented"] = outward;
    valid = valid && outward;
    if (pairs.empty()) {
      const bool volume = PMP::does_bound_a_volume(mesh);
      out["bounds_volume"] = volume;
      valid = valid && volume;
    }
  }
  out["valid"] = valid;
  if (list_pairs) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& [a, b] : pairs) list.push_back({std::size_t(a), std::size_t(b)});
    out["pairs"] = list;
  }
  std::cout << out.dump() << "\n";
  return valid ? kValid : kInvalid;
}

}  // namespace

int main(int argc, char** argv) {
  bool list_pairs = false;
  std::string file;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--pairs") {
      list_pairs = true;
    } else if (arg == "--help" || arg == "-h") {
      usage();
      return kValid;
    } else if (!arg.empty() && arg[0] == '-') {
      std::cerr << "unknown option " << arg << "\n";
      return usage();
    } else if (file.empty()) {
      file = arg;
    } else {
      std::cerr << "one mesh file only\n";
      return usage();
    }
  }
  if (file.empty()) return usage();
  try {
    return check(file, list_pairs);
  } catch (const std::exception& e) {
    std::cerr << file << ": " << e.what() << "\n";
    return kUnreadable;
  }
}
