#pragma once
// The power a UAV pays for moving its position at speed V, tabulated once on [0, V_cap] by
// quintic Hermite interpolation of exact values and first and second derivatives at the nodes
// (the curve and its curvature are continuous; the error is O(h^6) between nodes). The game's
// per-cell minimisation (hamiltonian.hpp) evaluates it many times per cell, so it must be cheap.
//
// Shape: mfswarm's global minimisation needs the curve concave on [0, V_c) and convex on
// [V_c, V_cap] with its curvature increasing on [0, V_c] (V_c = 0: convex). Zeng's power has
// this shape (concave below 4.07 m/s with the default parameters); a loiter's orbit average is
// convex once the radius is large enough. shape_problem() says when a curve does not.
#include <functional>
#include <string>
#include <vector>

#include "mfswarm/airframe/rotor_power.hpp"

namespace mfswarm {

class PowerCurve {
 public:
  PowerCurve() = default;
  // `exact` gives P and its derivatives at a speed; `intervals` nodes apart over [0, cap].
  PowerCurve(const std::function<PowerValue(double)>& exact, double cap, int intervals = 4096);

  double cap() const { return cap_; }              // V_cap [m/s]
  double at_rest() const { return rest_; }         // P(0) [W]
  PowerValue delta(double v) const;                // P(v) - P(0) and its derivatives, v in [0, cap]
  double concave_end() const { return concave_; }  // V_c [m/s]
  double curvature_at_rest() const { return d2_0_; }  // P''(0) [W s^2/m^2]
  double min_curvature() const { return d2_min_; }    // min of P'' at the nodes [W s^2/m^2]
  double least_power() const { return least_; }       // min over [0, cap] of P [W]
  double least_speed() const { return least_v_; }     // its argmin [m/s]
  // The speed in [0, V_c] where the curvature P'' rises through `target` (in [P''(0), 0]): a
  // binary search of the nodes, then Newton on the interpolant in the interval found [m/s].
  double curvature_inverse(double target) const;
  // Empty when the shape is as the header says; else what is wrong, for a message.
  const std::string& shape_problem() const { return problem_; }

 private:
  double cap_ = 0.0, h_ = 1.0, inv_h_ = 1.0, inv_h2_ = 1.0, rest_ = 0.0, concave_ = 0.0,
         d2_0_ = 0.0;
  double least_ = 0.0, least_v_ = 0.0, d2_min_ = 0.0;
  std::vector<double> c_;   // per interval the six coefficients of P - P(0) in t = (v - v_j) / h
  std::vector<double> d2_;  // P'' at the nodes of [0, V_c] (rising) [W s^2/m^2]
  std::string problem_;
};

}  // namespace mfswarm
