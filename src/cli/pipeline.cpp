#include "cli/pipeline.hpp"

#include <cstdio>

#include "mfswarm/config/load.hpp"
#include "mfswarm/mfg/solve.hpp"

namespace mfswarm::cli {

std::string describe_solve(const PolicyTable& t) {
  const SolveReport& r = t.report;
  const double rm = r.residual_density.empty() ? 0.0 : r.residual_density.back();
  const double rv = r.residual_velocity.empty() ? 0.0 : r.residual_velocity.back();
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s in %d iterations (residuals m %.2e, v %.2e; %.2f s)",
                to_string(r.status), r.iterations, rm, rv, r.seconds);
  return buf;
}

PolicyTable solve_checked(const Scenario& s,
                          const std::function<void(int, double, double)>& progress,
                          const std::function<void(const std::string&)>& warn) {
  SolveOptions options;
  options.progress = progress;
  PolicyTable table = solve_mfg(s, options);
  table.config_yaml = dump_yaml(s);
  switch (table.report.status) {
    case SolveStatus::converged: break;
    case SolveStatus::not_converged:
      if (warn)
        warn("the mean-field fixed point did not reach mfg.tolerance = " +
             std::to_string(s.mfg.tolerance) + ": " + describe_solve(table) +
             "; raise mfg.max_iterations, or try mfg.iteration: anderson");
      break;
    case SolveStatus::diverged:
      throw SolverDiverged("the mean-field solver diverged (NaN): " + describe_solve(table) +
                           "; try a smaller mfg.dt or mfg.damping; nothing was written");
  }
  return table;
}

}  // namespace mfswarm::cli
