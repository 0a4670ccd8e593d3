#include "core/geodesic/mesh_geometry.h"

#include <tbb/task_arena.h>

#include <cmath>

#include "tests/core/geodesic/geodesic_test_util.h"

namespace geotext {
namespace {

using test::kPi;

TEST(MeshGeometry, FramesLayoutsAnglesAndAdjacency) {
  const MeshGeometry g = make_mesh_geometry(make_icosphere({.radius = 1, .subdivisions = 2}));
  double defect = 0.0;
  for (int v = 0; v < g.num_vertices; ++v) defect += 2 * kPi - g.angle_sum[v];
  EXPECT_NEAR(defect, 4 * kPi, 1e-9);  // Gauss-Bonnet, genus 0
  for (int f = 0; f < g.num_faces; ++f) {
    const auto& fr = g.frames[f];
    EXPECT_NEAR(glm::dot(glm::cross(fr.e1, fr.e2), fr.n), 1.0, 1e-12);
    EXPECT_EQ(g.layout[f][0], Vec2(0.0));
    EXPECT_EQ(g.layout[f][1].y, 0.0);
    EXPECT_GT(g.layout[f][2].y, 0.0);  // CCW
    EXPECT_NEAR(g.corner_angle[f][0] + g.corner_angle[f][1] + g.corner_angle[f][2], kPi, 1e-12);
    for (int i = 0; i < 3; ++i) {
      const int h = g.neighbor[f][i];
      ASSERT_GE(h, 0);
      const int k = g.neighbor_slot[f][i];
      EXPECT_EQ(g.neighbor[h][k], f);
      EXPECT_EQ(g.corners[h][k], g.corners[f][(i + 1) % 3]);
      EXPECT_NEAR(glm::length(to_world(g, f, g.layout[f][i]) + g.positions[g.corners[f][0]] -
                              g.positions[g.corners[f][i]]), 0.0, 1e-12);
    }
  }
  const MeshGeometry p = make_mesh_geometry(make_plane({.res_x = 3, .res_y = 3}));
  int boundary = 0;
  for (int v = 0; v < p.num_vertices; ++v) boundary += p.vertex_on_boundary[v];
  EXPECT_EQ(boundary, 12);
}

// The faces are measured in parallel and their sums taken in face order: one thread and all
// of them give the same cache, bit for bit (a closed and a bordered mesh, many blocks each).
TEST(MeshGeometry, SameBitsOnOneThreadAndOnAll) {
  for (const Mesh& m : {make_icosphere({.radius = 1, .subdivisions = 5}),
                        make_plane({.size_x = 3, .size_y = 2, .res_x = 120, .res_y = 90})}) {
    ASSERT_GT(m.n_faces(), 20000u);
    MeshGeometry one;
    tbb::task_arena(1).execute([&] { one = make_mesh_geometry(m); });
    const MeshGeometry all = make_mesh_geometry(m);
    EXPECT_EQ(one.angle_sum, all.angle_sum);
    EXPECT_EQ(one.vertex_normals, all.vertex_normals);
    EXPECT_EQ(one.vertex_face, all.vertex_face);
    EXPECT_EQ(one.vertex_on_boundary, all.vertex_on_boundary);
    EXPECT_EQ(one.corner_angle, all.corner_angle);
    EXPECT_EQ(one.neighbor, all.neighbor);
    EXPECT_EQ(one.neighbor_slot, all.neighbor_slot);
    EXPECT_EQ(one.mean_edge_length, all.mean_edge_length);
    EXPECT_EQ(one.max_edge_length, all.max_edge_length);
    for (int f = 0; f < all.num_faces; ++f) ASSERT_EQ(one.frames[f].n, all.frames[f].n) << "face " << f;
  }
}

TEST(MeshGeometry, ClassifySnapsWithLengthToleranceAndEdgePointsAreCanonical) {
  const MeshGeometry g = make_mesh_geometry(make_plane({.res_x = 4, .res_y = 4, .jitter = 0.3}));
  const SurfacePoint v = classify(g, {.face = 3, .bary = {1 - 2e-12, 1e-12, 1e-12}});
  EXPECT_EQ(v.kind, SurfacePointKind::Vertex);
  const SurfacePoint notv = classify(g, {.face = 3, .bary = {1 - 2e-6, 1e-6, 1e-6}});
  EXPECT_EQ(notv.kind, SurfacePointKind::Face);
  for (int f = 0; f < g.num_faces; ++f)
    for (int slot = 0; slot < 3; ++slot) {
      const int h = g.neighbor[f][slot];
      if (h < 0) continue;
      const SurfacePoint e = edge_point(g, f, slot, 0.3141);
      const SurfacePoint o = point_in_face(g, h, e);
      EXPECT_EQ(position(g, e), position(g, o));  // bit-identical from both faces
      EXPECT_EQ(point_in_face(g, f, o).bary, e.bary);
      // The neighbour's own crossing at the mirrored parameter is the same point.
      const SurfacePoint m = edge_point(g, h, g.neighbor_slot[f][slot], 1.0 - 0.3141);
      EXPECT_NEAR(glm::length(position(g, m) - position(g, e)), 0.0, 1e-15);
      EXPECT_EQ(common_face(g, e, o).has_value(), true);
      // A barely-off-edge point snaps onto the edge.
      SurfacePoint near = e;
      near.bary[(slot + 2) % 3] = 1e-13;
      EXPECT_EQ(classify(g, near).kind, SurfacePointKind::Edge);
    }
}

TEST(MeshGeometry, VertexFansAreOrderedAndScratchResetsCheaply) {
  const MeshGeometry g = make_mesh_geometry(make_plane({.res_x = 3, .res_y = 3}));
  for (int v = 0; v < g.num_vertices; ++v) {
    std::vector<int> fan;
    vertex_faces(g, v, fan);
    double sum = 0.0;
    for (size_t i = 0; i < fan.size(); ++i) {
      const int c = corner_of(g, fan[i], v);
      ASSERT_GE(c, 0);
      sum += g.corner_angle[fan[i]][c];
      if (i + 1 < fan.size()) {
        EXPECT_EQ(g.neighbor[fan[i]][(c + 2) % 3], fan[i + 1]);
      }
    }
    EXPECT_NEAR(sum, g.angle_sum[v], 1e-12);
  }
  FaceScratch& s = thread_face_scratch();
  s.reset();
  s.touch(2);
  EXPECT_TRUE(s.seen(2));
  s.reset();
  EXPECT_FALSE(s.seen(2));
}

// The scratch keeps what was written across its own growth, makes new entries fresh, and
// forgets everything at reset.
TEST(FaceScratch, EntriesSurviveGrowthAndResetForgetsThem) {
  FaceScratch s;
  for (int f = 0; f < 50000; f += 3) {
    FaceScratch::Entry& e = s.touch(f);
    EXPECT_TRUE(std::isinf(e.cost));
    EXPECT_EQ(e.parent, -1);
    e.cost = f;
    e.parent = f + 1;
    e.closed = f % 2;
  }
  for (int f = 0; f < 50000; ++f) {
    const FaceScratch::Entry* e = s.find(f);
    if (f % 3 != 0) {
      ASSERT_EQ(e, nullptr) << f;
      continue;
    }
    ASSERT_NE(e, nullptr) << f;
    EXPECT_EQ(e->cost, f);
    EXPECT_EQ(e->parent, f + 1);
    EXPECT_EQ(e->closed, f % 2);
  }
  s.reset();
  for (int f = 0; f < 50000; f += 3) ASSERT_FALSE(s.seen(f)) << f;
  EXPECT_TRUE(std::isinf(s.touch(3).cost));
}

}  // namespace
}  // namespace geotext
