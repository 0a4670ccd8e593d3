// Zero-area and needle faces under geodesics (degenerate_meshes.h): every grid there is a
// flat plane, so a straightest geodesic is the straight line, a shortest path is the chord
// and glerp is linear interpolation, whatever the triangulation does at the defect. And the
// failures that have no answer say so instead of returning a guess.
#include <cmath>

#include "core/geodesic/geodesic_bezier.h"
#include "core/geodesic/shortest_path.h"
#include "core/geodesic/trace_geodesic.h"
#include "tests/core/geodesic/degenerate_meshes.h"
#include "tests/core/geodesic/geodesic_test_util.h"

namespace geotext {
namespace {

using test::Defect;
using test::DegenerateGrid;
using test::kPi;
using test::make_degenerate_grid;

struct Case {
  const char* name;
  Defect defect;
  double eps;  // needle size
  double tol;  // accuracy of a straight line through the defect
};
// A line passing a vertex within the snap tolerance (1e-9 of an edge) goes through it, which
// moves it by as much; a needle thinner than that tolerance is crossed as a segment, which
// bends a line through it by about its aspect ratio.
const Case kCases[] = {{"collinear", Defect::Collinear, 0, 2e-9},
                       {"coincident", Defect::Coincident, 0, 2e-9},
                       {"triple", Defect::Triple, 0, 2e-9},
                       {"needle 1e-9", Defect::Needle, 1e-9, 1e-8},
                       {"needle 1e-7", Defect::Needle, 1e-7, 1e-8}};

void expect_finite(const MeshGeometry& g, const SurfacePoint& p, const char* what) {
  ASSERT_GE(p.face, 0) << what;
  ASSERT_LT(p.face, g.num_faces) << what;
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(std::isfinite(p.bary[k])) << what;
  const Vec3 x = position(g, p);
  ASSERT_TRUE(std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z)) << what;
}

// The surface point at grid coordinates (x, y).
SurfacePoint at(const MeshGeometry& g, const DegenerateGrid& d, double x, double y) {
  return test::locate(g, d.at(x, y));
}

TEST(DegenerateFaces, GeometryFlagsThemAndBorrowsTheSurroundingNormal) {
  for (const Case& c : kCases) {
    const DegenerateGrid d = make_degenerate_grid(c.defect, 3, c.eps);
    const MeshGeometry g = make_mesh_geometry(d.mesh);
    ASSERT_FALSE(d.defect_faces.empty()) << c.name;
    int flagged = 0;
    for (int f = 0; f < g.num_faces; ++f) {
      flagged += g.face_degenerate[f];
      // Every frame is orthonormal and its normal is the plane's (the old default +z is not).
      EXPECT_LT(glm::length(g.frames[f].n - d.normal()), 1e-9) << c.name << " face " << f;
      EXPECT_NEAR(glm::dot(g.frames[f].e1, g.frames[f].e2), 0.0, 1e-12);
      EXPECT_NEAR(glm::length(g.frames[f].e2), 1.0, 1e-12);
    }
    for (int v = 0; v < g.num_vertices; ++v)
      EXPECT_LT(glm::length(g.vertex_normals[v] - d.normal()), 1e-9) << c.name << " vertex " << v;
    // Zero-area faces and the needle under the snap tolerance are degenerate; a 1e-7 needle is not.
    const bool real_needle = c.defect == Defect::Needle && c.eps > 1e-8;
    const int expected = real_needle ? 0 : static_cast<int>(d.defect_faces.size());
    EXPECT_EQ(flagged, expected) << c.name;
  }
}

// A point of a zero-area face keeps its position through classify() and bary_from_layout();
// barycentrics in such a face are not unique, and the old rules picked a vertex or an edge
// of zero length.
TEST(DegenerateFaces, ClassifyAndLayoutBarycentricsKeepThePosition) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (Defect defect : {Defect::Collinear, Defect::Coincident, Defect::Triple}) {
    const DegenerateGrid d = make_degenerate_grid(defect);
    const MeshGeometry g = make_mesh_geometry(d.mesh);
    for (int f : d.defect_faces) {
      for (int i = 0; i < 200; ++i) {
        SurfacePoint p;
        p.face = f;
        p.bary = Vec3(u(rng), u(rng), u(rng));
        if (i < 3) p.bary = Vec3(i == 0 ? 0.5 : 0.0, i == 1 ? 0.0 : 0.5, i == 2 ? 0.0 : 0.5);
        p.bary /= p.bary.x + p.bary.y + p.bary.z;
        const Vec3 x = position(g, p);
        const SurfacePoint k = classify(g, p);
        expect_finite(g, k, "classify");
        EXPECT_NE(k.kind, SurfacePointKind::Face) << "a zero-area face has no interior";
        EXPECT_LT(glm::length(position(g, k) - x), 1e-12) << "face " << f << " bary " << p.bary.x << " "
                                                          << p.bary.y << " " << p.bary.z;
        SurfacePoint back;
        back.face = f;
        back.bary = bary_from_layout(g, f, layout_position(g, p));
        expect_finite(g, back, "bary_from_layout");
        EXPECT_NEAR(back.bary.x + back.bary.y + back.bary.z, 1.0, 1e-12);
        EXPECT_GE(std::min({back.bary.x, back.bary.y, back.bary.z}), 0.0);
        EXPECT_LT(glm::length(position(g, back) - x), 1e-12);
      }
    }
  }
}

