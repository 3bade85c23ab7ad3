// The ε-Nash estimator (study/nash.hpp): with common random numbers a deviator that flies the
// table gains exactly nothing; the Monte Carlo gain of the best response agrees with the mean
// field's gap within its CI; rows do not depend on threads or on how replications are split into
// blocks (MPI); the power-law fit recovers a known slope.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mfswarm/core/rng.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "mfswarm/sim/swarm_state.hpp"
#include "mfswarm/study/deviator_cost.hpp"
#include "mfswarm/study/nash.hpp"
#include "nash_case.hpp"

namespace mfswarm {
namespace {

using test::collision_line;

const PolicyTable& nash_table() {
  static const PolicyTable t = solve_mfg(collision_line());
  return t;
}

study::NashResult run(const study::NashOptions& o) {
  study::NashResult r;
  EXPECT_TRUE(study::nash_gap(collision_line(), nash_table(), o, r));
  return r;
}

}  // namespace

TEST(Nash, DeviatorFlyingTheTableGainsExactlyNothing) {
  study::NashOptions o;
  o.sizes = {3, 12};
  o.replications = 6;
  o.deviation = &nash_table();
  const study::NashResult r = run(o);
  ASSERT_EQ(r.sizes.size(), 2u);
  for (const study::NashSize& z : r.sizes) {
    EXPECT_EQ(z.deviators, std::min(z.num_uavs, study::kDefaultDeviators));
    for (size_t i = 2; i < z.rows.size(); i += study::kNashRowWidth) EXPECT_EQ(z.rows[i], 0.0);
    EXPECT_EQ(z.cost_conform.mean, z.cost_deviate.mean);
    EXPECT_NEAR(z.gain_mf, 0.0, 1e-12 * z.cost_table_mf);
  }
}

TEST(Nash, InThePlaneTheTableGainsNothingAndTheBestResponseIsFlown) {
  Scenario s = collision_line();
  s.geometry.dims = 2;
  s.geometry.y_max = 100.0;
  s.users.center_y = s.initial.mean_y = 50.0;
  s.horizon = 2.0;
  s.mfg.dx = 5.0;
  s.mfg.dt = 0.2;
  s.sim.dt = 0.2;
  const PolicyTable t = solve_mfg(s);
  ASSERT_EQ(t.report.status, SolveStatus::converged);
  study::NashOptions o;
  o.sizes = {3};
  o.replications = 4;
  o.threads = 2;
  study::NashResult same, best;
  o.deviation = &t;
  ASSERT_TRUE(study::nash_gap(s, t, o, same));
  for (size_t i = 2; i < same.sizes[0].rows.size(); i += study::kNashRowWidth)
    EXPECT_EQ(same.sizes[0].rows[i], 0.0);
  o.deviation = nullptr;
  ASSERT_TRUE(study::nash_gap(s, t, o, best));
  EXPECT_GT(best.sizes[0].gap_mf, 0.0);
  EXPECT_GT(best.sizes[0].max_deviation, 0.0);
  EXPECT_TRUE(std::isfinite(best.sizes[0].gain.mean));
  EXPECT_NE(best.sizes[0].gain.mean, 0.0);  // the deviators flew the best response
}

TEST(Nash, MonteCarloGainAgreesWithTheMeanFieldGap) {
  // N = 2 and 4, 4000 paired UAV-runs each: the gain is resolved from zero, and the simulated
  // cost of the table agrees with the mean field's within its CI plus the agents' O(dt) error.
  study::NashOptions o;
  o.sizes = {2, 4};
  o.uav_runs = 8000;
  o.threads = 2;
  const study::NashResult r = run(o);
  for (const study::NashSize& z : r.sizes) {
    SCOPED_TRACE("N = " + std::to_string(z.num_uavs));
    EXPECT_EQ(z.replications, 8000 / z.num_uavs);
    EXPECT_GT(z.gain_mf, 0.0);
    EXPECT_GT(z.gain.mean, z.gain.ci95);  // resolved
    EXPECT_NEAR(z.gain.mean, z.gain_mf, 2.0 * z.gain.ci95 + 0.1 * z.gain_mf);
    EXPECT_NEAR(z.cost_conform.mean, z.cost_table_mf,
                2.0 * z.cost_conform.ci95 + 0.02 * z.cost_table_mf);
  }
  EXPECT_LT(r.sizes[1].gap_mf, r.sizes[0].gap_mf);
}

TEST(Nash, RowsDoNotDependOnThreadsOrBlocks) {
  study::NashOptions o;
  o.sizes = {5};
  o.replications = 6;
  o.threads = 1;
  const study::NashResult one = run(o);
  o.threads = 2;
  const study::NashResult two = run(o);
  EXPECT_EQ(one.sizes[0].rows, two.sizes[0].rows);
  // Two blocks, as two MPI ranks fly them, merge into the whole.
  std::vector<double> merged(one.sizes[0].rows.size(), NAN);
  for (int part = 0; part < 2; ++part) {
    o.block = [part](int total, int& first, int& count) {
      first = part * total / 2;
      count = (part + 1) * total / 2 - first;
    };
    study::NashResult b;
    ASSERT_TRUE(study::nash_gap(collision_line(), nash_table(), o, b));
    const std::vector<double>& rows = b.sizes[0].rows;
    for (size_t i = 0; i < rows.size(); ++i)
      if (!std::isnan(rows[i])) merged[i] = rows[i];
  }
  EXPECT_EQ(merged, one.sizes[0].rows);
}

TEST(Nash, StopsWhenAsked) {
  std::atomic<bool> stop{true};
  study::NashOptions o;
  o.sizes = {4};
  o.replications = 4;
  o.stop = &stop;
  study::NashResult r;
  EXPECT_FALSE(study::nash_gap(collision_line(), nash_table(), o, r));
}

TEST(Nash, FastPairSumsEqualTheReference) {
  // A random swarm of 37 (not a multiple of the 4 lanes), both copies against the others of UAV
  // 0, 5 and 36, on the line and in the plane, the paper's kernel and beta = 0.3, with and
  // without the collision coupling.
  for (int dims : {1, 2})
    for (double beta : {0.5, 0.3})
      for (Congestion c : {Congestion::gust, Congestion::collision}) {
        Scenario s = collision_line();
        s.geometry.dims = dims;
        s.mfg.beta = beta;
        s.costs.congestion = c;
        const int n = 37;
        SwarmState sw;
        sw.resize(n, dims);
        const Rng rng(3, 0);
        for (int j = 0; j < n; ++j) {
          const auto a = rng.normal2(j, 0, Purpose::test), b = rng.normal2(j, 1, Purpose::test);
          sw.x[j] = 50.0 + 4.0 * a[0];
          sw.y[j] = dims == 2 ? 50.0 + 4.0 * a[1] : 0.0;
          sw.vx[j] = b[0];
          sw.vy[j] = dims == 2 ? b[1] : 0.0;
        }
        const study::DeviatorCost cost(s, nash_table(), n);
        for (int self : {0, 5, 36}) {
          const study::DeviatorPoint p[2] = {
              {49.0, 51.0, 0.3, -0.2, 2e6},
              {sw.x[self], sw.y[self], sw.vx[self], sw.vy[self], 3e6}};
          double out[2];
          cost.both(p, sw, self, out);
          for (int k = 0; k < 2; ++k) {
            const double ref = cost.at(p[k], sw, self);
            EXPECT_NEAR(out[k], ref, 1e-13 * std::abs(ref))
                << "dims " << dims << ", beta " << beta << ", self " << self;
          }
        }
      }
}

TEST(PowerFit, RecoversAKnownSlope) {
  const std::vector<double> n = {10, 100, 1000, 10000};
  std::vector<double> y, ci;
  for (double x : n) {
    y.push_back(3.0 * std::pow(x, -2.0));
    ci.push_back(0.1 * 3.0 * std::pow(x, -2.0));
  }
  const study::PowerFit exact = study::fit_power_law(n, y, {});
  EXPECT_EQ(exact.points, 4);
  EXPECT_NEAR(exact.slope, -2.0, 1e-12);
  EXPECT_NEAR(exact.amplitude, 3.0, 1e-9);
  EXPECT_NEAR(exact.slope_ci95, 0.0, 1e-9);
  const study::PowerFit weighted = study::fit_power_law(n, y, ci);
  EXPECT_NEAR(weighted.slope, -2.0, 1e-12);
  // sd(log y) = 0.1 / 1.96 at each of 4 points, log10 spacing: the slope's CI in closed form.
  double mx = 0.0, sxx = 0.0;
  for (double x : n) mx += std::log(x) / 4.0;
  for (double x : n) sxx += (std::log(x) - mx) * (std::log(x) - mx);
  EXPECT_NEAR(weighted.slope_ci95, 0.1 / std::sqrt(sxx), 1e-12);
}

TEST(PowerFit, LeavesOutPointsNotResolvedFromZero) {
  const std::vector<double> n = {10, 100, 1000, 10000};
  const std::vector<double> y = {1e-2, 1e-4, -1e-7, 1e-7};
  const std::vector<double> ci = {1e-3, 1e-5, 1e-6, 1e-6};
  const study::PowerFit f = study::fit_power_law(n, y, ci);
  EXPECT_EQ(f.points, 2);
  EXPECT_NEAR(f.slope, -2.0, 1e-12);
  EXPECT_EQ(study::fit_power_law({10}, {1.0}, {}).points, 1);
}

}  // namespace mfswarm
