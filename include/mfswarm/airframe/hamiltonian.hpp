#pragma once
// The Hamiltonian seam (docs/model.md section 6): what the numerics need from a UAV's running
// cost in its control u, cell by cell. The part of the cost that depends on u is
//   L(u) = k dPi(|u|) + 1/2 q |u|^2 - G.u,     dPi = Pi - Pi(0)    (flight_model.hpp),
// k = w_e / (R-bar / rate_unit) the energy weight per watt [cost/W], q the quadratic weight
// [cost s^2/m^2] (2 w_f S, plus a_m k for the kinetic model, whose dPi is then folded into q)
// and G = 2 w_f Q [cost s/m]. With p = grad psi and w = G - p,
//   H(p) = c + A.p + h(|w|),    h(omega) = min over 0 <= V <= V_cap of k dPi(V) + 1/2 q V^2 - omega
//   V,
// the minimiser is u*(p) = V*(|w|) w / |w| and dH/dp = A + u*: Proposition 1 when Pi is
// quadratic (V* = omega / q), a one-dimensional global minimisation otherwise. h is a minimum of
// affine functions of omega, so H is concave in p whatever the shape of Pi: the HJB sees Pi's
// convex envelope, and V* jumps where two speeds tie.
//
// Two implementations: Proposition 1's closed form (kinetic) and an airframe's power curve. The
// HJB stepper, the control solve, the best response and `local` control call this interface and
// never ask which one they hold; the closed form also says that it is one (closed_form()), which
// lets the line's and the plane's HJB keep their separable Godunov flux and the control its linear
// solve.
#include <memory>

#include "mfswarm/airframe/flight_model.hpp"

namespace mfswarm {

struct SpeedMin {
  double speed = 0.0;  // V* [m/s]
  double value = 0.0;  // h(omega) = the minimum, <= 0 [cost]
};

// Where the drift A + u* can vanish: the slope of h's conjugate, the convex envelope of
// k dPi(V) + 1/2 q V^2, at speed v (the hold speed |A|), and h at that slope.
struct HoldPoint {
  bool exists = false;  // false when v > V_cap: the UAV cannot hold against the wind
  double slope = 0.0;   // omega_A = inf { omega : V*(omega) >= v } [cost s/m]
  double value = 0.0;   // h(omega_A) [cost]
};

// What hold() needs of the curve at one hold speed v, computed once for a wind that does not
// change (the HJB stepper's): dPi(v), dPi'(v), and whether the curve is convex (then hold() is a
// formula in k and q; otherwise it takes the envelope's jump into account).
struct HoldSpeed {
  double v = 0.0, p = 0.0, d1 = 0.0;
  bool convex = true;
  bool within = true;  // v <= V_cap
};

// Curvature of L at a speed along the motion and across it: k dPi''(V) + q and
// k dPi'(V) / V + q (the same at V = 0) [cost s^2/m^2].
struct Curvature {
  double radial = 0.0, tangential = 0.0;
};

// The per-cell weights of a cell's energy term (see the header comment).
struct EnergyWeights {
  double k = 0.0;  // of dPi [cost/W]
  double a = 0.0;  // the energy's part of q [cost s^2/m^2]
};

class Hamiltonian {
 public:
  virtual ~Hamiltonian() = default;
  virtual bool closed_form() const = 0;   // Pi quadratic: Proposition 1
  virtual double speed_cap() const = 0;   // V_cap [m/s], infinite for the closed form
  virtual double hold_power() const = 0;  // Pi(0) [W]
  // The weights for w_e and a rate r = R-bar / rate_unit, as the solver forms them (w_e / r),
  // and as `local` control forms them from a UAV's own rate R [bit/s] (w_e rate_unit / R). The
  // two roundings predate the seam and are kept for bit-identical results.
  virtual EnergyWeights solver_weights(double w_e, double r) const = 0;
  virtual EnergyWeights local_weights(double w_e, double rate_unit, double rate) const = 0;

  SpeedMin speed(double k, double q, double omega) const { return speed(k, q, omega, -1.0); }
  // The same from a starting guess of the speed (< 0: none), e.g. the cell's last V*: the result
  // is the same minimiser to 1e-12 relative, reached in fewer steps.
  virtual SpeedMin speed(double k, double q, double omega, double guess) const = 0;
  virtual HoldPoint hold(double k, double q, double v) const = 0;
  virtual HoldSpeed hold_speed(double v) const = 0;
  // hold(k, q, h.v) from the precomputed curve values.
  HoldPoint hold(const HoldSpeed& h, double k, double q) const {
    if (!h.within) return {};
    if (!h.convex) return hold(k, q, h.v);
    const double slope = k * h.d1 + q * h.v;
    return {true, slope, k * h.p + 0.5 * q * h.v * h.v - slope * h.v};
  }
  virtual Curvature curvature(double k, double q, double v) const = 0;
  // k dPi(v) + 1/2 q v^2 [cost].
  virtual double running(double k, double q, double v) const = 0;
  // A bound on V*(omega) that costs no minimisation (for time steps): omega / (k Pi''_min + q)
  // for a convex curve, V_cap otherwise [m/s].
  virtual double speed_bound(double k, double q, double omega) const = 0;

  // u* = V*(|w|) w / |w| for w = (wx, wy) (wy = 0 on the line); returns h(|w|). At w = 0 the
  // minimiser may be any direction at a speed V* > 0 (a relaxed control); u* = 0 is returned.
  double minimise(double k, double q, double wx, double wy, double& ux, double& uy) const;
  // The same from `guess` (the speed of an earlier call, < 0: none), which it then holds V*.
  double minimise(double k, double q, double wx, double wy, double& ux, double& uy,
                  double& guess) const;
  // u* alone: the closed form as w / q component by component (Proposition 1's own rounding),
  // an airframe by minimise().
  virtual void velocity(double k, double q, double wx, double wy, double& ux, double& uy) const = 0;
};

// The closed form for kinetic, the power curve for rotary_wing.
std::unique_ptr<Hamiltonian> make_hamiltonian(const FlightModel& f);

}  // namespace mfswarm