// Straight lines through the defect from every direction: through the degenerate faces'
// edges, exactly through the coincident vertices, and starting on them.
TEST(DegenerateFaces, TracesCrossThemStraight) {
  for (const Case& c : kCases) {
    const DegenerateGrid d = make_degenerate_grid(c.defect, 3, c.eps);
    const MeshGeometry g = make_mesh_geometry(d.mesh);
    int through_vertex = 0;
    for (Vec2 centre : {Vec2(0.0, 0.3), Vec2(0.0, 0.5), Vec2(0.0, 0.0), Vec2(0.0, -0.4), Vec2(2e-10, 1e-10)}) {
      for (int k = 0; k < 48; ++k) {
        const double a = 2 * kPi * (k + 0.25 * (k % 3)) / 48;
        const Vec3 dir = d.dir(a);
        const Vec3 from = d.at(centre.x, centre.y) - 0.9 * dir;
        const SurfacePoint start = test::locate(g, from);
        const double L = 1.8;
        const TraceResult r = trace_geodesic(g, start, to_face(g, start.face, dir), L);
        SCOPED_TRACE(std::string(c.name) + " centre " + std::to_string(centre.x) + "," +
                     std::to_string(centre.y) + " angle " + std::to_string(a));
        EXPECT_FALSE(r.hit_boundary);
        EXPECT_FALSE(r.hit_degenerate_face);
        EXPECT_FALSE(r.hit_step_limit);
        EXPECT_NEAR(r.length_traced, L, 1e-12);
        EXPECT_LT(glm::length(position(g, r.end) - (from + L * dir)), c.tol);
        EXPECT_LT(glm::length(r.end_direction_world - dir), 1e4 * c.tol);
        test::expect_valid_path(g, r.path);
        for (const SurfacePoint& p : r.path.points) {
          expect_finite(g, p, "path point");
          through_vertex += p.kind == SurfacePointKind::Vertex && position(g, p) == d.at(0, 0);
        }
      }
    }
    if (c.defect != Defect::Needle) {
      EXPECT_GT(through_vertex, 0) << c.name << ": no trace met A itself";
    }
  }
}

