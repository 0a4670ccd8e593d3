#include "core/project/base_check.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/mesh/make_shapes.h"
#include "core/patch/check_patch.h"
#include "tests/support/crossing_boxes.h"

namespace geotext {
namespace {

using test::box_with_a_cube_through_its_side;

TEST(BaseCheck, FindsTheCrossingOfTwoBoxesAndNothingInOne) {
  int box_faces = 0;
  const Mesh crossing = box_with_a_cube_through_its_side(&box_faces);
  BaseCheckTask task(crossing);
  const BaseCheck& check = task.result();
  EXPECT_TRUE(task.ready());
  ASSERT_FALSE(check.intersecting.empty());
  // Exactly what the whole-mesh check finds, and every pair is one face of each box.
  EXPECT_EQ(check.intersecting, find_self_intersections(crossing));
  for (const auto& [a, b] : check.intersecting) {
    EXPECT_LT(a, box_faces);
    EXPECT_GE(b, box_faces);
  }
  // The cube's top and bottom (z = +-0.3) lie inside the box's side: only its four sides
  // cross it, each along a segment of the line x = 2.
  EXPECT_GE(check.intersecting.size(), 4u);

  BaseCheckTask alone(make_box({.size = {4, 4, 1}, .subdivisions = 8}));
  EXPECT_TRUE(alone.result().intersecting.empty());
}

// A task that reads its mesh on its own thread when started gives what a task that copied
// the mesh gives: the same pairs and topology figures.
TEST(BaseCheck, ReadingTheMeshWhenStartedGivesTheSameCheck) {
  const Mesh crossing = box_with_a_cube_through_its_side();
  BaseCheckTask copied(crossing);
  BaseCheckTask deferred(crossing, BaseCheckTask::ReadWhenStarted{});
  EXPECT_FALSE(deferred.ready());
  deferred.start();
  const BaseCheck& a = copied.result();
  const BaseCheck& b = deferred.result();
  ASSERT_FALSE(b.intersecting.empty());
  EXPECT_EQ(b.intersecting, a.intersecting);
  EXPECT_EQ(b.topology.boundary_edges, a.topology.boundary_edges);
  EXPECT_EQ(b.topology.components, a.topology.components);
  EXPECT_EQ(b.topology.manifold, a.topology.manifold);
  EXPECT_EQ(b.topology.closed, a.topology.closed);
}

TEST(BaseCheck, ADegenerateFaceIsItsOwnPair) {
  // A closed tetrahedron whose fourth corner sits on the edge between the first two: face 1
  // has collinear corners (and the others lie flat on each other).
  const Mesh flat = mesh_from_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0, 0}},
                                        {{{0, 2, 1}}, {{0, 1, 3}}, {{1, 2, 3}}, {{2, 0, 3}}});
  BaseCheckTask task(flat);
  const auto& pairs = task.result().intersecting;
  EXPECT_NE(std::find(pairs.begin(), pairs.end(), std::pair<int, int>(1, 1)), pairs.end());
  for (int f : {0, 2, 3})
    EXPECT_EQ(std::find(pairs.begin(), pairs.end(), std::pair<int, int>(f, f)), pairs.end()) << f;
}

TEST(BaseCheck, TheOutputKeepsOnlyPairsOfFacesItDoesNotReplace) {
  int box_faces = 0;
  const Mesh crossing = box_with_a_cube_through_its_side(&box_faces);
  BaseCheckTask task(crossing);
  const BaseCheck& check = task.result();
  EXPECT_EQ(kept_base_intersections(check, {}), check.intersecting);
  // Replacing the first face of each pair removes them all; replacing faces no pair holds
  // removes none.
  std::vector<int> firsts;
  for (const auto& p : check.intersecting) firsts.push_back(p.first);
  EXPECT_TRUE(kept_base_intersections(check, firsts).empty());
  std::vector<int> unrelated;
  for (int f = 0; f < 10; ++f) unrelated.push_back(f);  // the box's bottom, far from x = 2
  for (const auto& p : check.intersecting) ASSERT_GE(p.first, 10);
  EXPECT_EQ(kept_base_intersections(check, unrelated), check.intersecting);
  // The faces replaced may come in any order.
  std::reverse(firsts.begin(), firsts.end());
  EXPECT_TRUE(kept_base_intersections(check, firsts).empty());
  const int gone = check.intersecting.back().second;
  const std::vector<int> one_pair_gone{unrelated[3], gone, unrelated[0]};
  auto kept = check.intersecting;
  kept.erase(std::remove_if(kept.begin(), kept.end(),
                            [&](const auto& p) { return p.first == gone || p.second == gone; }),
             kept.end());
  EXPECT_EQ(kept_base_intersections(check, one_pair_gone), kept);
  EXPECT_LT(kept.size(), check.intersecting.size());
  // A base without pairs keeps none, whatever is replaced.
  EXPECT_TRUE(kept_base_intersections(BaseCheck{}, firsts).empty());
}

TEST(BaseCheck, TheMessageNamesTheFileTheCountAndTheFirstPair) {
  const Mesh crossing = box_with_a_cube_through_its_side();
  BaseCheckTask task(crossing);
  const auto& pairs = task.result().intersecting;
  const std::string m = describe_base_intersections(crossing, "/some/where/part.ply", pairs);
  EXPECT_NE(m.find("the input mesh (part.ply) is not a valid solid: " +
                   std::to_string(pairs.size()) + " pairs of its own faces intersect"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("faces " + std::to_string(pairs[0].first) + " and " +
                   std::to_string(pairs[0].second) + " intersect near 2"),
            std::string::npos)
      << m;  // the first pair's first face is on the box's x = 2 side
  EXPECT_EQ(describe_base_intersections(crossing, "", {{3, 3}}).rfind("the input mesh is not", 0), 0u);
  EXPECT_NE(describe_base_intersections(crossing, "", {{3, 3}}).find("1 pair of its own faces"),
            std::string::npos);
}

TEST(BaseCheck, GoingAwayWhileTheCheckRunsCancelsIt) {
  // Started and dropped at once, many times over: the destructor stops the search and waits
  // for its thread (a sanitizer build catches a thread left reading freed memory).
  const Mesh big = make_icosphere({.subdivisions = 6});
  for (int i = 0; i < 5; ++i) {
    BaseCheckTask task(big);
    task.start();
  }
  BaseCheckTask kept(big);
  kept.start();
  EXPECT_TRUE(kept.result().intersecting.empty());
  EXPECT_GT(kept.result().ms, 0.0);
}

}  // namespace
}  // namespace geotext
