// What long horizons use to bound memory (docs/model.md section 10, "Long horizons"):
// - density checkpoints (mfg.checkpoint_every): the density kept at every k-th level and the
//   levels between recomputed by the FPK as the backward sweep reaches them. The recomputed levels
//   repeat the forward sweep's steps, so a checkpointed solve is the plain one; only its density
//   residual is summed over the checkpoints, which may end the iteration one step apart;
// - the control iterate in single precision (mfg.velocity_storage): the fixed point to the
//   solver's tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "../src/mfg/mfg_state.hpp"
#include "mfswarm/config/scenario.hpp"
#include "mfswarm/mfg/memory.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::max_abs;
using test::max_abs_difference;

// Every field of two tables of the same grid, within `rel` of each field's largest value (0: the
// same bits).
void expect_same_table(const PolicyTable& a, const PolicyTable& b, double rel) {
  ASSERT_EQ(a.velocity.size(), b.velocity.size());
  ASSERT_EQ(a.density.size(), b.density.size());
  const std::vector<double> PolicyTable::*fields[] = {
      &PolicyTable::velocity,          &PolicyTable::density, &PolicyTable::value,
      &PolicyTable::grad_psi,          &PolicyTable::flock_q, &PolicyTable::flock_s,
      &PolicyTable::collision_fraction};
  for (auto f : fields) {
    if (rel == 0.0)
      EXPECT_TRUE(a.*f == b.*f);
    else
      EXPECT_LE(max_abs_difference(a.*f, b.*f), rel * max_abs(a.*f));
  }
}

Scenario checkpoint_plane() {
  Scenario s = paper_defaults();
  s.geometry.dims = 2;
  s.mfg.dx = 6.0;  // 50 x 50 cells
  s.mfg.dt = 0.1;
  s.horizon = 6.0;  // 61 levels
  s.costs.congestion = Congestion::collision;
  return s;
}

}  // namespace

TEST(MfgCheckpoint, AutomaticStrideKeepsShortHorizonsWhole) {
  using detail::MfgState;
  EXPECT_EQ(MfgState::checkpoint_stride(801, 0), 1);  // the paper's 40 s at 0.05 s
  EXPECT_EQ(MfgState::checkpoint_stride(1024, 0), 1);
  EXPECT_EQ(MfgState::checkpoint_stride(1025, 0), 33);
  EXPECT_EQ(MfgState::checkpoint_stride(8001, 0), 90);  // 400 s
  EXPECT_EQ(MfgState::checkpoint_stride(61, 7), 7);
  EXPECT_EQ(MfgState::checkpoint_stride(61, 100), 60);  // one checkpoint and one block
  // 8001 levels at stride 90: 89 checkpoints (0, 90, .., 7920) and a block of 89 levels.
  EXPECT_DOUBLE_EQ(MfgState::density_levels(8001, 90), 89.0 + 89.0);
  EXPECT_DOUBLE_EQ(MfgState::density_levels(801, 1), 801.0);
}

// On the line every solve runs a fixed number of Anderson iterations: the checkpointed solve
// gives the same bits at strides that divide the levels and that do not.
TEST(MfgCheckpoint, LineSolveIsBitIdenticalAtAnyStride) {
  Scenario s = paper_defaults();
  s.costs.congestion = Congestion::gust;
  s.mfg.max_iterations = 5;
  const PolicyTable plain = solve_mfg(s);
  for (int every : {2, 7, 40, 800}) {
    s.mfg.checkpoint_every = every;
    const PolicyTable ck = solve_mfg(s);
    SCOPED_TRACE(every);
    EXPECT_EQ(ck.report.residual_velocity, plain.report.residual_velocity);
    expect_same_table(plain, ck, 0.0);
  }
}

