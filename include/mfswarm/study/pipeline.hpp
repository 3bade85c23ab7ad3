#pragma once
// The flow of one study point, shared by `solve`, `simulate`, `run`, `sweep` and `tune`: scenario
// -> solve_mfg -> PolicyTable -> simulate -> RunResult, with the handling of the solver's status
// (progress output and Ctrl-C are the caller's).
#include <functional>
#include <stdexcept>
#include <string>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "mfswarm/policy/policy_table.hpp"

namespace mfswarm::study {

// The solver diverged (NaN): main() turns it into exit code 3, and nothing is written.
class SolverDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown by a study function whose stop flag became true (Ctrl-C): what it computed is
// incomplete and nothing of it may be written.
class Stopped : public std::runtime_error {
 public:
  Stopped() : std::runtime_error("interrupted; nothing was written") {}
};

// Solves `s` and stores the effective config in the table. Divergence throws SolverDiverged;
// non-convergence returns the table and calls `warn` with the final residuals; a solve stopped
// by options.stop returns its incomplete table (report.interrupted) without either. `progress`
// (may be empty) receives (iteration, residual of m, residual of v) after every iteration.
PolicyTable solve_checked(const Scenario& s,
                          const std::function<void(int, double, double)>& progress,
                          const std::function<void(const std::string&)>& warn, int threads = 1);
// The same with the solver's options (a warm start, a progress callback).
PolicyTable solve_with_options(const Scenario& s, const SolveOptions& options,
                               const std::function<void(const std::string&)>& warn,
                               int threads = 1);

// "converged in 12 iterations (residuals m 3.1e-07, v 2.0e-07; 0.42 s)".
std::string describe_solve(const PolicyTable& table);

}  // namespace mfswarm::study