TEST(DegenerateFaces, TracesStartingOnThemGoStraight) {
  for (const Case& c : kCases) {
    const DegenerateGrid d = make_degenerate_grid(c.defect, 3, c.eps);
    const MeshGeometry g = make_mesh_geometry(d.mesh);
    std::vector<SurfacePoint> starts;
    // A, and its twins, expressed in every face around them (degenerate ones included).
    for (int f = 0; f < g.num_faces; ++f)
      for (int k = 0; k < 3; ++k)
        if (glm::length(g.positions[g.corners[f][k]] - d.at(0, 0)) == 0.0 && f != d.point_face)
          starts.push_back(vertex_point(g, f, k));
    // Points on the degenerate faces' edges, in those faces.
    for (int f : d.defect_faces)
      for (int slot = 0; slot < 3; ++slot)
        if (g.edge_length[f][slot] > 1e-6) starts.push_back(edge_point(g, f, slot, 0.37));
    ASSERT_FALSE(starts.empty());
    for (const SurfacePoint& s : starts) {
      for (int k = 0; k < 16; ++k) {
        const Vec3 dir = d.dir(2 * kPi * (k + 0.1) / 16);
        const Vec2 local = to_face(g, s.face, dir);
        const TraceResult r = trace_geodesic(g, s, local, 0.9);
        SCOPED_TRACE(std::string(c.name) + " start face " + std::to_string(s.face) + " k " + std::to_string(k));
        EXPECT_FALSE(r.hit_boundary || r.hit_degenerate_face || r.hit_step_limit);
        EXPECT_LT(glm::length(position(g, r.end) - (position(g, s) + 0.9 * dir)), c.tol);
        test::expect_valid_path(g, r.path);
      }
    }
  }
}

// A face whose three corners coincide has no wedge to leave through: a trace that starts on
// it is reported as stopped there, at its start, not sent off in some direction.
TEST(DegenerateFaces, TraceFromAFaceWithoutWedgesReportsIt) {
  const DegenerateGrid d = make_degenerate_grid(Defect::Triple);
  const MeshGeometry g = make_mesh_geometry(d.mesh);
  ASSERT_GE(d.point_face, 0);
  const SurfacePoint s = vertex_point(g, d.point_face, 0);
  const TraceResult r = trace_geodesic(g, s, Vec2(1.0, 0.0), 0.5);
  EXPECT_TRUE(r.hit_degenerate_face);
  EXPECT_FALSE(r.hit_boundary);
  EXPECT_EQ(r.length_traced, 0.0);
  EXPECT_EQ(r.remaining_length, 0.5);
  expect_finite(g, r.end, "end");
  EXPECT_EQ(position(g, r.end), d.at(0, 0));
  // The same point entered from a real face is an ordinary flat point.
  const SurfacePoint from = at(g, d, -0.5, -0.2);
  const Vec3 dir = glm::normalize(d.at(0.5, 0.2));
  const TraceResult t = trace_geodesic(g, from, to_face(g, from.face, dir), 2 * glm::length(d.at(0.5, 0.2)));
  EXPECT_FALSE(t.hit_degenerate_face);
  EXPECT_LT(glm::length(position(g, t.end) - d.at(0.5, 0.2)), 1e-12);
}

TEST(DegenerateFaces, ShortestPathsGlerpAndLogMapAcrossThemAreStraight) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (const Case& c : kCases) {
    const DegenerateGrid d = make_degenerate_grid(c.defect, 3, c.eps);
    const MeshGeometry g = make_mesh_geometry(d.mesh);
    std::vector<SurfacePoint> pts = {at(g, d, 0, 0), at(g, d, 0, 0.3), at(g, d, 0, 0.5), at(g, d, 0, -0.5)};
    for (int i = 0; i < 40; ++i) pts.push_back(at(g, d, u(rng), u(rng)));
    for (size_t i = 0; i < pts.size(); ++i)
      for (size_t j = i + 1; j < pts.size(); j += 3) {
        const SurfacePoint &a = pts[i], &b = pts[j];
        const Vec3 pa = position(g, a), pb = position(g, b);
        SCOPED_TRACE(std::string(c.name) + " path " + std::to_string(i) + " -> " + std::to_string(j));
        const PathResult p = shortest_path(g, a, b);
        ASSERT_TRUE(p.ok) << p.failure;
        EXPECT_NEAR(p.length, glm::length(pb - pa), c.tol);
        test::expect_valid_path(g, p.path);
        for (const SurfacePoint& q : p.path.points) expect_finite(g, q, "path point");
        const GlerpResult m = glerp(g, a, b, 0.3);
        EXPECT_FALSE(m.path_failed);
        EXPECT_LT(glm::length(position(g, m.point) - (0.7 * pa + 0.3 * pb)), c.tol);
        if (glm::length(pb - pa) < 1e-6) continue;
        const LogMap lm = log_map(g, a, b);
        ASSERT_TRUE(lm.ok);
        EXPECT_TRUE(std::isfinite(lm.direction.x) && std::isfinite(lm.direction.y));
        EXPECT_NEAR(lm.length, glm::length(pb - pa), c.tol);
        // exp(log b) = b, from a itself (its vertex convention) and from lm.start.
        const TraceResult t = trace_geodesic(g, a, lm.direction, lm.length);
        EXPECT_LT(glm::length(position(g, t.end) - pb), 1e3 * c.tol);
        const TraceResult t2 = trace_geodesic(g, lm.start, lm.start_direction, lm.length);
        EXPECT_LT(glm::length(position(g, t2.end) - pb), 1e3 * c.tol);
      }
  }
}

