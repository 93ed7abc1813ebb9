// Barth-Jespersen and Venkatakrishnan limiters: range, the unlimited cases, exact values,
// monotonicity, symmetry and the effect of the smoothing eps^2 = (K h)^3.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/flow/limiter.hpp"
#include "flow_test_util.hpp"

namespace mtsflow::flow {
namespace {

using test::Random;

TEST(FlowLimiter, AllLimitersStayInZeroOne) {
  Random rng(21);
  for (int k = 0; k < 10000; ++k) {
    // Include inconsistent bounds (delta_max < 0 or delta_min > 0) and tiny increments.
    const double dmax = rng.uniform(-0.1, 2.0), dmin = rng.uniform(-2.0, 0.1);
    const double df = rng.uniform(-3.0, 3.0) * std::pow(10.0, rng.uniform(-6.0, 0.0));
    const double eps2 = k % 2 == 0 ? 0.0 : std::pow(10.0, rng.uniform(-8.0, 0.0));
    for (double phi :
         {limiter_none(dmax, dmin, df, eps2), limiter_barth_jespersen(dmax, dmin, df, eps2),
          limiter_venkatakrishnan(dmax, dmin, df, eps2)}) {
      EXPECT_GE(phi, 0.0);
      EXPECT_LE(phi, 1.0);
    }
  }
}

TEST(FlowLimiter, BarthJespersenLeavesInBoundReconstructionsAloneAndClipsOthersToTheBound) {
  Random rng(22);
  for (int k = 0; k < 1000; ++k) {
    const double dmax = rng.uniform(0.0, 2.0), dmin = -rng.uniform(0.0, 2.0);
    const double inside = rng.uniform(dmin, dmax);
    EXPECT_EQ(limiter_barth_jespersen(dmax, dmin, inside), 1.0);
    // Outside the bounds the limited increment phi * delta_face lands on the bound.
    const double above = dmax * rng.uniform(1.01, 10.0) + 1e-3;
    EXPECT_NEAR(limiter_barth_jespersen(dmax, dmin, above) * above, dmax, 1e-15 * above);
    const double below = dmin * rng.uniform(1.01, 10.0) - 1e-3;
    EXPECT_NEAR(limiter_barth_jespersen(dmax, dmin, below) * below, dmin, 1e-15 * -below);
  }
  // A local extremum (no room on one side) limits to first order.
  EXPECT_EQ(limiter_barth_jespersen(0.0, -1.0, 0.5), 0.0);
  EXPECT_EQ(limiter_barth_jespersen(1.0, -1.0, 0.0), 1.0);
}

TEST(FlowLimiter, VenkatakrishnanKnownValuesWithoutSmoothing) {
  // phi(y) = (y^2 + 2y) / (y^2 + y + 2) for y = delta_max / delta_face, clipped to 1.
  EXPECT_DOUBLE_EQ(limiter_venkatakrishnan(1.0, -1.0, 1.0, 0.0), 0.75);
  EXPECT_DOUBLE_EQ(limiter_venkatakrishnan(0.5, -1.0, 1.0, 0.0), 1.25 / 2.75);
  EXPECT_DOUBLE_EQ(limiter_venkatakrishnan(0.0, -1.0, 1.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(limiter_venkatakrishnan(2.0, -1.0, 1.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(limiter_venkatakrishnan(4.83, -1.0, 1.0, 0.0), 1.0);  // the bump is clipped
  EXPECT_DOUBLE_EQ(limiter_venkatakrishnan(1.0, -0.5, -1.0, 0.0), 1.25 / 2.75);
  EXPECT_DOUBLE_EQ(limiter_venkatakrishnan(1.0, -1.0, 0.0, 0.0), 1.0);
}

TEST(FlowLimiter, VenkatakrishnanIsCloseToOneForIncrementsSmallAgainstEpsilon) {
  Random rng(23);
  const double eps2 = venkat_epsilon2(5.0, 0.01);
  EXPECT_DOUBLE_EQ(eps2, std::pow(0.05, 3));
  const double eps = std::sqrt(eps2);
  for (int k = 0; k < 1000; ++k) {
    const double size = 1e-3 * eps;
    const double dmax = rng.uniform(0.0, size), dmin = -rng.uniform(0.0, size);
    const double df = rng.uniform(-size, size);
    EXPECT_GT(limiter_venkatakrishnan(dmax, dmin, df, eps2), 1.0 - 1e-5);
    EXPECT_GT(limiter_venkatakrishnan(0.0, 0.0, df, eps2), 1.0 - 1e-5);  // even at an extremum
  }
  // The same data without smoothing limits hard at the extremum.
  EXPECT_EQ(limiter_venkatakrishnan(0.0, 0.0, 1e-3 * eps, 0.0), 0.0);
}

TEST(FlowLimiter, MonotoneInTheBoundTheIncrementAndEpsilon) {
  Random rng(24);
  for (int k = 0; k < 2000; ++k) {
    const double df = rng.uniform(0.01, 2.0);
    const double d1 = rng.uniform(0.0, 5.0), d2 = d1 + rng.uniform(0.0, 1.0);
    const double eps2 = k % 2 == 0 ? 0.0 : rng.uniform(0.0, 1.0);
    // More room to the bound: no more limiting.
    EXPECT_LE(limiter_barth_jespersen(d1, -1.0, df), limiter_barth_jespersen(d2, -1.0, df));
    EXPECT_LE(limiter_venkatakrishnan(d1, -1.0, df, eps2),
              limiter_venkatakrishnan(d2, -1.0, df, eps2) + 1e-15);
    // A larger increment towards the same bound: no less limiting.
    const double df2 = df + rng.uniform(0.0, 1.0);
    EXPECT_GE(limiter_barth_jespersen(d1, -1.0, df), limiter_barth_jespersen(d1, -1.0, df2));
    EXPECT_GE(limiter_venkatakrishnan(d1, -1.0, df, eps2) + 1e-15,
              limiter_venkatakrishnan(d1, -1.0, df2, eps2));
    // Smoothing only relaxes, and without it Venkatakrishnan limits at least as much as BJ.
    EXPECT_GE(limiter_venkatakrishnan(d1, -1.0, df, eps2) + 1e-15,
              limiter_venkatakrishnan(d1, -1.0, df, 0.0));
    EXPECT_LE(limiter_venkatakrishnan(d1, -1.0, df, 0.0),
              limiter_barth_jespersen(d1, -1.0, df) + 1e-15);
    // Mirror symmetry: q -> -q swaps the bounds.
    const double dmin = -rng.uniform(0.0, 5.0);
    EXPECT_DOUBLE_EQ(limiter_venkatakrishnan(d1, dmin, -df, eps2),
                     limiter_venkatakrishnan(-dmin, -d1, df, eps2));
    EXPECT_DOUBLE_EQ(limiter_barth_jespersen(d1, dmin, -df),
                     limiter_barth_jespersen(-dmin, -d1, df));
  }
}

}  // namespace
}  // namespace mtsflow::flow
