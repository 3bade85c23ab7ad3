#pragma once
// Holding a place by circling (docs/model.md section 5, "Fly only what an airframe can fly").
// A multirotor's power falls from hover to its best-endurance speed, so a velocity-controlled UAV
// would rather dither at +-V than hover: a relaxed control no airframe flies. A loitering UAV
// flies that saving for real: it circles its position c at airspeed V_l on radius r, its control
// velocity v = u + V_l e_perp(theta) with u the velocity of c (what the game controls) and
// theta(t) = (V_l / r) t. The whole swarm flies one phase and one sense (counter-clockwise), so
// every UAV's offset from its centre is the same vector r e(theta(t)): distances between UAVs
// are those between their centres, and the Cucker–Smale velocity differences too (a rotating
// flock). The turn carries the centripetal acceleration V_l^2 / r: load factor n.
#include "mfswarm/airframe/rotor_power.hpp"

namespace mfswarm {

struct Loiter {
  double radius = 0.0;        // r [m]; 0: no loiter, the UAV hovers to hold its place
  double speed = 0.0;         // V_l [m/s]
  double load = 1.0;          // n = sqrt(1 + (V_l^2 / (g r))^2) [-]
  double rate = 0.0;          // V_l / r [1/s]
  double acceleration = 0.0;  // V_l^2 / r [m/s^2]
  double power = 0.0;         // P(V_l, n): the power of holding a place [W]

  bool active() const { return radius > 0.0; }
  // The common offset r (cos theta, sin theta) of every UAV from its centre at time t [m].
  void offset(double t, double& ox, double& oy) const;
  // The circling part V_l (-sin theta, cos theta) of every UAV's control velocity at t [m/s].
  void velocity(double t, double& lx, double& ly) const;
};

// The cheapest loiter of radius r > 0: V_l = argmin over (0, v_max] of P(V, n(V)).
Loiter best_loiter(const RotorPower& p, double radius, double v_max);

// Midpoints on the circle of the orbit average below; the integrand is smooth except where the
// airspeed passes through 0 (u = V_l), where the V^3 term is C^2 [-].
inline constexpr int kOrbitNodes = 512;

// The power a loitering UAV pays on average over one orbit while its centre moves at speed u:
// (1/2pi) int P(|u e_x + V_l e_perp(theta)|, n) dtheta, with its first two derivatives in u
// (differentiated under the integral); midpoint rule with `nodes` points.
PowerValue orbit_power(const RotorPower& p, const Loiter& l, double u, int nodes = kOrbitNodes);

}  // namespace mfswarm
