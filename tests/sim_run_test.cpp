// The Monte Carlo driver: determinism across thread counts, engines that agree bit for bit, the
// collision fraction of freely diffusing UAVs against its analytic mean-field value, and the
// layout of RunResult (series, NaN where not counted, snapshots, summaries, MF prediction).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "mfswarm/core/units.hpp"
#include "mfswarm/sim/simulate.hpp"
#include "sim_fixtures.hpp"

namespace mfswarm {
namespace {

// A table whose velocity pulls every UAV towards x = 150 m, with an MF collision fraction
// 0.1 + 0.05 t stored on a coarse time axis (0 .. 2 s).
PolicyTable pulling_table() {
  PolicyTable t = test::make_table(
      1, UniformAxis::nodes(0, 2, 5), UniformAxis::cells(0, 300, 60), {},
      {[](int, double, double x, double) { return 0.01 * (150.0 - x); }, {}, {}, {}, {}});
  for (int k = 0; k < t.time.size; ++k) t.collision_fraction[k] = 0.1 + 0.05 * t.time.at(k);
  return t;
}

Scenario busy_scenario() {
  Scenario s = test::small_line(80, 2.0, 5);
  s.sim.control = ControlMode::table;
  s.wind.model = WindModel::ou;
  s.wind.theta = 1.5;
  s.wind.sigma_u = 0.6;
  s.wind.common_share = 0.3;
  s.sim.snapshot_every = 10;
  return s;
}

TEST(SimRun, BitIdenticalForAnyThreadCountAndSeedMatters) {
  for (ChannelConsistency mode : {ChannelConsistency::independent, ChannelConsistency::spatial}) {
    Scenario s = busy_scenario();
    s.channel.consistency = mode;
    const PolicyTable t = pulling_table();
    SimOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const RunResult a = simulate(s, &t, one), b = simulate(s, &t, two);
    ASSERT_NE(a.find_summary("horizon_energy_per_bit"), nullptr);  // hashed with the others
    EXPECT_EQ(test::hash_run(a), test::hash_run(b));
    Scenario other = s;
    other.sim.seed = s.sim.seed + 1;
    EXPECT_NE(test::hash_run(simulate(other, &t, two)), test::hash_run(a));
  }
}

TEST(SimRun, FlightFieldsFlyTheWholeTablesRunAndLocalControlRefusesThem) {
  const Scenario s = busy_scenario();
  const PolicyTable whole = pulling_table();
  PolicyTable flight = whole;  // what load_policy_file(path, PolicyFields::flight) leaves
  flight.fields = PolicyFields::flight;
  for (auto* f :
       {&flight.grad_psi, &flight.flock_q, &flight.flock_s, &flight.density, &flight.value})
    *f = std::vector<double>{};
  EXPECT_EQ(test::hash_run(simulate(s, &flight)), test::hash_run(simulate(s, &whole)));
  Scenario local = s;
  local.sim.control = ControlMode::local;
  EXPECT_THROW(simulate(local, &flight), std::invalid_argument);
}

TEST(SimRun, EnginesAgreeBitForBit) {
  Scenario s = busy_scenario();
  s.initial.std = 3.0;  // crowded: many pairs
  const PolicyTable t = pulling_table();
  const RunResult ref = [&] {
    Scenario b = s;
    b.sim.collision_engine = CollisionEngine::brute;
    return simulate(b, &t);
  }();
  const Series* want = ref.find_series("collision_fraction");
  ASSERT_NE(want, nullptr);
  EXPECT_GT(want->mean[0], 0.1);
  for (CollisionEngine e : {CollisionEngine::fcl, CollisionEngine::sort, CollisionEngine::grid,
                            CollisionEngine::automatic}) {
    s.sim.collision_engine = e;
    const RunResult r = simulate(s, &t);
    for (const char* name : {"collision_fraction", "uavs_in_collision", "min_distance"})
      EXPECT_EQ(r.find_series(name)->per_replication, ref.find_series(name)->per_replication)
          << name << " engine " << static_cast<int>(e);
  }
}

TEST(SimRun, FreeDiffusionMatchesTheAnalyticCollisionFraction) {
  // Brownian UAVs without control stay i.i.d. N(mu + A t, s^2), s^2 = s0^2 + eta^2 t, so
  // E c(t) = (N - 1)/N erf(d_s / (2 s)) (docs/model.md section 9). Bound: 2 CI half-widths (~4
  // sigma).
  Scenario s = test::small_line(100, 10.0, 40);
  s.geometry.x_max = 3000.0;
  s.initial.mean_x = 1500.0;
  s.initial.std = 10.0;
  s.wind.eta = 2.0;
  const RunResult r = simulate(s, nullptr);
  const Series& c = *r.find_series("collision_fraction");
  const Series& v = *r.find_series("var_x");
  const double n = 100.0;
  for (int k = 0; k < r.time.size; k += 40) {
    const double t = r.time.at(k), s2 = 100.0 + 4.0 * t;
    const double want = (n - 1) / n * std::erf(2.5 / (2.0 * std::sqrt(s2)));
    EXPECT_NEAR(c.mean[k], want, 2.0 * c.ci95[k]) << "t = " << t;
    EXPECT_NEAR(v.mean[k], (n - 1) / n * s2, 2.0 * v.ci95[k]) << "t = " << t;
    EXPECT_GT(c.ci95[k], 0.0);
  }
  // The wind drift of the swarm centre.
  const Series& m = *r.find_series("mean_x");
  EXPECT_NEAR(m.mean.back(), 1500.0 - 30.0, 2.0 * m.ci95.back());
}

TEST(SimRun, LayoutSummariesAndEnergy) {
  Scenario s = test::small_line(60, 3.0, 4);
  s.sim.collision_every = 3;
  s.sim.snapshot_every = 20;
  const RunResult r = simulate(s, nullptr);
  const int nt = 61;
  ASSERT_EQ(r.time.size, nt);
  EXPECT_DOUBLE_EQ(r.time.back(), 3.0);
  EXPECT_EQ(r.replications, 4);
  for (const char* name :
       {"collision_fraction", "uavs_in_collision", "min_distance", "energy_per_bit_mean",
        "energy_per_bit_swarm", "energy_per_bit_median", "mean_rate", "mean_speed"}) {
    const Series* sr = r.find_series(name);
    ASSERT_NE(sr, nullptr) << name;
    EXPECT_FALSE(sr->units.empty());
    EXPECT_FALSE(sr->description.empty());
    ASSERT_EQ(sr->per_replication.size(), std::size_t{4} * nt);
  }
  const Series& c = *r.find_series("collision_fraction");
  for (int k = 0; k < nt; ++k) EXPECT_EQ(std::isnan(c.mean[k]), k % 3 != 0) << k;
  // Without control e_i = P_u, so the swarm's energy per bit is P_u / mean rate exactly.
  const Series& e = *r.find_series("energy_per_bit_swarm");
  const Series& rate = *r.find_series("mean_rate");
  const Series& med = *r.find_series("energy_per_bit_median");
  for (std::size_t i = 0; i < e.per_replication.size(); ++i) {
    const double pu = dbm_to_watt(s.channel.tx_power_dbm);
    EXPECT_NEAR(e.per_replication[i], pu / rate.per_replication[i], 1e-12 * e.per_replication[i]);
    EXPECT_GT(med.per_replication[i], 0.0);
    EXPECT_TRUE(std::isfinite(med.per_replication[i]));
  }
  EXPECT_EQ(r.find_series("mean_speed")->mean[5], 0.0);
  // Snapshots at steps 0, 20, 40, 60; each replication's first holds its initial positions.
  ASSERT_EQ(r.snapshot_times.size(), 4u);
  EXPECT_DOUBLE_EQ(r.snapshot_times[3], 3.0);
  ASSERT_EQ(r.snapshots.size(), std::size_t{4} * 4 * 60);
  double mean0 = 0.0;
  for (int i = 0; i < 60; ++i) mean0 += r.snapshots[i] / 60.0;
  EXPECT_NEAR(mean0, r.find_series("mean_x")->per_replication[0], 1e-4);
  // time_collision_free: the first counted time after which every counted sample is 0.
  const Summary* free = r.find_summary("time_collision_free");
  ASSERT_NE(free, nullptr);
  for (int q = 0; q < 4; ++q) {
    double since = NAN;
    for (int k = 0; k < nt; k += 3) {
      const double x = c.per_replication[q * nt + k];
      since = x > 0 ? NAN : (std::isnan(since) ? r.time.at(k) : since);
    }
    const double got = free->per_replication[q];
    EXPECT_TRUE((std::isnan(got) && std::isnan(since)) || got == since);
  }
  EXPECT_NE(r.find_summary("time_avg_collision_fraction"), nullptr);
  EXPECT_GT(r.find_summary("time_avg_energy_per_bit")->mean, 0.0);
  for (const char* phase : {"control", "wind_sde", "channel", "collisions", "stats"})
    EXPECT_GT(r.profile.seconds(phase), 0.0) << phase;
  EXPECT_TRUE(r.collision_fraction_mf.empty());  // no policy
}

TEST(SimRun, MfPredictionAndStop) {
  const Scenario s = busy_scenario();
  const PolicyTable t = pulling_table();
  const RunResult r = simulate(s, &t);
  ASSERT_EQ(r.collision_fraction_mf.size(), static_cast<std::size_t>(r.time.size));
  for (int k = 0; k < r.time.size; ++k)
    EXPECT_NEAR(r.collision_fraction_mf[k], 0.1 + 0.05 * r.time.at(k), 1e-12);
  std::atomic<bool> stop{true};
  SimOptions o;
  o.stop = &stop;
  int calls = 0;
  o.progress = [&](const SimProgress& pr) {
    ++calls;
    EXPECT_LE(pr.replications_done, pr.replications_total);
    EXPECT_LE(pr.steps_done, pr.steps_total);
  };
  // Stopped before it starts: no replication starts (none reports), no statistics are made.
  const RunResult q = simulate(s, &t, o);
  EXPECT_EQ(calls, 0);
  for (const Counter& c : q.counters) {
    if (c.name != "completed_steps") continue;
    for (auto k : c.per_replication) EXPECT_EQ(k, 0);
  }
  EXPECT_TRUE(q.summaries.empty());
  // Stopped when the first replication ends: it is complete, and no other one starts.
  stop = false;
  o.threads = 1;
  o.progress = [&](const SimProgress& pr) {
    if (pr.replications_done >= 1) stop = true;
  };
  const RunResult h = simulate(s, &t, o);
  for (const Counter& c : h.counters) {
    if (c.name != "completed_steps") continue;
    EXPECT_EQ(c.per_replication[0], h.time.size);
    for (std::size_t r = 1; r < c.per_replication.size(); ++r) EXPECT_EQ(c.per_replication[r], 0);
  }
}

}  // namespace
}  // namespace mfswarm
