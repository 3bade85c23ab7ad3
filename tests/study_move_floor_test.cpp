// The movement-aware floor (study/move_floor.hpp): Dinkelbach's lambda* against brute-force
// searches over constant-speed controls where they contain the optimum (a flat rate; a step rate
// with a transit then a hold), its root condition, the instantaneous floor as the limit where
// moving is free, 0 <= movement-aware ceiling <= drift ceiling on line configs, and the plane's
// refusal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mfswarm/airframe/flight_model.hpp"
#include "mfswarm/channel/energy_floor.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/study/ceiling_map.hpp"
#include "mfswarm/study/move_floor.hpp"
#include "support/test_support.hpp"

namespace mfswarm::study {
namespace {

// A synthetic offset problem: `n` nodes dy apart from y0, the rate `rate(y)`, all mass at y_start.
template <class Rate>
OffsetProblem synthetic(const Hamiltonian& ham, double k, double q, double power, double y0,
                        double dy, int n, double y_start, const Rate& rate) {
  OffsetProblem p;
  p.y0 = y0;
  p.dy = dy;
  p.nodes = n;
  p.ham = &ham;
  p.k = k;
  p.q = q;
  p.power = power;
  // The rate table on |y| = k dy / 2: the nodes (multiples of dy / 2) read it exactly.
  p.rate_step = 0.5 * dy;
  for (int k = 0; k <= 2 * n + static_cast<int>(2.0 * std::abs(y0) / dy); ++k)
    p.rate.push_back(rate(k * p.rate_step));
  p.mass.assign(static_cast<std::size_t>(n), 0.0);
  p.mass[static_cast<std::size_t>(std::lround((y_start - y0) / dy))] = 1.0;
  return p;
}

FlightModel rotary() {
  const Scenario s = apply_overrides(paper_defaults(), {"airframe.model=rotary_wing"});
  return FlightModel(s.airframe, s.costs.a_m);
}

}  // namespace

TEST(MoveFloor, FlatRateGivesTheCheapestConstantSpeed) {
  // With a flat rate the position does not matter: the optimum flies the cheapest speed all the
  // time. Brute force: (P + Pi(V)) / R over V on 0.001 m/s steps, Pi the loiter's orbit average.
  const FlightModel fm = rotary();
  const auto ham = make_hamiltonian(fm);
  const double radio = 0.2, rate = 1e6;
  double brute = std::numeric_limits<double>::infinity();
  for (double v = 0.0; v <= fm.speed_cap(); v += 1e-3)
    brute = std::min(brute, (radio + fm.curve().at_rest() + fm.curve().delta(v).p) / rate);
  for (const double wind : {0.0, -3.0}) {
    OffsetProblem p = synthetic(*ham, 1.0, 0.0, radio + ham->hold_power(), -200.0, 1.0, 401, 0.0,
                                [&](double) { return rate; });
    p.wind = wind;
    p.eta = 0.1;
    p.horizon = 20.0;
    OffsetControl control(p);
    const DinkelbachResult r = dinkelbach(control, 0.5 * brute);
    ASSERT_TRUE(r.converged);
    EXPECT_NEAR(r.lambda / brute, 1.0, 1e-6) << wind;
  }
  // Kinetic: holding still is free, so lambda* = P / R exactly.
  const FlightModel kin(paper_defaults().airframe, 1.0);
  const auto closed = make_hamiltonian(kin);
  OffsetProblem p =
      synthetic(*closed, 1.0, 1.0, radio, -200.0, 1.0, 401, 30.0, [&](double) { return rate; });
  p.wind = -3.0;
  p.eta = 0.1;
  p.horizon = 20.0;
  OffsetControl control(p);
  EXPECT_NEAR(dinkelbach(control, 0.5 * radio / rate).lambda * rate / radio, 1.0, 1e-9);
}

TEST(MoveFloor, StepRateIsATransitThenAHold) {
  // Kinetic, no wind, no noise, a rate R1 within |y| < w and R0 beyond, a UAV starting at y_s:
  // the optimum flies straight in at one speed V (a constant speed is the cheapest transit in a
  // given time) and holds still inside, so lambda* = min over V of
  //   (P T + 1/2 a_m V (y_s - w)) / (R0 tau + R1 (T - tau)),  tau = (y_s - w) / V <= T,
  // or P / R0 without a transit. Brute force over V on a fine grid.
  const FlightModel kin(paper_defaults().airframe, 0.01);
  const auto ham = make_hamiltonian(kin);
  const double P = 0.2, a_m = 0.01, R0 = 1e6, R1 = 2e6, w = 5.0, ys = 50.0, T = 100.0;
  double brute = P / R0;
  for (double v = 0.01; v <= 100.0; v += 1e-3) {
    const double tau = (ys - w) / v;
    if (tau > T) continue;
    brute = std::min(brute, (P * T + 0.5 * a_m * v * (ys - w)) / (R0 * tau + R1 * (T - tau)));
  }
  for (const double dy : {0.5, 0.25}) {
    // Nodes at odd multiples of dy / 2 from w: the step lies between two nodes.
    OffsetProblem p =
        synthetic(*ham, 1.0, a_m, P, -80.0 + 0.5 * dy, dy, static_cast<int>(160.0 / dy),
                  ys + 0.5 * dy, [&](double y) { return std::abs(y) < w ? R1 : R0; });
    p.horizon = T;
    OffsetControl control(p);
    const DinkelbachResult r = dinkelbach(control, P / R1);
    ASSERT_TRUE(r.converged);
    // The upwind scheme's error is first order in dy (the start half a cell off, the step's
    // place); 0.5% at dy = 0.25 m.
    EXPECT_NEAR(r.lambda / brute, 1.0, 0.02 * dy) << dy;
    EXPECT_LT(r.lambda, 0.9 * P / R0);  // the transit pays
  }
}

TEST(MoveFloor, LambdaStarIsTheRootOfF) {
  // F(lambda*) = 0 to the stop rule, F decreasing through it, and Dinkelbach's energy / bits at
  // lambda* is lambda* itself.
  const Scenario s = load_scenario_file(test::quick(), {});
  const FlightModel fm(s.airframe, s.costs.a_m);
  const auto ham = make_hamiltonian(fm);
  OffsetControl control(offset_problem(s, *ham));
  const DinkelbachResult r = dinkelbach(control, energy_floor(s).energy_floor);
  ASSERT_TRUE(r.converged);
  const double scale = control.problem().power * (s.horizon + s.sim.dt);
  EXPECT_LE(std::abs(control.evaluate(r.lambda).value), 1e-9 * scale);
  EXPECT_GT(control.evaluate(0.999 * r.lambda).value, 0.0);
  EXPECT_LT(control.evaluate(1.001 * r.lambda).value, 0.0);
  EXPECT_NEAR(r.at.energy / r.at.bits / r.lambda, 1.0, 1e-8);
  EXPECT_LE(r.evaluations, 12);
}

TEST(MoveFloor, FreeMovingReachesTheInstantaneousFloor) {
  // Kinetic, no wind, no noise, 100 s, UMa-AV at 25 m (E[R] falls by 4% over the swarm's 20 m
  // from its users): as a_m falls the UAVs reach their best offset sooner and for less, so the
  // gap to (P_u + a_e) / R_best closes like sqrt(a_m) (transit energy a_m V d / 2 against
  // transit time d / V, optimal at V ~ a_m^-1/2). Measured: 2.4e-2, 7.9e-3, 2.5e-3, 8.0e-4.
  std::vector<double> gaps;
  for (const double a_m : {0.1, 0.01, 0.001, 0.0001}) {
    const Scenario s = load_scenario_file(
        test::quick(), {"costs.a_m=" + std::to_string(a_m), "wind.mean_x=0", "wind.eta=0",
                        "time.horizon=100", "channel.scenario=uma_av", "geometry.altitude=25",
                        "channel.bandwidth_mode=per_uav", "channel.bandwidth_per_uav_hz=2e7"});
    const double floor = energy_floor(s).energy_floor;
    const MoveFloor f = move_floor(s);
    gaps.push_back(f.energy_floor_move / floor - 1.0);
    EXPECT_GT(gaps.back(), 0.0) << a_m;
  }
  for (std::size_t i = 1; i < gaps.size(); ++i) {
    EXPECT_GT(gaps[i] / gaps[i - 1], 0.2) << i;  // sqrt(0.1) = 0.32
    EXPECT_LT(gaps[i] / gaps[i - 1], 0.45) << i;
  }
  EXPECT_LT(gaps.back(), 1.5e-3);
}

TEST(MoveFloor, TheMovementCeilingLiesBetweenZeroAndTheDriftCeiling) {
  const std::string paper = (test::source_dir() / "configs" / "paper.yaml").string();
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {test::quick(), {}},
      {test::quick(), {"costs.a_m=0.01"}},
      {test::quick(), {"wind.model=ou", "wind.theta=2", "wind.sigma_u=1"}},
      {test::quick(), {"airframe.model=rotary_wing"}},
      {test::quick(), {"airframe.model=rotary_wing", "airframe.loiter_radius=0"}},
      {test::quick(), {"airframe.model=rotary_wing", "wind.model=ou", "wind.theta=2"}},
      {paper, {}},
      {paper,
       {"costs.a_m=0.01", "channel.scenario=uma_av", "geometry.altitude=25",
        "channel.bandwidth_mode=per_uav", "channel.bandwidth_per_uav_hz=2e7"}},
  };
  for (const auto& [file, sets] : cases) {
    const Scenario s = load_scenario_file(file, sets);
    const DriftCeiling d = drift_ceiling(s);
    const MoveFloor f = move_floor(s);
    const double move = 1.0 - f.energy_floor_move / d.energy_drift_horizon;
    std::string name = file;
    for (const std::string& k : sets) name += " " + k;
    // Where moving does not pay, E_move equals the drift's ratio up to the upwind scheme's
    // first-order error: -2.3e-6 on the OU cell at the default step, halving with the step.
    EXPECT_GE(move, -5e-6) << name;
    EXPECT_LE(move, d.saving_ceiling + 1e-9) << name;
    EXPECT_GE(f.energy_floor_move, d.floor.energy_floor * (1.0 - 1e-9)) << name;
    EXPECT_LT(f.mass_outside, 1e-6) << name;
  }
}

TEST(MoveFloor, ThePlaneAndASortedPairingAreRefused) {
  for (const auto& [set, key] : std::vector<std::pair<std::string, std::string>>{
           {"geometry.dims=2", "geometry.dims"}, {"users.pairing=sorted", "users.pairing"}}) {
    const Scenario s = load_scenario_file(test::quick(), {set});
    try {
      move_floor(s);
      ADD_FAILURE() << set;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace mfswarm::study
