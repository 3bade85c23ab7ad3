// Agents against the mean field under a rotary airframe: UAVs flying the solved table pay, per
// bit, what the mean field prices (its density, velocity, rate and the airframe's orbit-averaged
// power curve), within the run's CI, and never less than the instantaneous floor.
#include <gtest/gtest.h>

#include <cmath>

#include "mfswarm/airframe/flight_model.hpp"
#include "mfswarm/channel/energy_floor.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/core/units.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "mfswarm/sim/simulate.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

TEST(StudyAirframe, AgentsPayPerBitWhatTheMeanFieldPrices) {
  // Two whole orbits of the 30 m loiter (20.2 s each), so that the phase averages out of the
  // agents' power and rate as the mean field's orbit averages assume.
  Scenario s = load_scenario_file(
      test::quick(), {"airframe.model=rotary_wing", "geometry.num_uavs=1000",
                      "channel.bandwidth_mode=per_uav", "time.horizon=40.5", "sim.replications=8"});
  const FlightModel fm(s.airframe, s.costs.a_m);
  ASSERT_NEAR(s.horizon, 2.0 * 2.0 * kPi * fm.loiter().radius / fm.loiter().speed, 0.1);
  SolveOptions so;
  so.threads = 2;
  const PolicyTable t = solve_mfg(s, so);
  ASSERT_EQ(t.report.status, SolveStatus::converged);
  SimOptions o;
  o.threads = 2;
  const RunResult r = simulate(s, &t, o);
  const Summary* e = r.find_summary("time_avg_energy_per_bit");
  // The mean field's swarm energy per bit at each level, int m (Pi(|v|) + P) / int m R-bar.
  const double radio = dbm_to_watt(s.channel.tx_power_dbm) + s.costs.a_e;
  const int n = t.cells();
  double mf = 0.0;
  for (int k = 0; k < t.time.size; ++k) {
    double num = 0.0, den = 0.0;
    for (int i = 0; i < n; ++i) {
      const double m = t.density[static_cast<size_t>(k) * n + i];
      const double v = std::abs(t.velocity[static_cast<size_t>(k) * n + i]);
      num += m * (fm.curve().at_rest() + fm.curve().delta(v).p + radio);
      den += m * t.expected_rate[i];
    }
    mf += num / den;
  }
  mf /= t.time.size;
  EXPECT_NEAR(e->mean, mf, 2.0 * e->ci95) << "CI " << e->ci95;
  EXPECT_GE(e->mean, energy_floor(s).energy_floor);
}

}  // namespace
}  // namespace mfswarm
