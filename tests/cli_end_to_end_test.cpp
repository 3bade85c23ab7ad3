// End to end through the library: configs/quick.yaml with the `gust` coupling, solved by the
// mean-field solver and flown by the simulator with the fresh policy. The literal model does not
// spread the swarm (docs/model.md section 12), so the coupling is what makes this test meaningful.
#include <gtest/gtest.h>

#include <cmath>

#include "mfswarm/config/load.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "mfswarm/sim/simulate.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

// configs/paper_gust.yaml's gusts (theta = 10/s, sigma_u / theta = eta = 0.1) over 20 s.
Scenario quick_gust() {
  return load_scenario_file((test::source_dir() / "configs/quick.yaml").string(),
                            {"costs.congestion=gust", "wind.model=ou", "wind.theta=10",
                             "wind.sigma_u=1", "time.horizon=20", "sim.replications=40"});
}

TEST(IntegrationEndToEnd, GustPolicySpreadsTheSwarmAsTheMeanFieldPredicts) {
  const Scenario s = quick_gust();
  const PolicyTable policy = solve_mfg(s);
  ASSERT_EQ(policy.report.status, SolveStatus::converged);

  SimOptions options;
  options.threads = 2;
  const RunResult run = simulate(s, &policy, options);
  const Series* c = run.find_series("collision_fraction");
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(run.collision_fraction_mf.size(), c->mean.size());
  const size_t nt = c->mean.size();

  // Starts high (the initial Gaussian's erf(d_s / (2 sigma_0)) ~ 0.25) and falls.
  EXPECT_GT(c->mean[0], 0.2);
  EXPECT_LT(c->mean[nt - 1], 0.85 * c->mean[0]);
  EXPECT_LT(run.collision_fraction_mf[nt - 1], 0.85 * run.collision_fraction_mf[0]);

  // The simulated curve stays within its CI of the MF prediction. The paper's definition
  // (1/N^2) sum_i sum_{j != i} has expectation (N - 1)/N times the mean-field functional for
  // i.i.d. positions. Pointwise 95% CIs: allow 15% of the samples outside, none beyond 4 CIs.
  const double finite_n = (s.geometry.num_uavs - 1.0) / s.geometry.num_uavs;
  int outside = 0;
  for (size_t k = 0; k < nt; ++k) {
    const double gap = std::abs(c->mean[k] - finite_n * run.collision_fraction_mf[k]);
    if (gap > c->ci95[k]) ++outside;
    EXPECT_LE(gap, 4.0 * c->ci95[k] + 1e-12) << "t = " << run.time.at(static_cast<int>(k));
  }
  EXPECT_LE(outside, static_cast<int>(0.15 * nt)) << outside << " of " << nt << " outside";

  // Energy per bit positive and finite throughout, in each of its three forms.
  for (const char* name :
       {"energy_per_bit_swarm", "energy_per_bit_mean", "energy_per_bit_median"}) {
    const Series* e = run.find_series(name);
    ASSERT_NE(e, nullptr) << name;
    for (double v : e->mean) {
      EXPECT_TRUE(std::isfinite(v)) << name;
      EXPECT_GT(v, 0.0) << name;
    }
  }
}

}  // namespace
}  // namespace mfswarm
