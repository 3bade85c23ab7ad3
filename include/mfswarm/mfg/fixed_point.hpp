#pragma once
// The fixed point between the backward HJB and the forward FPK on a given grid and rate.
// solve_mfg() (solve.hpp) builds both from a Scenario; tests call this directly with a rate of
// their choosing.
//
// One evaluation of the map F on the control field v (nt x nx):
//   1. FPK forward from m(0) with the drift A + v                                  -> m
//   2. per level, backward: S = K^-1 * m, Q = K^-1 * (m v), C = K^-1 * (m v^2) (FFT),
//      c = w_e (P_u + a_e) / Rbar' + w_f C [+ w_f (sigma_u^2/theta) S] [+ w_c phi * m],
//      M = a_m w_e / Rbar' + 2 w_f S, G = 2 w_f Q (Rbar' = Rbar / rate_unit);
//      HJB step to this level, p = psi_x (Godunov-selected);
//      one Jacobi sweep of the control equation with its constant-mode correction -> F(v)
// The outer iteration (damped Picard or Anderson on v) makes the control converge jointly with
// the fixed point, so no inner solve runs per level per iteration. At the end the control
// equation is solved at every level of the last evaluation (its m, grad psi, S) by deflated CG to
// mfg.control_tolerance and its residual is reported; the table holds that v and the Q it
// implies, at every mfg.table_every-th level. In the plane v is a vector field; the control
// equation acts on each component alone (same operator, right-hand side -psi_x or -psi_y).
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/mfg/grid.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "mfswarm/policy/policy_table.hpp"

namespace mfswarm {

// A population as the solver is given it: its rate on the cells [bit/s] and its mass [-].
struct TypeRate {
  std::vector<double> rate;
  double mass = 1.0;
};

// w_e used when costs.w_e = 0 and costs.baseline = flock: the w_e -> 0+ limit. The flock's common
// velocity and its spread converge as O(w_e), so 1e-6 is the limit to about 1e-6 relative.
inline constexpr double kFlockLimitWe = 1e-6;

// Cell averages of the initial Gaussian on the grid, normalised to mass 1 on the domain (n).
std::vector<double> initial_density(const Scenario& s, const Grid& g);

// Time stride of what Anderson mixes: `requested` when > 0, else automatic (1 on the line; in the
// plane the smallest stride whose history fits in 1 GB). Stride 1 mixes the whole field v.
int anderson_stride(const Scenario& s, const Grid& g, int requested);

// The levels Anderson mixes at a stride > 1: 0, stride, 2 stride, .. and the last of nt.
std::vector<int> coarse_levels(int nt, int stride);

// Steps between the table's levels for a solve of `steps` steps: mfg.table_every when it divides
// them, else 1 (every level).
int table_stride(const Scenario& s, int steps);

// `rate` (g.cells()) is Rbar at the cell centres [bit/s]; the line or the plane.
PolicyTable solve_mfg_on_grid(const Scenario& s, const Grid& g, const std::vector<double>& rate,
                              const SolveOptions& options = {});

// K user types (docs/model.md section 6, "Types"): each its rate R-bar_k on the cells and its mass
// pi_k (summing to 1); the table then has K type slices (PolicyTable::types). One type is the call
// above.
PolicyTable solve_mfg_on_grid(const Scenario& s, const Grid& g, const std::vector<TypeRate>& types,
                              const SolveOptions& options = {});

}  // namespace mfswarm
