// The agents under a rotary airframe (sim/step.hpp): they never fly a velocity change beyond
// airframe.max_acceleration, and a swarm holding still above point users attains the hover and
// loiter floors (channel/energy_floor.hpp) within its CI.
#include <gtest/gtest.h>

#include <cmath>

#include "mfswarm/channel/energy_floor.hpp"
#include "mfswarm/sim/simulate.hpp"
#include "mfswarm/sim/step.hpp"
#include "sim_fixtures.hpp"

namespace mfswarm {
namespace {

Scenario rotary_line(int n, double horizon, double loiter_radius) {
  Scenario s = test::small_line(n, horizon, 1);
  s.airframe.model = AirframeModel::rotary_wing;
  s.airframe.loiter_radius = loiter_radius;
  return s;
}

TEST(SimAirframe, AgentsNeverExceedTheAccelerationLimit) {
  // A table that reverses sign every 6 m in x and every second: flying it would need far more
  // than 5 m/s^2.
  for (double radius : {30.0, 0.0}) {
    Scenario s = rotary_line(200, 4.0, radius);
    s.sim.control = ControlMode::table;
    s.initial.std = 40.0;
    const test::TableFields f{
        [](int, double t, double x, double) { return 6.0 * std::sin(0.5 * x) * std::cos(3.0 * t); },
        {},
        {},
        {},
        {}};
    const PolicyTable table =
        test::make_table(1, UniformAxis::nodes(0, 4, 81), UniformAxis::cells(0, 300, 600), {}, f);
    const ChannelParams c = ChannelParams::from(s);
    const StepParams p = StepParams::make(s, &table, c);
    ASSERT_GT(p.accel_budget, 0.0);
    const Rng rng(s.sim.seed, 0);
    SwarmState st;
    UserLinks users;
    StepScratch sc;
    sc.allocate(p);
    st.resize(p.n, 1, s.channel.consistency, false, true);
    init_swarm(s, rng, st);
    init_users(s, rng, st, users);
    channel_phase(p, rng, users, st);
    std::vector<double> last_x(p.n), last_y(p.n);
    double worst = 0.0;
    for (int k = 0; k <= p.steps; ++k) {
      step(p, rng, users, st, sc);  // st.vx holds step k's centre velocity afterwards
      const LoiterState l = loiter_at(p, k);
      for (int i = 0; i < p.n; ++i) {
        const double vx = st.vx[i] + l.lx, vy = st.vy[i] + l.ly;  // the whole control velocity
        if (k > 0) worst = std::max(worst, std::hypot(vx - last_x[i], vy - last_y[i]));
        last_x[i] = vx;
        last_y[i] = vy;
      }
    }
    const double limit = s.airframe.max_acceleration * p.dt;
    EXPECT_LE(worst, limit * (1.0 + 1e-12)) << radius;
    EXPECT_GT(worst, 0.9 * limit) << radius;  // the limit binds
    EXPECT_GT(st.accel_limited, 0) << radius;
  }
}

// test::hovering's swarm under a rotary airframe.
Scenario holding(double loiter_radius) {
  Scenario s = test::hovering(400, 20.0, 4);
  s.airframe.model = AirframeModel::rotary_wing;
  s.airframe.loiter_radius = loiter_radius;
  return s;
}

// Rayleigh fading and 8 dB shadowing: E[sum e / sum R] exceeds (P + P_hold) / E[R] by
// O(CV^2 / N), about 1e-4 relative at N = 400, a fifth of the CI.
TEST(SimAirframe, HoveringAttainsTheHoverFloorAndLoiteringTheLoiterCircle) {
  {
    const Scenario s = holding(0.0);
    const RunResult r = simulate(s, nullptr, {});
    const Summary* e = r.find_summary("time_avg_energy_per_bit");
    const EnergyFloor f = energy_floor(s);
    EXPECT_NEAR(e->mean, f.hover_floor, 2.0 * e->ci95 + 2e-4 * f.hover_floor);
    EXPECT_GT(f.hover_floor, 1.3 * f.energy_floor);  // hovering costs a third more than V_e
  }
  {
    // Circling radius r above its user, a UAV flies at V_l with d2D = r throughout.
    const Scenario s = holding(30.0);
    const RunResult r = simulate(s, nullptr, {});
    const Summary* e = r.find_summary("time_avg_energy_per_bit");
    const ChannelParams c = ChannelParams::from(s);
    const FlightModel fm(s.airframe, s.costs.a_m);
    const double want = (c.tx_power_w + s.costs.a_e + fm.loiter().power) / expected_rate(c, 30.0);
    EXPECT_NEAR(e->mean, want, 2.0 * e->ci95 + 2e-4 * want);
    const EnergyFloor f = energy_floor(s);
    EXPECT_GE(e->mean, f.energy_floor);
    EXPECT_LT(f.loiter_floor, f.hover_floor);
    EXPECT_GT(f.loiter_floor, f.energy_floor);
  }
}

}  // namespace
}  // namespace mfswarm