// Two separate planes: no path joins them, and glerp, de Casteljau and the log map say so
// rather than returning an endpoint as the "interpolation".
TEST(DegenerateFaces, NoPathIsReportedNotGuessed) {
  Mesh mesh;
  for (double z : {0.0, 5.0}) {
    const int base = static_cast<int>(mesh.n_vertices());
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) mesh.add_vertex(to_om(Vec3(i, j, z)));
    auto vh = [&](int i, int j) { return OpenMesh::VertexHandle(base + 3 * i + j); };
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        mesh.add_face(vh(i, j), vh(i + 1, j), vh(i + 1, j + 1));
        mesh.add_face(vh(i, j), vh(i + 1, j + 1), vh(i, j + 1));
      }
  }
  const MeshGeometry g = make_mesh_geometry(mesh);
  const SurfacePoint a = test::locate(g, Vec3(0.4, 0.7, 0.0)), b = test::locate(g, Vec3(1.3, 0.2, 5.0));
  const GlerpResult m = glerp(g, a, b, 0.5);
  EXPECT_TRUE(m.path_failed);
  EXPECT_NE(m.failure.find("different connected components"), std::string::npos) << m.failure;
  EXPECT_EQ(m.point.face, a.face);
  EXPECT_FALSE(glerp(g, a, b, 0.0).path_failed);  // t = 0 and 1 need no path
  EXPECT_FALSE(glerp(g, a, b, 1.0).path_failed);

  const SurfacePoint a2 = test::locate(g, Vec3(1.5, 1.5, 0.0));
  const SurfacePoint ctrl[3] = {a, b, a2};
  const GlerpResult e = eval_geodesic_bezier(g, ctrl, 0.5);
  EXPECT_TRUE(e.path_failed);
  for (auto mode : {BezierSampling::Uniform, BezierSampling::Adaptive}) {
    const BezierResult r = geodesic_bezier(g, ctrl, {.sampling = mode});
    EXPECT_FALSE(r.ok);
    EXPECT_FALSE(r.failure.empty());
    test::expect_valid_path(g, r.path);
  }
  const LogMap lm = log_map(g, a, b);
  EXPECT_FALSE(lm.ok);
  EXPECT_FALSE(lm.failure.empty());

  // Points too far apart for the visit budget: the same, with the budget as the reason.
  const PathOptions tight{.max_visited_faces = 2};
  const SurfacePoint c = test::locate(g, Vec3(1.9, 1.8, 0.0));
  const GlerpResult far = glerp(g, a, c, 0.5, tight);
  EXPECT_TRUE(far.path_failed);
  EXPECT_NE(far.failure.find("visit budget"), std::string::npos) << far.failure;
  EXPECT_FALSE(glerp(g, a, c, 0.5).path_failed);
}

}  // namespace
}  // namespace geotext
