// The solver's warm start (SolveOptions::initial_policy) and its grid continuation
// (mfg.coarse_grids): they reach the same fixed point as a cold start, in fewer iterations, from a
// table of this grid or of a coarser one; a table of the other dims is not used.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mfswarm/mfg/solve.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

Scenario gust(double gamma) {
  Scenario s = paper_defaults();
  s.mfg.dx = 1.0;
  s.mfg.dt = 0.1;
  s.costs.congestion = Congestion::gust;
  s.mfg.gamma = gamma;
  return s;
}

using test::max_abs;
using test::max_abs_difference;

// gust(10) warm-started from `start`: converged, in fewer iterations than from v = 0, at the cold
// fixed point (both stop at mfg.tolerance = 1e-6 relative: the fields agree to a small multiple
// of it), and the report names the start (`says`).
void expect_the_cold_fixed_point_from(const PolicyTable& start, const std::string& says) {
  const PolicyTable cold = solve_mfg(gust(10.0));
  ASSERT_EQ(start.report.status, SolveStatus::converged);
  ASSERT_EQ(cold.report.status, SolveStatus::converged);
  SolveOptions o;
  o.initial_policy = &start;
  const PolicyTable warm = solve_mfg(gust(10.0), o);
  ASSERT_EQ(warm.report.status, SolveStatus::converged);
  EXPECT_LT(warm.report.iterations, cold.report.iterations);
  EXPECT_NE(warm.report.initial_guess.find(says), std::string::npos) << warm.report.initial_guess;
  EXPECT_LT(max_abs_difference(warm.velocity, cold.velocity), 1e-4 * max_abs(cold.velocity));
  EXPECT_LT(max_abs_difference(warm.collision_fraction, cold.collision_fraction), 1e-6);
}

TEST(MfgWarmStart, ReachesTheColdFixedPointInFewerIterations) {
  expect_the_cold_fixed_point_from(solve_mfg(gust(7.0)), "warm start");
}

TEST(MfgWarmStart, FromItsOwnFixedPointConvergesAtOnce) {
  const PolicyTable cold = solve_mfg(gust(10.0));
  SolveOptions o;
  o.initial_policy = &cold;
  const PolicyTable warm = solve_mfg(gust(10.0), o);
  ASSERT_EQ(warm.report.status, SolveStatus::converged);
  EXPECT_LE(warm.report.iterations, 3);  // the first iteration has no previous m to compare
}

// The plane: the table's layout (components innermost) is mapped onto the state's
// (component-major); a wrong mapping would not converge at once from the fixed point itself.
TEST(MfgWarmStart, InThePlaneFromItsOwnFixedPointConvergesAtOnce) {
  Scenario s = gust(10.0);
  s.geometry.dims = 2;
  s.mfg.dx = 6.0;  // 50 x 50 cells
  s.horizon = 6.0;
  const PolicyTable cold = solve_mfg(s);
  ASSERT_EQ(cold.report.status, SolveStatus::converged);
  ASSERT_GT(cold.report.iterations, 3);
  SolveOptions o;
  o.initial_policy = &cold;
  const PolicyTable warm = solve_mfg(s, o);
  ASSERT_EQ(warm.report.status, SolveStatus::converged);
  EXPECT_NE(warm.report.initial_guess.find("warm start"), std::string::npos);
  EXPECT_LE(warm.report.iterations, 3);
  EXPECT_LT(max_abs_difference(warm.velocity, cold.velocity), 1e-4 * max_abs(cold.velocity));
}

TEST(MfgWarmStart, ATableOfTheOtherDimsIsNotUsed) {
  const PolicyTable cold = solve_mfg(gust(10.0));
  PolicyTable plane = cold;
  plane.dims = 2;
  SolveOptions o;
  o.initial_policy = &plane;
  const PolicyTable t = solve_mfg(gust(10.0), o);
  EXPECT_EQ(t.report.iterations, cold.report.iterations);
  EXPECT_EQ(t.velocity, cold.velocity);  // bit for bit: the cold start
  EXPECT_NE(t.report.initial_guess.find("not used"), std::string::npos);
}

// A table of another resolution in space and time (a coarse grid keeping every 4th level) is
// sampled onto the grid: the same fixed point, in fewer iterations than from v = 0.
TEST(MfgWarmStart, FromACoarserTableReachesTheColdFixedPoint) {
  Scenario coarse = gust(10.0);
  coarse.mfg.dx = 2.0;
  coarse.mfg.table_every = 4;
  expect_the_cold_fixed_point_from(solve_mfg(coarse), "cells of 2 m");
}

// mfg.coarse_grids = 2: the grids of 4 m and 2 m are solved first, each starting the next; the
// fine fixed point is the cold one, and the report says how it started and what that cost.
TEST(MfgWarmStart, GridContinuationReachesTheColdFixedPoint) {
  Scenario s = gust(10.0);
  s.mfg.coarse_grids = 2;
  std::vector<double> grids;
  SolveOptions o;
  o.on_grid = [&](double dx) { grids.push_back(dx); };
  const PolicyTable nested = solve_mfg(s, o);
  const PolicyTable cold = solve_mfg(gust(10.0));
  ASSERT_EQ(nested.report.status, SolveStatus::converged);
  EXPECT_EQ(grids, (std::vector<double>{4.0, 2.0, 1.0}));
  EXPECT_LT(nested.report.iterations, cold.report.iterations);
  EXPECT_NE(nested.report.initial_guess.find("grid continuation: the solve at dx = 2 m"),
            std::string::npos)
      << nested.report.initial_guess;
  EXPECT_NE(nested.report.initial_guess.find("dx = 4 m"), std::string::npos);
  EXPECT_GT(nested.report.profile.seconds("coarse grids"), 0.0);
  EXPECT_LT(max_abs_difference(nested.velocity, cold.velocity), 1e-4 * max_abs(cold.velocity));
  EXPECT_LT(max_abs_difference(nested.collision_fraction, cold.collision_fraction), 1e-6);
}

}  // namespace
}  // namespace mfswarm
