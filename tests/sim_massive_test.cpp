// Large swarms: one replication on two threads (slabs of UAVs) gives the data of one thread bit
// for bit, and the fast exact engines equal brute force on the paper's own dense flock at a size
// where each UAV has thousands of neighbours closer than d_s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include "mfswarm/sim/simulate.hpp"
#include "mfswarm/sim/step.hpp"
#include "sim_fixtures.hpp"

namespace mfswarm {
namespace {

// The paper's flock with n UAVs (std sqrt(30) m), one replication, shortened to `horizon`.
Scenario flock(int n, double horizon, int dims) {
  Scenario s = test::small_line(n, horizon, 1);
  s.geometry.dims = dims;
  s.channel.bandwidth_mode = BandwidthMode::per_uav;
  return s;
}

TEST(SimMassive, OneReplicationIsBitIdenticalOnOneAndTwoThreads) {
  // An odd N over four slabs, `local` control with the drawn rate (every phase feeds the next),
  // OU gusts with a common share; and the plane; both also with the spatial channel, whose data
  // must differ from the independent one's.
  const PolicyTable t =
      test::make_table(1, UniformAxis::nodes(0, 1, 3), UniformAxis::cells(0, 300, 60), {},
                       {[](int, double, double x, double) { return 0.01 * (150.0 - x); },
                        [](int, double, double, double) { return 0.05; },
                        [](int, double, double, double) { return 0.1; },
                        [](double, double, double) { return 0.5; },
                        {}});
  Scenario line = flock(3 * kSlabUavs + 1, 1.0, 1);
  line.sim.control = ControlMode::local;
  line.sim.local_rate = LocalRate::instantaneous;
  line.wind.model = WindModel::ou;
  line.wind.common_share = 0.3;
  Scenario plane = flock(2 * kSlabUavs + 3, 0.5, 2);
  plane.initial.std = 40.0;  // spread out: the dense plane costs N^2 a step
  Scenario line_spatial = line, plane_spatial = plane;
  line_spatial.channel.consistency = plane_spatial.channel.consistency =
      ChannelConsistency::spatial;
  std::vector<std::uint64_t> hashes;
  for (const Scenario* s : {&line, &plane, &line_spatial, &plane_spatial}) {
    SimOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const PolicyTable* policy = s->sim.control == ControlMode::none ? nullptr : &t;
    const RunResult a = simulate(*s, policy, one), b = simulate(*s, policy, two);
    EXPECT_EQ(test::hash_run(a), test::hash_run(b)) << "dims " << s->geometry.dims;
    hashes.push_back(test::hash_run(a));
    EXPECT_EQ(a.collision_engine, s->geometry.dims == 1 ? "sort" : "grid");
    EXPECT_GT(a.find_series("collision_fraction")->mean[0], 0.0);
  }
  EXPECT_NE(hashes[0], hashes[2]);
  EXPECT_NE(hashes[1], hashes[3]);
}

TEST(SimMassive, EnergyPerBitMedianEqualsAFullSort) {
  // The median selected on the slab pool against the middle of a fully sorted copy, bit for bit:
  // odd and even N over one and several slabs, on one and two threads; a heavy tail (Rayleigh-like
  // rates near 0), many ties, all UAVs equal, and rates that make some e / R infinite.
  SlabPool two(2);
  std::mt19937_64 gen(5);
  std::exponential_distribution<double> expo(1.0);
  for (int n : {1, 2, 3, 10, kSlabUavs, 3 * kSlabUavs + 1, 3 * kSlabUavs + 2}) {
    for (int layout = 0; layout < 4; ++layout) {
      Scenario s = flock(n, 1.0, 1);
      s.sim.control = ControlMode::none;
      const StepParams p = StepParams::make(s, nullptr, ChannelParams::from(s));
      SwarmState st;
      st.resize(n, 1);
      for (int i = 0; i < n; ++i) {
        const double r = 1e6 * expo(gen);
        st.rate[i] = layout == 0   ? r
                     : layout == 1 ? 1e6 * static_cast<double>(1 + i % 7)
                     : layout == 2 ? 3e6
                                   : (i % 5 == 0 ? 0.0 : r);
      }
      for (SlabPool* pool : {static_cast<SlabPool*>(nullptr), &two}) {
        StepScratch sc;
        sc.pool = pool;
        sc.allocate(p);
        const StepSample smp = stats_phase(p, st, sc, false);
        std::vector<double> v = sc.epb;
        std::sort(v.begin(), v.end());
        const double want = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
        EXPECT_EQ(smp.epb_median, want) << "n " << n << " layout " << layout;
      }
    }
  }
}

TEST(SimMassiveSlow, PaperFlockEqualsBruteForceOnSampledSteps) {
  // 2e4 UAVs at the paper's spread: ~3000 neighbours each. Sort (line) and grid (plane) on two
  // threads against brute force every 10 steps; at t = 0 the collision fraction is near its
  // mean-field value (N - 1)/N erf(d_s / (2 s)) on the line and 1 - exp(-d_s^2 / (4 s^2)) in the
  // plane (tolerance 0.01: its standard deviation is ~0.003 at this N).
  // MFSWARM_MASSIVE_N=100000 runs it at the paper's flock of 1e5 (the line only: ~1 min).
  const char* env = std::getenv("MFSWARM_MASSIVE_N");
  const int n = env ? std::atoi(env) : 20000;
  for (int dims : {1, 2}) {
    if (env && dims == 2) continue;
    const Scenario s = flock(n, 1.0, dims);
    const StepParams p = StepParams::make(s, nullptr, ChannelParams::from(s));
    SlabPool pool(2);
    SwarmState st;
    UserLinks users;
    StepScratch sc;
    sc.pool = &pool;
    const Rng rng(7, 0);
    st.resize(p.n, p.dims);
    init_swarm(s, rng, st);
    init_users(s, rng, st, users);
    sc.allocate(p);
    EXPECT_STREQ(sc.counter->name(), dims == 1 ? "sort" : "grid");
    std::vector<std::uint8_t> flags(n);
    for (int k = 0; k <= p.steps; ++k) {
      const StepSample smp = step(p, rng, users, st, sc);
      if (k % 10 != 0) continue;
      // step() moved the swarm after counting: count the current layout again, then compare.
      const CollisionCount got = collision_phase(p, st, sc);
      const CollisionCount want =
          count_pairs_brute(p.domain, n, st.x.data(), st.y.data(), flags.data());
      ASSERT_EQ(got.pairs, want.pairs) << "step " << k;
      ASSERT_EQ(got.uavs_in_collision, want.uavs_in_collision);
      ASSERT_EQ(sc.in_collision, flags);
      ASSERT_EQ(got.min_pair_distance, want.min_pair_distance);
      if (k == 0) {
        const double sd = s.initial.std, ds = s.geometry.safety_distance;
        const double mf = dims == 1 ? (n - 1.0) / n * std::erf(ds / (2 * sd))
                                    : 1.0 - std::exp(-ds * ds / (4 * sd * sd));
        EXPECT_NEAR(smp.collision_fraction, mf, 0.01);
        EXPECT_GT(got.pairs, static_cast<std::int64_t>(n) * 400);
      }
    }
  }
}

}  // namespace
}  // namespace mfswarm
