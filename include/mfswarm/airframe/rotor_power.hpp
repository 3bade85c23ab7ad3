#pragma once
// The propulsion power of a rotary-wing UAV in level flight at airspeed V (Zeng, Xu and Zhang
// 2019, eq. (12)):
//   P(V) = P0 (1 + 3 V^2 / U_tip^2) + P_i (sqrt(1 + V^4 / (4 v0^4)) - V^2 / (2 v0^2))^(1/2)
//          + 1/2 d0 rho s A V^3,
// blade profile, induced and parasite power. In a turn the rotor also carries the centripetal
// force: thrust T = n W with load factor n = sqrt(1 + (a / g)^2). The induced power of momentum
// theory scales as T^(3/2) and its hover velocity as T^(1/2), so P_i -> n^(3/2) P_i and
// v0 -> n^(1/2) v0; the blade profile and parasite terms do not depend on the thrust in Zeng's
// model. n = 1 is level straight flight.
#include <cmath>

#include "mfswarm/airframe/spec.hpp"

namespace mfswarm {

struct PowerValue {
  double p = 0.0;   // P [W]
  double d1 = 0.0;  // dP/dV [W s/m]
  double d2 = 0.0;  // d2P/dV2 [W s^2/m^2]
};

// P(v) at one load factor with its constants by value, inline for the agents' per-step energy
// (the loop over UAVs vectorises its square roots). The same formula as RotorPower::value's,
// grouped for speed: it agrees to a few ulp.
struct RotorPowerAt {
  double p0 = 0.0, p0_3_u2 = 0.0;    // P0, 3 P0 / U_tip^2
  double induced = 0.0;              // n^(3/2) P_i [W]
  double inv_4n2v04 = 0.0, inv_2nv02 = 0.0;  // 1 / (4 n^2 v0^4), 1 / (2 n v0^2)
  double k3 = 0.0;                   // d0 rho s A / 2
  double operator()(double v) const {
    const double v2 = v * v;
    return p0 + p0_3_u2 * v2 + induced * std::sqrt(std::sqrt(1.0 + v2 * v2 * inv_4n2v04) - v2 * inv_2nv02) +
           k3 * v2 * v;
  }
};

class RotorPower {
 public:
  explicit RotorPower(const AirframeSpec& a);

  double power(double v, double load = 1.0) const;  // P at airspeed v [m/s], load factor n [W]
  PowerValue value(double v, double load = 1.0) const;  // P and its first two derivatives in v
  double hover() const { return power(0.0); }  // P0 + P_i [W]
  RotorPowerAt at_load(double load) const;

 private:
  double p0_, pi_, u2_, v02_, k3_;  // P0, P_i, U_tip^2, v0^2, d0 rho s A / 2
};

// Speeds of a straight level flight that matter to a user, on [0, v_max]: by brute-force scans
// refined by golden sections (docs/airframes.md).
struct RotorSpeeds {
  double hover_power = 0.0;      // P(0) [W]
  double endurance_speed = 0.0;  // argmin P: the least power, the longest flight [m/s]
  double endurance_power = 0.0;  // min P [W]
  double range_speed = 0.0;      // argmin P / V: the least energy per metre, the farthest [m/s]
  double range_energy = 0.0;     // min P / V [J/m]
};
RotorSpeeds rotor_speeds(const RotorPower& p, double v_max);

// argmin of f over [lo, hi]: a scan of `nodes` equally spaced points, then golden sections
// between the best node's neighbours (f unimodal there) to a bracket of 1e-13 (hi - lo).
template <class F>
double minimise_scan(const F& f, double lo, double hi, int nodes) {
  int best = 0;
  double fb = f(lo);
  const double h = (hi - lo) / (nodes - 1);
  for (int k = 1; k < nodes; ++k) {
    const double fk = f(lo + k * h);
    if (fk < fb) fb = fk, best = k;
  }
  double a = lo + (best > 0 ? best - 1 : 0) * h, b = lo + (best < nodes - 1 ? best + 1 : best) * h;
  constexpr double kInvPhi = 0.6180339887498949;  // 1 / golden ratio
  double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a), fc = f(c), fd = f(d);
  while (b - a > 1e-13 * (hi - lo)) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - kInvPhi * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + kInvPhi * (b - a), fd = f(d);
    }
  }
  const double m = 0.5 * (a + b);
  // The scan's best node when the refinement did not beat it (a minimum at an end).
  return f(m) <= fb ? m : lo + best * h;
}

}  // namespace mfswarm
