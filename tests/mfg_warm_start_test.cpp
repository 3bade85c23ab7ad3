// The solver's warm start (SolveOptions::initial_velocity): it reaches the same fixed point as a
// cold start, in fewer iterations, and a field of the wrong size is not used.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mfswarm/mfg/solve.hpp"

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

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

double max_abs(const std::vector<double>& a) {
  double d = 0.0;
  for (double x : a) d = std::max(d, std::abs(x));
  return d;
}

TEST(MfgWarmStart, ReachesTheColdFixedPointInFewerIterations) {
  const PolicyTable near = solve_mfg(gust(7.0));
  const PolicyTable cold = solve_mfg(gust(10.0));
  ASSERT_EQ(near.report.status, SolveStatus::converged);
  ASSERT_EQ(cold.report.status, SolveStatus::converged);
  SolveOptions o;
  o.initial_velocity = &near.velocity;
  const PolicyTable warm = solve_mfg(gust(10.0), o);
  ASSERT_EQ(warm.report.status, SolveStatus::converged);
  EXPECT_LT(warm.report.iterations, cold.report.iterations);
  EXPECT_NE(warm.report.initial_guess.find("warm start"), std::string::npos);
  // Both stop at mfg.tolerance = 1e-6 relative: the fields agree to a small multiple of it.
  EXPECT_LT(max_abs_difference(warm.velocity, cold.velocity), 1e-4 * max_abs(cold.velocity));
  EXPECT_LT(max_abs_difference(warm.collision_fraction, cold.collision_fraction), 1e-6);
}

TEST(MfgWarmStart, FromItsOwnFixedPointConvergesAtOnce) {
  const PolicyTable cold = solve_mfg(gust(10.0));
  SolveOptions o;
  o.initial_velocity = &cold.velocity;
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
  o.initial_velocity = &cold.velocity;
  const PolicyTable warm = solve_mfg(s, o);
  ASSERT_EQ(warm.report.status, SolveStatus::converged);
  EXPECT_NE(warm.report.initial_guess.find("warm start"), std::string::npos);
  EXPECT_LE(warm.report.iterations, 3);
  EXPECT_LT(max_abs_difference(warm.velocity, cold.velocity), 1e-4 * max_abs(cold.velocity));
}

TEST(MfgWarmStart, AFieldOfTheWrongSizeIsNotUsed) {
  const PolicyTable cold = solve_mfg(gust(10.0));
  const std::vector<double> wrong(cold.velocity.size() / 2, 0.5);
  SolveOptions o;
  o.initial_velocity = &wrong;
  const PolicyTable t = solve_mfg(gust(10.0), o);
  EXPECT_EQ(t.report.iterations, cold.report.iterations);
  EXPECT_EQ(t.velocity, cold.velocity);  // bit for bit: the cold start
  EXPECT_NE(t.report.initial_guess.find("not used"), std::string::npos);
}

}  // namespace
}  // namespace mfswarm
