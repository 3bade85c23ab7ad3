#pragma once
// The saving ceiling of a scenario from its channel alone (docs/model.md section 13): the ceiling
// on any saving against the paper's w_e = 0 baseline of the literal model, whose least-norm
// equilibrium flies no control (costs.baseline: min_norm, v = 0), so its swarm drifts with the
// wind. In the mean-field limit its density stays the Gaussian of `initial` carried by the mean
// wind and spread by the wind's noise, every UAV spends P = P_u + a_e (and a rotary airframe's
// power of holding its place, hovering or loitering), and its energy per bit at
// sample t is P / <R-bar>_t, the user-averaged expected rate averaged over that density. No
// solve and no simulation: quadrature only, milliseconds on the line.
#include <string>

#include "mfswarm/channel/energy_floor.hpp"
#include "mfswarm/config/scenario.hpp"

namespace mfswarm::study {

struct DriftCeiling {
  EnergyFloor floor;          // E_floor and R_best (channel/energy_floor.hpp)
  double rate_start = 0.0;    // <R-bar>_0 over the initial density [bit/s]
  double rate_drift = 0.0;    // <R-bar>_t averaged over the samples t_k = k sim.dt [bit/s]
  double energy_drift = 0.0;  // E_drift: P / <R-bar>_t averaged over the samples [J/bit]
  // The whole-horizon ratio of the same swarm, P / rate_drift: its total energy over its total
  // bits, the baseline of the movement-aware ceiling (move_floor.hpp) [J/bit].
  double energy_drift_horizon = 0.0;
  double saving_ceiling = 0.0;  // 1 - E_floor / E_drift [-]
  double mass_outside = 0.0;    // the drift density's largest share outside the domain [-]
};

// The drift baseline's energy per bit and ceiling for `s` (validated). <R-bar>_t is a tensor
// Gauss–Hermite rule over the Gaussian density (`nodes` per axis) at `time_nodes` + 1 equally
// spaced times, linear in t between them (docs/model.md section 13 bounds both errors).
// Throws InputError as ChannelParams::from does.
DriftCeiling drift_ceiling(const Scenario& s, int nodes = 24, int time_nodes = 200);

// Variance added by the wind's noise over [0, t] to one axis of a UAV's position [m^2]:
// brownian eta^2 t; ou, from the stationary gust the simulator starts in (sim/swarm_state.hpp),
// Var int_0^t (u - A) = sigma_u^2 / theta^2 (t - (1 - e^{-theta t}) / theta).
double wind_variance(const Wind& w, double t);

// The share above which the drift density leaves the domain too much for the closed form (the
// simulator reflects UAVs at its edges): a cell beyond it is reported, not computed.
inline constexpr double kMaxMassOutside = 1e-3;

}  // namespace mfswarm::study