// In the plane (Anderson on coarse levels, the plain step taken in place during the sweep) with
// every coupling term, and with the table thinned: the same bits for a fixed iteration count,
// and to the solver's tolerance when the iteration ends by its residuals.
TEST(MfgCheckpoint, PlaneSolveMatchesThePlainOne) {
  Scenario s = checkpoint_plane();
  s.mfg.max_iterations = 4;
  s.mfg.table_every = 3;
  SolveOptions two;
  two.threads = 2;
  const PolicyTable plain = solve_mfg(s, two);
  s.mfg.checkpoint_every = 8;
  const PolicyTable ck = solve_mfg(s, two);
  EXPECT_EQ(ck.report.residual_velocity, plain.report.residual_velocity);
  expect_same_table(plain, ck, 0.0);

  Scenario c = checkpoint_plane();
  const PolicyTable conv = solve_mfg(c);
  c.mfg.checkpoint_every = 5;
  const PolicyTable conv_ck = solve_mfg(c);
  ASSERT_EQ(conv.report.status, SolveStatus::converged);
  ASSERT_EQ(conv_ck.report.status, SolveStatus::converged);
  std::printf("plane to tolerance: %d iterations plain, %d checkpointed; max |dv| %.2e m/s\n",
              conv.report.iterations, conv_ck.report.iterations,
              max_abs_difference(conv.velocity, conv_ck.velocity));
  EXPECT_LE(std::abs(conv.report.iterations - conv_ck.report.iterations), 1);
  expect_same_table(conv, conv_ck, 10.0 * c.mfg.tolerance);
}

TEST(MfgSingleVelocity, AutomaticBeyond1024LevelsInThePlaneOnly) {
  using detail::MfgState;
  Scenario s = checkpoint_plane();
  EXPECT_FALSE(MfgState::single_velocity(s, 801, false));
  EXPECT_TRUE(MfgState::single_velocity(s, 1025, false));
  EXPECT_FALSE(MfgState::single_velocity(s, 1025, true));  // Anderson on the whole field
  s.mfg.velocity_storage = VelocityStorage::double_precision;
  EXPECT_FALSE(MfgState::single_velocity(s, 8001, false));
  s.mfg.velocity_storage = VelocityStorage::single_precision;
  EXPECT_TRUE(MfgState::single_velocity(s, 61, false));
}

// The iterate rounded to single precision at every step converges to the double fixed point
// within the solver's tolerance, with the same bits on 1 and 2 threads.
TEST(MfgSingleVelocity, ReachesTheDoubleFixedPointToTheTolerance) {
  Scenario s = checkpoint_plane();
  const PolicyTable twice = solve_mfg(s);
  s.mfg.velocity_storage = VelocityStorage::single_precision;
  s.mfg.checkpoint_every = 6;
  SolveOptions two;
  two.threads = 2;
  const PolicyTable once = solve_mfg(s), once2 = solve_mfg(s, two);
  ASSERT_EQ(twice.report.status, SolveStatus::converged);
  ASSERT_EQ(once.report.status, SolveStatus::converged);
  std::printf(
      "single precision: %d iterations (double %d); max |dv| %.2e of %.2e m/s, max |dm| "
      "%.2e of %.2e\n",
      once.report.iterations, twice.report.iterations,
      max_abs_difference(once.velocity, twice.velocity), max_abs(twice.velocity),
      max_abs_difference(once.density, twice.density), max_abs(twice.density));
  expect_same_table(twice, once, 10.0 * s.mfg.tolerance);
  EXPECT_GT(max_abs_difference(once.velocity, twice.velocity), 0.0);  // the storage is in effect
  expect_same_table(once, once2, 0.0);
  EXPECT_EQ(once.report.residual_velocity, once2.report.residual_velocity);
}

// The estimate holds the checkpoints and one block instead of every level of m, and v in single
// precision.
TEST(MfgCheckpoint, EstimateCountsCheckpointsAndOneBlock) {
  Scenario s = checkpoint_plane();
  s.horizon = 120.0;  // 1201 levels: automatic stride 35
  const double n = 50.0 * 50.0, nt = 1201.0;
  const MemoryEstimate e = estimate_solve_memory(s, 1);
  // v in single precision (4 bytes x 2 components), m at 35 checkpoints and a block of 34.
  EXPECT_DOUBLE_EQ(e.bytes("fields"), 8.0 * n * (nt + (1200 / 35 + 1) + 34));
  s.mfg.checkpoint_every = 1;
  s.mfg.velocity_storage = VelocityStorage::double_precision;
  EXPECT_DOUBLE_EQ(estimate_solve_memory(s, 1).bytes("fields"), 8.0 * n * 3.0 * nt);
}

}  // namespace mfswarm
