#pragma once
// The flow of one study point, shared by `solve`, `simulate`, `run` and `sweep`: scenario ->
// solve_mfg -> PolicyTable -> simulate -> RunResult, with the CLI's handling of the solver's
// status, progress output and Ctrl-C.
#include <functional>
#include <stdexcept>
#include <string>

#include "cli/common.hpp"
#include "mfswarm/config/scenario.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/sim/run_result.hpp"

namespace mfswarm::cli {

// The solver diverged (NaN): main() turns it into exit code 3, and nothing is written.
class SolverDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Solves `s` and stores the effective config in the table. Divergence throws SolverDiverged;
// non-convergence returns the table and calls `warn` with the final residuals. `progress`
// (may be empty) receives (iteration, residual of m, residual of v) after every iteration.
PolicyTable solve_checked(const Scenario& s,
                          const std::function<void(int, double, double)>& progress,
                          const std::function<void(const std::string&)>& warn, int threads = 1);
// The same with the solver's options (a warm start, a progress callback).
PolicyTable solve_with_options(const Scenario& s, const SolveOptions& options,
                               const std::function<void(const std::string&)>& warn,
                               int threads = 1);

// solve_checked with a progress line on a terminal; the non-convergence warning goes to stderr.
PolicyTable solve_with_progress(const Scenario& s, const CommonOptions& o);

// Flies the swarm with a progress bar on a terminal; Ctrl-C stops it early. Returns false when
// interrupted on any rank (the result is then incomplete and must not be written). Under MPI the
// ranks fly contiguous blocks of the replications and `run` is complete on rank 0 only, which
// alone writes it.
bool simulate_with_progress(const Scenario& s, const PolicyTable* policy, const CommonOptions& o,
                            RunResult& run);

// "simulate: 50 replications of 100 UAVs over 40 s in 1.6 s -> run.h5" and one line per summary.
void print_run_summary(const Scenario& s, const RunResult& run, const std::string& path);

// "converged in 12 iterations (residuals m 3.1e-07, v 2.0e-07; 0.42 s)".
std::string describe_solve(const PolicyTable& table);

}  // namespace mfswarm::cli
