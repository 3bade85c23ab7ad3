#pragma once
// What moving costs a UAV, built once from `airframe.*` and costs.a_m (docs/model.md section 5):
// the power curve the game minimises over (of the position's speed u), the power the agents pay
// at each step (of their control velocity, the airspeed), the loiter, and the figures that
// `mfswarm config` and `info` print.
//   kinetic:     Pi(u) = 1/2 a_m u^2, no loiter, no speed bound (the paper's model, bit for bit).
//   rotary_wing: loiter_radius = 0: Pi(u) = P(u), Zeng's power; the UAV hovers to hold its place.
//                Pi is concave near hover, so the game's optimum there is a relaxed control
//                (dithering at +-V) that the agents' acceleration limit forbids (docs/airframes.md).
//                loiter_radius > 0: Pi(u) = the orbit average of P (loiter.hpp); the speed of the
//                centre is bounded by max_airspeed - V_l, so that no airspeed exceeds max_airspeed.
#include <memory>
#include <string>
#include <vector>

#include "mfswarm/airframe/loiter.hpp"
#include "mfswarm/airframe/power_curve.hpp"

namespace mfswarm {

// A problem of an airframe's physics, for the config's validation: the key it is about and
// what to change.
struct AirframeProblem {
  std::string key;
  std::string message;
};

class FlightModel {
 public:
  // a_m: costs.a_m [kg], the kinetic model's mass. Builds the rotary tables (a few ms).
  FlightModel(const AirframeSpec& a, double a_m);

  bool kinetic() const { return spec_.model == AirframeModel::kinetic; }
  const AirframeSpec& spec() const { return spec_; }
  double mass() const { return a_m_; }  // costs.a_m [kg]

  // The game's curve of the position's speed (rotary only; kinetic has 1/2 a_m u^2 in closed
  // form, hamiltonian.hpp).
  const PowerCurve& curve() const { return curve_; }
  // The largest speed of the position [m/s]: infinite for kinetic.
  double speed_cap() const;
  // Pi(0): the power of holding a place, hovering or loitering [W]; 0 for kinetic.
  double hold_power() const { return kinetic() ? 0.0 : curve_.at_rest(); }
  const Loiter& loiter() const { return loiter_; }

  // The power the agents pay for a control velocity (vx, vy) [m/s], the whole airspeed vector
  // including the loiter's part [W]: 1/2 a_m |v|^2, or P(|v|, n) with the loiter's load factor.
  double flight_power(double vx, double vy) const;
  const RotorPower& rotor() const { return rotor_; }

  // Straight flight: hover power, best-endurance and best-range speeds (rotary; zero for kinetic).
  const RotorSpeeds& speeds() const { return speeds_; }
  // The least power over every airspeed in [0, max_airspeed]: what the instantaneous energy
  // floor charges (0 for kinetic) [W].
  double least_power() const { return kinetic() ? 0.0 : speeds_.endurance_power; }
  // The power of hovering (0 for kinetic) [W].
  double hover_power() const { return kinetic() ? 0.0 : speeds_.hover_power; }

  // Whether the game's optimum may be a relaxed control: Pi is not convex (rotary, no loiter).
  bool relaxed() const { return !kinetic() && curve_.concave_end() > 0.0; }

  // Physical problems of a rotary airframe (empty for kinetic, and when all is well): a loiter
  // faster than max_airspeed or with more centripetal acceleration than max_acceleration, a
  // loiter whose orbit-averaged curve is not convex (a relaxed control between speeds), or a
  // power curve whose shape the minimisation cannot take.
  std::vector<AirframeProblem> problems() const;

  // Lines describing the airframe for `mfswarm config` and `info`.
  std::string describe() const;

 private:
  AirframeSpec spec_;
  double a_m_ = 0.0;
  RotorPower rotor_;
  RotorSpeeds speeds_;
  Loiter loiter_;
  PowerCurve curve_;
};

}  // namespace mfswarm
