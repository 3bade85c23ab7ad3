// The whole-horizon energy per bit, sum_t sum_i e_i / sum_t sum_i R_i (the summary
// `horizon_energy_per_bit`, docs/model.md section 13), against the time average of the per-step
// ratio (`time_avg_energy_per_bit`): hand-made series where the two differ by a known amount or
// agree, a brute-force twin from the rate series of a swarm that spends a known power, the floor
// inside its CI, and bit-identical values for one and two threads.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "mfswarm/channel/energy_floor.hpp"
#include "mfswarm/core/units.hpp"
#include "mfswarm/sim/simulate.hpp"
#include "mfswarm/sim/slab_pool.hpp"
#include "mfswarm/sim/statistics.hpp"
#include "sim_fixtures.hpp"

namespace mfswarm {
namespace {

const Summary& summary(const RunResult& r, const char* name) {
  const Summary* s = r.find_summary(name);
  EXPECT_NE(s, nullptr) << name;
  return *s;
}

// The constant power of a UAV that flies no control [W].
double hover_power(const Scenario& s) { return dbm_to_watt(s.channel.tx_power_dbm) + s.costs.a_e; }

}  // namespace

// Replication rows written by hand (Q_k = sum e / sum R and the mean rate), then the statistics.
// With a power p per UAV: rates R for the first m samples and 2R after them give the time
// average p/R (a + (1 - a)/2), a = m/nt, and the horizon's ratio p / (R (a + 2 (1 - a))), the
// arithmetic mean of the rates against the mean of their reciprocals; a constant rate gives the
// same number twice; energy rising with the rate (p at R, 4p at 2R) puts the horizon's ratio
// above the time average; a sample without Q leaves both.
TEST(HorizonEnergyPerBit, HandMadeSeries) {
  RunResult r = simulate(test::small_line(4, 1.0, 4), nullptr, {});
  const int nt = r.time.size;
  ASSERT_GE(nt, 4);
  Series& q = *const_cast<Series*>(r.find_series("energy_per_bit_swarm"));
  Series& rate = *const_cast<Series*>(r.find_series("mean_rate"));
  const double p = 0.2, R = 2.0e6;
  const int m = nt / 2;
  const double a = static_cast<double>(m) / nt;
  for (int k = 0; k < nt; ++k) {
    const bool low = k < m;
    auto set = [&](int rep, double e, double rr) {
      q.per_replication[rep * nt + k] = e / rr;
      rate.per_replication[rep * nt + k] = rr;
    };
    set(0, p, low ? R : 2 * R);
    set(1, p * (1.0 + 0.1 * k), R);  // constant rate, varying power
    set(2, low ? p : 4 * p, low ? R : 2 * R);
    set(3, p, low ? R : 2 * R);
  }
  q.per_replication[3 * nt + 0] = NAN;  // replication 3: sample 0 (a low-rate one) left out
  compute_statistics(r);
  const Summary& t = summary(r, "time_avg_energy_per_bit");
  const Summary& h = summary(r, "horizon_energy_per_bit");
  EXPECT_EQ(h.units, "J/bit");
  EXPECT_FALSE(h.description.empty());
  ASSERT_EQ(h.per_replication.size(), 4u);
  const double tol = 1e-13;
  EXPECT_NEAR(t.per_replication[0], p / R * (a + (1 - a) / 2), tol * p / R);
  EXPECT_NEAR(h.per_replication[0], p / (R * (a + 2 * (1 - a))), tol * p / R);
  EXPECT_LT(h.per_replication[0], t.per_replication[0]);  // harmonic against arithmetic mean
  EXPECT_NEAR(h.per_replication[1], t.per_replication[1], tol * t.per_replication[1]);
  // Replication 2: Q is p/R, then 2p/R; energy 4p at twice the rate weighs the second half.
  EXPECT_NEAR(t.per_replication[2], p / R * (a + 2 * (1 - a)), tol * p / R);
  EXPECT_NEAR(h.per_replication[2], p * (a + 4 * (1 - a)) / (R * (a + 2 * (1 - a))), tol * p / R);
  EXPECT_GT(h.per_replication[2], t.per_replication[2]);
  // Replication 3: m - 1 low samples of nt - 1.
  const double a3 = (m - 1.0) / (nt - 1.0);
  EXPECT_NEAR(t.per_replication[3], p / R * (a3 + (1 - a3) / 2), tol * p / R);
  EXPECT_NEAR(h.per_replication[3], p / (R * (a3 + 2 * (1 - a3))), tol * p / R);
  // Over replications: the mean and Student-t CI of every summary.
  const MeanCi want = mean_ci(h.per_replication.data(), 4);
  EXPECT_EQ(h.defined, 4);
  EXPECT_DOUBLE_EQ(h.mean, want.mean);
  EXPECT_DOUBLE_EQ(h.ci95, want.ci95);
}

// A swarm without control spends p = P_u + a_e per UAV at every sample, so its horizon's ratio
// is p over the time mean of the stored mean rate (a twin that never reads Q), and lies below the
// time average of p / mean rate (arithmetic against harmonic mean) wherever the rate varies.
TEST(HorizonEnergyPerBit, BruteForceFromTheRateSeries) {
  Scenario s = test::small_line(60, 3.0, 4);
  s.costs.a_e = 0.05;
  const RunResult r = simulate(s, nullptr, {});
  const double p = hover_power(s);
  const int nt = r.time.size;
  const Series& rate = *r.find_series("mean_rate");
  const Summary& t = summary(r, "time_avg_energy_per_bit");
  const Summary& h = summary(r, "horizon_energy_per_bit");
  EXPECT_EQ(h.defined, 4);
  for (int q = 0; q < 4; ++q) {
    double bits = 0.0;
    for (int k = 0; k < nt; ++k) bits += rate.per_replication[q * nt + k];
    const double want = p * nt / bits;
    EXPECT_NEAR(h.per_replication[q], want, 1e-12 * want) << q;
    EXPECT_LT(h.per_replication[q], t.per_replication[q]) << q;
  }
}

// Hovering above a point hotspot (docs/model.md section 13): the whole-horizon ratio pools N K
// rates before dividing, so its Jensen gap above the floor is about CV^2 / (N K) (here ~1e-6
// relative, far inside its CI), while the per-step ratio's is CV^2 / N. Measured with the default
// seed: the horizon's ratio lies 0.76 CI (0.3% relative) below the floor, within its CI.
TEST(HorizonEnergyPerBit, FloorInsideItsCi) {
  const Scenario s = test::hovering(10, 10.0, 8);
  const RunResult r = simulate(s, nullptr, {});
  const double floor = energy_floor(s).energy_floor;
  const Summary& t = summary(r, "time_avg_energy_per_bit");
  const Summary& h = summary(r, "horizon_energy_per_bit");
  ASSERT_EQ(h.defined, 8);
  EXPECT_GT(h.ci95, 0.0);
  EXPECT_NEAR(h.mean, floor, h.ci95) << "floor " << floor;
  // The paired difference T_r - H_r (same draws): its mean is the per-step ratio's Jensen gap,
  // measured 5.4e-3 relative (+- 0.6e-3), about CV^2 / N with CV ~ 0.23.
  std::vector<double> d;
  for (int q = 0; q < 8; ++q) d.push_back(t.per_replication[q] - h.per_replication[q]);
  const MeanCi gap = mean_ci(d.data(), 8);
  EXPECT_GT(gap.mean, 3.0 * gap.ci95);
  EXPECT_GT(gap.mean / floor, 2e-3);
  EXPECT_LT(gap.mean / floor, 1e-2);
  for (int q = 0; q < 8; ++q) EXPECT_LT(h.per_replication[q], t.per_replication[q]) << q;
}

// The summary is a pure function of the rows, which do not depend on the thread count: three
// replications on two workers, and one replication of two slabs (kSlabUavs) on two threads.
TEST(HorizonEnergyPerBit, BitIdenticalForOneAndTwoThreads) {
  for (const auto& [n, reps] : {std::pair{300, 3}, std::pair{kSlabUavs + 500, 1}}) {
    Scenario s = test::small_line(n, 1.0, reps);
    s.wind.model = WindModel::ou;
    s.wind.theta = 1.5;
    s.wind.sigma_u = 0.6;
    SimOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const RunResult a = simulate(s, nullptr, one), b = simulate(s, nullptr, two);
    const Summary& ha = summary(a, "horizon_energy_per_bit");
    const Summary& hb = summary(b, "horizon_energy_per_bit");
    ASSERT_EQ(ha.per_replication.size(), static_cast<std::size_t>(reps));
    ASSERT_EQ(hb.per_replication.size(), static_cast<std::size_t>(reps));
    for (int q = 0; q < reps; ++q) {
      EXPECT_TRUE(std::isfinite(ha.per_replication[q])) << n;
      EXPECT_EQ(ha.per_replication[q], hb.per_replication[q]) << n << " " << q;
    }
    EXPECT_TRUE(ha.mean == hb.mean) << n;
    EXPECT_TRUE(ha.ci95 == hb.ci95 || (std::isnan(ha.ci95) && std::isnan(hb.ci95))) << n;
  }
}

}  // namespace mfswarm
