#pragma once
// The lowest energy per bit any policy can reach in a scenario, and the ceiling it puts on a
// saving (docs/model.md section 13). A UAV spends at least P_u + a_e + P_min [W], P_min the
// airframe's least power over every airspeed (0 for kinetic: movement costs >= 0), and can expect
// at most R_best [bit/s], the expected rate of a link directly above its user or wherever along
// d2D the link is best; so no policy's expected swarm energy per bit is below
// E_floor = (P_u + a_e + P_min) / R_best, at every instant.
#include "mfswarm/config/scenario.hpp"

namespace mfswarm {

struct EnergyFloor {
  double rate_best = 0.0;     // R_best = max over d2D in [0, max_d2d] of E[R](d2D) [bit/s]
  double best_d2d = 0.0;      // the d2D where it is reached [m]
  double power_w = 0.0;       // P_u + a_e + P_min [W]
  double energy_floor = 0.0;  // E_floor = power_w / rate_best [J/bit]
  // A rotary airframe's other floors (0 for kinetic, where both equal energy_floor):
  double hover_floor = 0.0;  // (P_u + a_e + P(0)) / R_best: a UAV hovering above its user [J/bit]
  // Loitering (airframe.loiter_radius > 0): the best orbit-averaged rate over the centre's d2D
  // (channel/orbit_rate.hpp) and (P_u + a_e + P_loiter) / that rate, what a UAV circling over the
  // best centre reaches over whole orbits; between the other two [bit/s], [J/bit].
  double loiter_rate_best = 0.0;
  double loiter_floor = 0.0;
  // The movement-aware floor on the whole-horizon ratio (study/move_floor.hpp), where a caller
  // computed it; 0 otherwise [J/bit].
  double energy_floor_move = 0.0;
};

// R_best by a scan of E[R] over d2D in [0, max_d2d(s)] (nodes at most (h - h_user) / 32 apart,
// at most 4097 of them), refined by golden-section search between the best node's neighbours;
// the same for the orbit average under a loiter. Milliseconds per scenario (a rotary airframe's
// power curve adds a few). Throws InputError as ChannelParams::from does.
EnergyFloor energy_floor(const Scenario& s);

// The ceiling 1 - E_floor / E_baseline on any saving against a baseline of energy per bit
// E_baseline [J/bit] whose 95% CI half-width is ci95; the ceiling's half-width by the delta
// method, E_floor ci95 / E_baseline^2 [-]. NaN when E_baseline is not positive and finite.
struct SavingCeiling {
  double value = 0.0;  // [-]
  double ci95 = 0.0;   // [-]
};
SavingCeiling saving_ceiling(double energy_floor, double baseline, double baseline_ci95);

}  // namespace mfswarm
