#pragma once
// The mean-field game solver: backward HJB and forward FPK to their fixed point, with the
// Proposition 1 control at equilibrium. MODEL.md sections 4, 5 and 7.
#include <functional>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/policy/policy_table.hpp"

namespace mfswarm {

struct SolveOptions {
  // Called after every fixed-point iteration with the residuals; the CLI draws a progress line.
  std::function<void(int iteration, double residual_density, double residual_velocity)> progress;
  // Warm start: the control field v (nt x cells x dims, e.g. PolicyTable::velocity of a solve of a
  // nearby scenario on the same grid) the fixed point starts from instead of v = 0. Ignored (cold
  // start, noted in report.initial_guess) when its size does not match the grid.
  const std::vector<double>* initial_velocity = nullptr;
};

// Solves the game for `s` (validated) and returns the policy table; the outcome (converged,
// not converged, diverged), the residual history and the time per phase are in table.report.
// Does not throw for numerical trouble; the caller inspects table.report.status.
PolicyTable solve_mfg(const Scenario& s, const SolveOptions& options = {});

}  // namespace mfswarm
