// The plane end to end through the library: configs/paper_plane.yaml (and its `gust` coupling)
// over 20 s, solved by the mean-field solver and flown by N = 100 UAVs x 50 replications with the
// solved table; the simulated collision fraction stays within its CI of (N - 1)/N times the
// mean-field prediction. Then the same with the table as a policy file stores it (float32, every
// k-th time level): the collision fraction equals that of the full-resolution table within its CI.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mfswarm/config/load.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "mfswarm/policy/sampler.hpp"
#include "mfswarm/policy/storage.hpp"
#include "mfswarm/sim/simulate.hpp"
#include "sim_stored.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

// The paper plane over 20 s on cells of `dx` [m]. The MF collision functional needs cells below
// d_s = 2.5 m: on 3 m cells it is 5% low at t = 0, on the default 2 m cells 2%.
Scenario plane(const char* file, const char* dx, std::vector<std::string> extra = {}) {
  extra.insert(extra.end(),
               {"sim.replications=50", "sim.collision_engine=grid", dx, "time.horizon=20"});
  return load_scenario_file((test::source_dir() / "configs" / file).string(), extra);
}

// Pointwise 95% CIs against (N - 1)/N c_MF: at most 15% of the samples outside (5% expected for
// independent samples; neighbouring samples are correlated), none beyond 4 CIs.
void expect_within_ci_of_mf(const Scenario& s, const RunResult& run, const char* what) {
  const Series& c = *run.find_series("collision_fraction");
  ASSERT_EQ(run.collision_fraction_mf.size(), c.mean.size());
  const double finite_n = (s.geometry.num_uavs - 1.0) / s.geometry.num_uavs;
  int outside = 0;
  const int nt = static_cast<int>(c.mean.size());
  for (int k = 0; k < nt; ++k) {
    const double gap = std::abs(c.mean[k] - finite_n * run.collision_fraction_mf[k]);
    outside += gap > c.ci95[k];
    EXPECT_LE(gap, 4.0 * c.ci95[k] + 1e-12) << what << " t = " << run.time.at(k);
  }
  EXPECT_LE(outside, static_cast<int>(0.15 * nt)) << what << ": " << outside << " of " << nt;
  const Summary& avg = *run.find_summary("time_avg_collision_fraction");
  double mf = 0.0;
  for (double v : run.collision_fraction_mf) mf += finite_n * v / nt;
  std::printf("%s: time-averaged c simulated %.5f +- %.5f, MF x (N-1)/N %.5f; %d of %d outside\n",
              what, avg.mean, avg.ci95, mf, outside, nt);
}

TEST(IntegrationPlaneSlow, AgentsFlyingTheSolvedTableMatchTheMeanField) {
  for (const char* file : {"paper_plane.yaml", "paper_plane_gust.yaml"}) {
    const Scenario s = plane(file, "mfg.dx=2");
    const PolicyTable t = solve_mfg(s);
    ASSERT_EQ(t.report.status, SolveStatus::converged) << file;
    SimOptions o;
    o.threads = 2;
    expect_within_ci_of_mf(s, simulate(s, &t, o), file);
  }
}

TEST(IntegrationPlaneSlow, StoredTableFliesLikeTheFullResolutionOne) {
  // paper_plane_gust.yaml, stored as the paper plane at dx = 1 m is: float32 on every 16th level
  // (0.8 s), the coarsest time step the storage rule picks for it.
  const Scenario s = plane("paper_plane_gust.yaml", "mfg.dx=3");
  const PolicyTable full = solve_mfg(s);
  ASSERT_EQ(full.report.status, SolveStatus::converged);
  const PolicyStorage storage{true, 16};
  const PolicyTable stored = as_stored(full, storage);

  // Interpolation error of the stored velocity where the density is (m > 1e-3 max m).
  const PolicySampler a(full), b(stored);
  double max_err = 0.0, max_v = 0.0, sum2 = 0.0;
  long n = 0;
  const int nc = full.cells(), ny = full.space[1].size;
  double m_max = 0.0;
  for (double m : full.density) m_max = std::max(m_max, m);
  for (int k = 0; k < full.time.size; ++k)
    for (int c = 0; c < nc; ++c) {
      if (full.density[static_cast<std::size_t>(k) * nc + c] < 1e-3 * m_max) continue;
      const double z[2] = {full.space[0].at(c / ny), full.space[1].at(c % ny)};
      double va[2], vb[2];
      a.velocity(full.time.at(k), z, va);
      b.velocity(full.time.at(k), z, vb);
      const double e = std::hypot(va[0] - vb[0], va[1] - vb[1]);
      max_err = std::max(max_err, e);
      max_v = std::max(max_v, std::hypot(va[0], va[1]));
      sum2 += e * e;
      ++n;
    }
  std::printf(
      "stored (float32, stride %d) vs full velocity where m > 1e-3 max: max error %.3g m/s, "
      "rms %.3g m/s, max |v| %.3g m/s over %ld (t, z)\n",
      storage.time_stride, max_err, std::sqrt(sum2 / n), max_v, n);

  test::fly_full_and_stored(s, full, stored);
}

// configs/two_hotspots_plane.yaml over 20 s: two hotspots 200 m apart at 40 m, the swarm starting
// between them. The solve conserves mass at every stored level (to 1e-10: round-off over 10^4
// cells and 400 steps) and keeps m >= 0; the agents (N = 100, 50 replications) stay within their
// CI of (N - 1)/N times the mean-field collision fraction.
TEST(IntegrationPlaneSlow, TwoHotspotsConserveMassAndAgentsMatchTheMeanField) {
  const Scenario s = plane("two_hotspots_plane.yaml", "mfg.dx=2");
  ASSERT_EQ(s.users.hotspots.size(), 2u);
  const PolicyTable t = solve_mfg(s);
  ASSERT_EQ(t.report.status, SolveStatus::converged);
  const std::size_t cells = static_cast<std::size_t>(t.cells());
  const double volume = t.space[0].step * t.space[1].step;
  for (int k = 0; k < t.time.size; ++k) {
    double mass = 0.0, low = 0.0;
    for (std::size_t i = 0; i < cells; ++i) {
      mass += t.density[k * cells + i] * volume;
      low = std::min(low, t.density[k * cells + i]);
    }
    EXPECT_NEAR(mass, 1.0, 1e-10) << "t = " << t.time.at(k);
    EXPECT_GE(low, 0.0) << "t = " << t.time.at(k);
  }
  SimOptions o;
  o.threads = 2;
  expect_within_ci_of_mf(s, simulate(s, &t, o), "two_hotspots_plane.yaml");
}

}  // namespace
}  // namespace mfswarm
