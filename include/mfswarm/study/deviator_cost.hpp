#pragma once
// The running cost of one UAV against the others of a simulated swarm (`mfswarm nash`,
// study/nash.hpp): the mean field's c + M |alpha|^2 / 2 - G . alpha (mfg/best_response.hpp) with
// the others' empirical measure (1/N) sum_{j != i} in place of int m:
//   (w_e (P_u + a_e) + w_e Pi(|alpha|)) / (R-bar(z) / rate_unit), Pi = a_m |alpha|^2 / 2 (kinetic)
//   or the airframe's curve of the position's speed (rotary_wing, airframe/flight_model.hpp)
//   + (1/N) sum_{j != i} [ (w_f |v_j - alpha|^2 + gust) / K(z_j - z) + w_c phi(z_j - z) ],
// K = (1/gamma + r^2)^beta, phi = exp(-r^2 / (2 width^2)), gust = dims w_f sigma_u^2 / theta
// (the `gust` coupling, as the solver has it), w_c only under `collision`.
#include <memory>

#include "mfswarm/airframe/flight_model.hpp"
#include "mfswarm/config/scenario.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/sim/swarm_state.hpp"

namespace mfswarm::study {

// Where a UAV is and what it flies: position [m], control velocity [m/s], expected rate [bit/s].
struct DeviatorPoint {
  double x = 0.0, y = 0.0, ax = 0.0, ay = 0.0, rate = 0.0;
};

class DeviatorCost {
 public:
  // For swarms of n UAVs under s, with w_e as `table` has it (the flock limit's w_e).
  DeviatorCost(const Scenario& s, const PolicyTable& table, int n);

  // The reference: one UAV against the swarm's UAVs other than `self`, one pair at a time.
  double at(const DeviatorPoint& p, const SwarmState& sw, int self) const;
  // Two UAVs (the conforming and the deviating copy of UAV `self`) in one pass over the others,
  // the loop split around `self`; out[c] is what at(p[c], sw, self) gives, to rounding.
  void both(const DeviatorPoint p[2], const SwarmState& sw, int self, double out[2]) const;

 private:
  template <bool Plane, bool HalfBeta, bool Collision>
  void pass(const DeviatorPoint p[2], const SwarmState& sw, int j0, int j1, double flock[2],
            double pairs[2]) const;
  double own(const DeviatorPoint& p) const;
  double inverse_kernel(double r2) const;

  double energy_ = 0.0;                        // w_e (P_u + a_e) rate_unit [cost*bit/s]
  double kinetic_ = 0.0;                       // w_e a_m rate_unit [cost*bit*s^2/m^2]
  double move_ = 0.0;                          // rotary_wing: w_e rate_unit [cost*bit/(W s)]
  std::shared_ptr<const FlightModel> flight_;  // rotary_wing only
  double w_f_ = 0.0, gust_ = 0.0, w_c_ = 0.0;
  double inv_gamma_ = 0.0, beta_ = 0.0, inv_two_width2_ = 0.0;
  double inv_n_ = 0.0;
  bool plane_ = false;
};

}  // namespace mfswarm::study
