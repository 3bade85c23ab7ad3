#pragma once
// The mean-field game solver: backward HJB and forward FPK to their fixed point, with the
// Proposition 1 control at equilibrium. docs/model.md sections 6, 7 and 10.
#include <atomic>
#include <functional>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/policy/policy_table.hpp"

namespace mfswarm {

struct SolveOptions {
  // Called after every fixed-point iteration with the residuals; the CLI draws a progress line.
  std::function<void(int iteration, double residual_density, double residual_velocity)> progress;
  // Threads of one solve (lines, convolutions and control components split between them);
  // results are bit-identical for any count.
  int threads = 1;
  // Time stride of what Anderson mixes (fixed_point.cpp): 0 = automatic (1, the whole control
  // field, on the line; in the plane the smallest stride whose history fits in 1 GB).
  int anderson_stride = 0;
  // Warm start: the fixed point starts from this table's velocity instead of v = 0, sampled
  // (trilinear, clamped at the table's edges; policy/sampler.hpp) at every time level and cell of
  // the grid, so the table may be of another resolution (a coarser solve of the same scenario, a
  // table that keeps every k-th level) or of a nearby scenario. Only `velocity` and the axes are
  // read. Ignored (cold start, noted in report.initial_guess) when its dims differ.
  const PolicyTable* initial_policy = nullptr;
  // Called when the solve of one grid starts, with its cell size [m]: with mfg.coarse_grids > 0
  // the coarser grids are solved first, each from the one before (and `progress` restarts at 1).
  std::function<void(double dx)> on_grid;
  // When set to true (e.g. by Ctrl-C) the solve stops within one time level of its sweeps and
  // returns a table with report.interrupted set and its fields incomplete, never to be written.
  const std::atomic<bool>* stop = nullptr;
};

// Solves the game for `s` (validated) and returns the policy table; the outcome (converged,
// not converged, diverged), the residual history and the time per phase are in table.report.
// Does not throw for numerical trouble; the caller inspects table.report.status.
PolicyTable solve_mfg(const Scenario& s, const SolveOptions& options = {});

// The scenario of the next coarser grid of grid continuation (mfg.coarse_grids > 0): cells twice
// as large, the step doubled where the table's levels allow, one coarse grid fewer.
Scenario coarser_grid(const Scenario& s);

// A NaN or inf in any field of the table (velocity, grad_psi, flock terms, density, value, rate,
// collision fraction) makes the solve `diverged`, with the fields named in report.failure, so that
// no such table is ever written. solve_mfg calls it; a caller of another solver path should too.
// The scans are split over `threads` threads.
void mark_non_finite_diverged(PolicyTable& table, int threads = 1);

}  // namespace mfswarm
