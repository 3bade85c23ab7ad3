// One UAV's best response against a solved table (mfg/best_response.hpp): at share 1 it is the
// table (the fixed point is its own best response); below 1 it beats the table, by a gap that
// falls as N^-2; it is a local minimum of the deviator's cost (a brute-force check: perturbed
// controls cost more); its HJB value equals its cost; threads do not change it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mfswarm/mfg/best_response.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "nash_case.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::collision_line;
using test::max_abs;
using test::max_abs_difference;

const PolicyTable& collision_table() {
  static const PolicyTable t = solve_mfg(collision_line());
  return t;
}

}  // namespace

TEST(BestResponse, AtShareOneIsTheTable) {
  const PolicyTable& t = collision_table();
  ASSERT_EQ(t.report.status, SolveStatus::converged);
  const BestResponse br = best_response(collision_line(), t, 1.0);
  // The table is the fixed point to mfg.tolerance (1e-6 relative): its own best response to a
  // few times that.
  EXPECT_LT(max_abs_difference(br.table.velocity, t.velocity), 1e-5 * max_abs(t.velocity));
  // The gap is second order in that difference.
  EXPECT_LT(std::abs(br.gap()), 1e-9 * br.cost_table);
  EXPECT_GT(br.cost_table, 0.0);
}

TEST(BestResponse, BeatsTheTableByAGapThatFallsAsNToTheMinusTwo) {
  const Scenario s = collision_line();
  const PolicyTable& t = collision_table();
  std::vector<double> gap;
  for (int n : {4, 8, 16, 32}) {
    const BestResponse br = best_response(s, t, (n - 1.0) / n);
    EXPECT_GT(br.gap(), 0.0) << "N = " << n;
    gap.push_back(br.gap());
  }
  // A policy optimal at weight 1 loses to second order in the weight's change 1/N.
  for (size_t i = 1; i < gap.size(); ++i) {
    const double slope = std::log(gap[i] / gap[i - 1]) / std::log(2.0);
    EXPECT_NEAR(slope, -2.0, 0.25) << "between N = " << (4 << (i - 1)) << " and " << (4 << i);
  }
}

TEST(BestResponse, IsALocalMinimumOfTheDeviatorsCost) {
  const Scenario s = collision_line();
  const PolicyTable& t = collision_table();
  const double share = 0.5;  // N = 2: the largest gap
  const BestResponse br = best_response(s, t, share);
  ASSERT_GT(br.gap(), 0.0);
  // Brute force: J at v_BR + a delta for smooth deltas of either sign, in time and space, each
  // scaled to the step that separates the table from v_BR.
  const double scale = max_abs_difference(br.table.velocity, t.velocity);
  const int nx = t.space[0].size, nt = t.time.size;
  for (int shape = 0; shape < 3; ++shape)
    for (double sign : {-1.0, 1.0}) {
      PolicyTable p = br.table;
      for (int k = 0; k < nt; ++k)
        for (int i = 0; i < nx; ++i) {
          const double x = (i + 0.5) / nx, tau = static_cast<double>(k) / (nt - 1);
          const double d = shape == 0   ? 1.0
                           : shape == 1 ? std::sin(2.0 * M_PI * x)
                                        : std::exp(-50.0 * (x - 0.7) * (x - 0.7)) * (1.0 - tau);
          p.velocity[static_cast<size_t>(k) * nx + i] += sign * 0.5 * scale * d;
        }
      const double j = deviator_cost(s, t, p, share);
      EXPECT_GT(j, br.cost_best) << "shape " << shape << ", sign " << sign;
    }
  // And the table, a deviation of that size too, costs more than the best response.
  EXPECT_NEAR(deviator_cost(s, t, t, share), br.cost_table, 1e-12 * br.cost_table);
}

TEST(BestResponse, HjbValueEqualsItsCost) {
  const BestResponse br = best_response(collision_line(), collision_table(), 0.75);
  // Two quadratures of the same J: the HJB's value at t = 0 and the running cost summed over the
  // best response's own FPK density; they differ by the schemes' O(dx, dt) consistency error.
  EXPECT_NEAR(br.value_best, br.cost_best, 2e-3 * br.cost_best);
}

TEST(BestResponse, ThreadsDoNotChangeIt) {
  const BestResponse a = best_response(collision_line(), collision_table(), 0.75, 1);
  const BestResponse b = best_response(collision_line(), collision_table(), 0.75, 2);
  EXPECT_EQ(a.table.velocity, b.table.velocity);
  EXPECT_EQ(a.cost_best, b.cost_best);
  EXPECT_EQ(a.cost_table, b.cost_table);
}

TEST(BestResponse, InThePlaneItBeatsTheTable) {
  Scenario s = collision_line();
  s.geometry.dims = 2;
  s.geometry.y_max = 100.0;
  s.users.center_y = s.initial.mean_y = 50.0;
  s.horizon = 4.0;
  s.mfg.dx = 4.0;
  s.mfg.dt = 0.2;
  const PolicyTable t = solve_mfg(s);
  ASSERT_EQ(t.report.status, SolveStatus::converged);
  const BestResponse one = best_response(s, t, 1.0, 2);
  EXPECT_LT(max_abs_difference(one.table.velocity, t.velocity), 1e-5 * max_abs(t.velocity));
  const BestResponse br = best_response(s, t, 0.5, 2);
  EXPECT_GT(br.gap(), 0.0);
  EXPECT_EQ(br.table.velocity.size(), t.velocity.size());
  EXPECT_NEAR(br.value_best, br.cost_best, 1e-2 * br.cost_best);
}

}  // namespace mfswarm
