#include "mfswarm/study/pipeline.hpp"

#include <algorithm>
#include <cstdio>

#include "mfswarm/config/load.hpp"
#include "mfswarm/mfg/solve.hpp"

namespace mfswarm::study {

std::string describe_solve(const PolicyTable& t) {
  const SolveReport& r = t.report;
  const double rm = r.residual_density.empty() ? 0.0 : r.residual_density.back();
  const double rv = r.residual_velocity.empty() ? 0.0 : r.residual_velocity.back();
  char buf[256];
  if (r.interrupted) {
    std::snprintf(buf, sizeof buf, "interrupted after %d iterations", r.iterations);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%s in %d iterations (residuals m %.2e, v %.2e; %.2f s)",
                to_string(r.status), r.iterations, rm, rv, r.seconds);
  return buf;
}

PolicyTable solve_checked(const Scenario& s,
                          const std::function<void(int, double, double)>& progress,
                          const std::function<void(const std::string&)>& warn, int threads) {
  SolveOptions options;
  options.progress = progress;
  return solve_with_options(s, options, warn, threads);
}

PolicyTable solve_with_options(const Scenario& s, const SolveOptions& given,
                               const std::function<void(const std::string&)>& warn, int threads) {
  SolveOptions options = given;
  options.threads = std::max(options.threads, threads);
  PolicyTable table = solve_mfg(s, options);  // marks a non-finite table diverged
  table.config_yaml = dump_yaml(s);
  if (table.report.interrupted) return table;  // incomplete: the caller saw its stop flag set
  switch (table.report.status) {
    case SolveStatus::converged:
      break;
    case SolveStatus::not_converged:
      if (warn)
        warn("the mean-field fixed point did not reach mfg.tolerance = " +
             std::to_string(s.mfg.tolerance) + ": " + describe_solve(table) +
             "; raise mfg.max_iterations, or try mfg.iteration: anderson");
      break;
    case SolveStatus::diverged:
      throw SolverDiverged(
          "the mean-field solver diverged: " +
          (table.report.failure.empty() ? std::string("a NaN or inf") : table.report.failure) +
          "; " + describe_solve(table) +
          "; check the scenario's magnitudes (costs, rates, mfg.gamma), or try "
          "a smaller mfg.dt or mfg.damping; nothing was written");
  }
  return table;
}

}  // namespace mfswarm::study
