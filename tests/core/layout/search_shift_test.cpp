// search_shift (core/layout/search_shift.h) on clearances with known roots, and
// convex_overlap_depth (core/layout/glyph_overlap.h), the clearance the collision search
// interpolates, on squares whose overlap is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/layout/glyph_overlap.h"
#include "core/layout/search_shift.h"

namespace geotext {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A probe of a clearance function that is bad below `root`, counting its calls and keeping
// the places it was asked about.
struct Counted {
  using Clearance = double (*)(double d, double root);
  explicit Counted(double r, Clearance c = nullptr) : root(r), clearance(c) {}
  double root;
  Clearance clearance;  // nullptr: yes or no only
  std::vector<double> asked;
  ShiftProbe operator()(double d) {
    asked.push_back(d);
    if (!clearance) return ShiftProbe::only(d < root);
    return {d < root, clearance(d, root)};
  }
};

double linear(double d, double root) { return d - root; }
// Steep near the root, shallow away from it (the kink of a box test whose separating axis
// changes), bad below the root.
double kinked(double d, double root) {
  const double near = 13.0 * (d - root);
  return d < root ? std::max(near, -0.02 + 1.6 * (d - root)) : std::min(near, 0.02 + 1.6 * (d - root));
}
// Clearances that mislead the interpolation: every bad place says it is a hair from the
// boundary, every good one that it is far away.
double misleading(double d, double root) { return d < root ? -1e-12 : 1e6; }

TEST(SearchShift, WithoutClearancesItBisects) {
  const double step = 0.1, tol = 1e-4, root = 0.137;
  Counted probe{root};
  const auto d = search_shift(std::ref(probe), step, 10.0, tol);
  ASSERT_TRUE(d.has_value());
  EXPECT_GE(*d, root);
  EXPECT_LE(*d, root + tol);
  // Doubling: 0.1 (bad), 0.2 (good); then halving [0.1, 0.2] to 1e-4: 10 midpoints.
  ASSERT_EQ(probe.asked.size(), 12u);
  EXPECT_DOUBLE_EQ(probe.asked[0], 0.1);
  EXPECT_DOUBLE_EQ(probe.asked[1], 0.2);
  EXPECT_DOUBLE_EQ(probe.asked[2], 0.15);
  EXPECT_DOUBLE_EQ(probe.asked[3], 0.125);
}

TEST(SearchShift, ALinearClearanceTakesThreeStepsAfterTheBracket) {
  const double step = 0.1, tol = 1e-4;
  for (double root : {0.0371, 0.1333, 0.19, 0.7}) {
    Counted probe{root, linear};
    const auto d = search_shift(std::ref(probe), step, 10.0, tol, linear(0.0, root));
    ASSERT_TRUE(d.has_value());
    EXPECT_FALSE(probe(*d).bad) << "root " << root;
    EXPECT_GE(*d, root);
    EXPECT_LE(*d, root + tol) << "root " << root;
    int doubling = 1;
    for (double h = step; h < root; h *= 2) ++doubling;
    // Regula falsi lands on the root; the truncation steps a little past it on either side.
    EXPECT_LE(static_cast<int>(probe.asked.size()) - 1, doubling + 3) << "root " << root;  // less the check above
  }
}

TEST(SearchShift, AKinkedClearanceTakesFewerStepsThanBisection) {
  const double step = 0.1, tol = 1e-4;
  for (double root : {0.0371, 0.1333, 0.19}) {
    Counted probe{root, kinked};
    Counted halving{root};
    const auto d = search_shift(std::ref(probe), step, 10.0, tol, kinked(0.0, root));
    const auto h = search_shift(std::ref(halving), step, 10.0, tol);
    ASSERT_TRUE(d.has_value() && h.has_value());
    EXPECT_GE(*d, root);
    EXPECT_LE(*d, root + tol) << "root " << root;
    EXPECT_LE(probe.asked.size() + 4, halving.asked.size()) << "root " << root;
  }
}

TEST(SearchShift, MisleadingClearancesCostAtMostOneStepMoreThanBisection) {
  const double step = 0.1, tol = 1e-4;
  for (double root : {0.0371, 0.1333, 0.19, 0.7}) {
    Counted probe{root, misleading};
    Counted halving{root};
    const auto d = search_shift(std::ref(probe), step, 10.0, tol, misleading(0.0, root));
    search_shift(std::ref(halving), step, 10.0, tol);
    ASSERT_TRUE(d.has_value());
    EXPECT_GE(*d, root);
    EXPECT_LE(*d, root + tol) << "root " << root;
    EXPECT_LE(probe.asked.size(), halving.asked.size() + 1) << "root " << root;
  }
}

TEST(SearchShift, NothingWhenTheLimitIsBad) {
  Counted probe{5.0, linear};
  EXPECT_FALSE(search_shift(std::ref(probe), 0.1, 1.0, 1e-4, -5.0).has_value());
  EXPECT_DOUBLE_EQ(probe.asked.back(), 1.0);
  Counted none{0.5};
  EXPECT_FALSE(search_shift(std::ref(none), 0.1, 0.0, 1e-4).has_value());
  EXPECT_TRUE(none.asked.empty());
}

std::vector<Vec2> square(Vec2 lo, double side) {
  return {lo, lo + Vec2(side, 0), lo + Vec2(side, side), lo + Vec2(0, side)};
}

TEST(ConvexOverlapDepth, SquaresSlidingApart) {
  const auto a = square({0, 0}, 1);
  for (double t : {0.0, 0.25, 0.5, 0.99, 1.0, 1.5, 3.0}) {
    const auto b = square({t, 0.2}, 1);
    // Along x the projections overlap by 1 - t (negative: a gap); along y by 0.8.
    EXPECT_NEAR(convex_overlap_depth(a, b), std::min(1.0 - t, 0.8), 1e-15) << "t " << t;
  }
}

TEST(ConvexOverlapDepth, ADiamondAtASquaresCorner) {
  // The diamond |x - c| + |y - c| <= 0.5 off the unit square's corner (1, 1): along x and y
  // the projections overlap by 1.5 - c, along the diagonal (1, 1) by (2.5 - 2c) / sqrt 2,
  // along (1, -1) by 1 / sqrt 2. From c = 1.25 on the diagonal separates them although
  // the x and y projections still overlap.
  const auto a = square({0, 0}, 1);
  for (double c : {1.0, 1.2, 1.25, 1.4, 1.6}) {
    const std::vector<Vec2> b{{c, c - 0.5}, {c + 0.5, c}, {c, c + 0.5}, {c - 0.5, c}};
    const double expected = std::min({1.5 - c, (2.5 - 2 * c) / std::sqrt(2.0), 1 / std::sqrt(2.0)});
    EXPECT_NEAR(convex_overlap_depth(a, b), expected, 1e-12) << "c " << c;
  }
}

TEST(ConvexOverlapDepth, TooFewPointsAreApart) {
  EXPECT_EQ(convex_overlap_depth({{0, 0}, {1, 0}}, square({0, 0}, 1)), -kInf);
}

}  // namespace
}  // namespace geotext
