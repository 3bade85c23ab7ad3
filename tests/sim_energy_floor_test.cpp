// The energy-per-bit floor is attained (docs/model.md section 13): a swarm that starts on a
// point-like hotspot and holds still there (no wind, no noise, no control) spends P_u + a_e and
// expects R_best, so its time-averaged swarm energy per bit equals E_floor within its CI.
#include <gtest/gtest.h>

#include <cmath>

#include "mfswarm/channel/energy_floor.hpp"
#include "mfswarm/sim/simulate.hpp"
#include "sim_fixtures.hpp"

namespace mfswarm {
namespace {

double time_avg_epb(const RunResult& r, double& ci95) {
  const Summary* e = r.find_summary("time_avg_energy_per_bit");
  ci95 = e->ci95;
  return e->mean;
}

}  // namespace

// Rayleigh fading and 8 dB shadowing: E[sum e / sum R] = E_floor (1 + O(CV^2 / N)), a bias of
// about 1e-4 relative at N = 400, a fifth of the CI.
TEST(EnergyFloorAttained, HoveringAboveAPointHotspot) {
  const Scenario s = test::hovering(400, 10.0, 4);
  const RunResult r = simulate(s, nullptr, {});
  const EnergyFloor f = energy_floor(s);
  EXPECT_EQ(r.floor.energy_floor, f.energy_floor);
  EXPECT_EQ(r.floor.rate_best, f.rate_best);
  EXPECT_FALSE(r.baseline);
  double ci = 0.0;
  const double e = time_avg_epb(r, ci);
  EXPECT_GT(ci, 0.0);
  EXPECT_LT(ci, 2e-3 * f.energy_floor);
  EXPECT_NEAR(e, f.energy_floor, ci) << "floor " << f.energy_floor;
}

// Without fading or shadowing every link's rate is its expected rate, so every step's swarm
// energy per bit is the floor itself.
TEST(EnergyFloorAttained, ExactlyWithoutFadingOrShadowing) {
  Scenario s = test::hovering(50, 2.0, 2);
  s.channel.fading = FadingModel::none;
  s.channel.shadow_sigma_db = 0.0;
  const RunResult r = simulate(s, nullptr, {});
  const Series* epb = r.find_series("energy_per_bit_swarm");
  ASSERT_NE(epb, nullptr);
  for (double v : epb->per_replication) EXPECT_NEAR(v, r.floor.energy_floor, 1e-9 * v);
}

// A w_e = 0 run is a baseline: its file will state the saving ceiling.
TEST(EnergyFloorAttained, BaselineFlag) {
  Scenario s = test::hovering(10, 0.5, 2);
  s.costs.w_e = 0.0;
  EXPECT_TRUE(simulate(s, nullptr, {}).baseline);
}

}  // namespace mfswarm
