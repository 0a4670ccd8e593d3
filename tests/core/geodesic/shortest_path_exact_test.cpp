// shortest_path against an independent exact answer: CGAL's Surface_mesh_shortest_path
// (Xin & Wang's exact polyhedral geodesics, a global search) on the same triangles. The
// local search is never shorter than the exact distance; between nearby points of curved
// meshes it finds that geodesic from either end nearly always, and otherwise a geodesic
// within 1e-3 of its length (another strip of faces, taut in itself).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include "core/geodesic/shortest_path.h"
#include "tests/core/geodesic/geodesic_test_util.h"

namespace geotext {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Traits = CGAL::Surface_mesh_shortest_path_traits<Kernel, CgalMesh>;
using CgalShortestPath = CGAL::Surface_mesh_shortest_path<Traits>;

// The exact geodesic distances from a source point of one mesh.
class ExactDistances {
 public:
  explicit ExactDistances(const MeshGeometry& g) : g_(g) {
    for (const Vec3& p : g.positions) mesh_.add_vertex(Kernel::Point_3(p.x, p.y, p.z));
    for (const auto& c : g.corners) {
      const auto f = mesh_.add_face(CgalMesh::Vertex_index(c[0]), CgalMesh::Vertex_index(c[1]), CgalMesh::Vertex_index(c[2]));
      EXPECT_TRUE(f != CgalMesh::null_face());
    }
  }
  // CGAL's face location of p: barycentrics over source(h), target(h), target(next(h)) of
  // the face's halfedge h, our face-corner barycentrics permuted to match.
  CgalShortestPath::Face_location location(const SurfacePoint& p) const {
    const CgalMesh::Face_index f(static_cast<CgalMesh::size_type>(p.face));
    const auto h = mesh_.halfedge(f);
    const std::array<int, 3> order = {static_cast<int>(mesh_.source(h)), static_cast<int>(mesh_.target(h)),
                                      static_cast<int>(mesh_.target(mesh_.next(h)))};
    std::array<double, 3> w{};
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        if (g_.corners[p.face][k] == order[i]) w[i] = p.bary[k];
    return {f, CGAL::make_array(w[0], w[1], w[2])};
  }
  double distance(const SurfacePoint& a, const SurfacePoint& b) {
    CgalShortestPath sp(mesh_);
    const auto la = location(a), lb = location(b);
    sp.add_source_point(la.first, la.second);
    return sp.shortest_distance_to_source_points(lb.first, lb.second).first;
  }

 private:
  const MeshGeometry& g_;
  CgalMesh mesh_;
};

TEST(ShortestPath, EqualsTheExactPolyhedralGeodesicOnCurvedMeshes) {
  std::vector<Mesh> meshes;
  meshes.push_back(make_icosphere({.radius = 1, .subdivisions = 3}));
  meshes.push_back(make_torus({.major_radius = 1, .minor_radius = 0.35, .major_segments = 32, .minor_segments = 16}));
  Mesh bumpy = make_icosphere({.radius = 1, .subdivisions = 3});
  displace_noise(bumpy, {.amplitude = 0.05, .frequency = 3});
  meshes.push_back(std::move(bumpy));
  for (size_t m = 0; m < meshes.size(); ++m) {
    const MeshGeometry g = make_mesh_geometry(meshes[m]);
    ExactDistances exact(g);
    std::mt19937 rng(9);
    int compared = 0, longer = 0;
    double worst = 0;
    for (int i = 0; i < 1000 && compared < 30; ++i) {
      const SurfacePoint a = test::random_point(g, rng), b = test::random_point(g, rng);
      if (glm::length(position(g, a) - position(g, b)) > 0.8) continue;  // keep paths local
      const double d = exact.distance(a, b);
      ASSERT_GT(d, 0.0);
      for (const PathResult& r : {shortest_path(g, a, b), shortest_path(g, b, a)}) {
        ASSERT_TRUE(r.ok) << r.failure;
        test::expect_valid_path(g, r.path);
        EXPECT_NEAR(path_length(g, r.path), r.length, 1e-12 * r.length);
        EXPECT_GE(r.length, d * (1 - 1e-9)) << "mesh " << m << " trial " << i << ": shorter than the exact geodesic";
        EXPECT_LE(r.length, d * (1 + 1e-3)) << "mesh " << m << " trial " << i << ": far from the shortest geodesic";
        if (r.length > d * (1 + 1e-9)) ++longer;
        worst = std::max(worst, r.length / d - 1);
      }
      ++compared;
    }
    EXPECT_EQ(compared, 30) << "mesh " << m;
    EXPECT_LE(longer, 6) << "mesh " << m << ": of 60 paths, " << longer << " are not the shortest";
    RecordProperty("mesh_" + std::to_string(m), std::to_string(longer) + " longer, worst " + std::to_string(worst));
  }
}

}  // namespace
}  // namespace geotext
