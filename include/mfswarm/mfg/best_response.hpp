#pragma once
// One UAV's best response while the N - 1 others fly a policy table (docs/model.md section 9,
// "The ε-Nash gap of the table at finite N"). The others fly `table` control, which reads only
// their own (t, z), so they do not react to the deviator; with independent wind their law is the
// table's density m. UAV i's expected cost is then the mean field's single-agent cost against
// (m, v̄) with every interaction weight (w_f, the `gust` and `collision` couplings) scaled by
// share = (N - 1)/N, and its best response over controls of (t, z_i) is one backward HJB sweep
// with those coefficients: v_BR = (2 w_f' Q - grad psi_BR) / M' (Proposition 1 without the
// equilibrium condition).
#include "mfswarm/config/scenario.hpp"
#include "mfswarm/policy/policy_table.hpp"

namespace mfswarm {

struct BestResponse {
  double share = 1.0;  // (N - 1) / N: the weight of the others in the deviator's cost [-]
  // The deviator's best response on the table's levels and cells: velocity = v_BR [m/s], value =
  // psi_BR [cost*s], density = the others' law m [1/m^dims]; axes, rate and constants as `others`.
  PolicyTable table;
  // J over [0, T] of the deviator (both from its own FPK density, with the trapezoidal rule over
  // the solver's levels) [cost*s]: flying the table, and flying v_BR.
  double cost_table = 0.0;
  double cost_best = 0.0;
  // The HJB's value of the best response, int m0 psi_BR(0): cost_best by another quadrature.
  double value_best = 0.0;
  double gap() const { return cost_table - cost_best; }  // the mean-field ε of own-state deviations
};

// `others` is a table solved for `s` (same grid; expected_rate on its cells). Solves on s's grid
// (mfg.dx, mfg.dt) with `threads` threads; bit-identical for any count.
BestResponse best_response(const Scenario& s, const PolicyTable& others, double share,
                           int threads = 1);

// J over [0, T] of a deviator flying the velocity of `policy` (same dims; sampled at the solver's
// levels and cells) while the others fly `others`, interaction weights scaled by `share` [cost*s].
double deviator_cost(const Scenario& s, const PolicyTable& others, const PolicyTable& policy,
                     double share, int threads = 1);

}  // namespace mfswarm
