#include "mfswarm/mfg/solve.hpp"

#include <chrono>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/mfg/fixed_point.hpp"
#include "mfswarm/mfg/grid.hpp"

namespace mfswarm {

void mark_non_finite_diverged(PolicyTable& t) {
  if (t.report.status == SolveStatus::diverged) return;
  for (const std::string& problem : check(t)) {
    if (problem.find("non-finite") == std::string::npos) continue;
    t.report.status = SolveStatus::diverged;
    t.report.failure += (t.report.failure.empty() ? "" : "; ") + problem;
  }
}

PolicyTable solve_mfg(const Scenario& s, const SolveOptions& options) {
  // Input checks the solver needs beyond the config's own validation.
  if (s.costs.w_e == 0.0 && s.costs.w_f == 0.0)
    throw InputError("costs.w_f",
                     "w_e = 0 and w_f = 0 leave the control unpriced; set one of them > 0");

  const Grid g = make_grid(s);
  // Rbar on the grid: the expected rate averaged over users, LOS, shadowing and fading.
  const auto t0 = std::chrono::steady_clock::now();
  const UserAveragedRate rbar(s);
  std::vector<double> rate(g.cells());
  const int ny = g.dims == 2 ? g.space[1].size : 1;
  for (int i = 0; i < g.cells(); ++i) {
    const double z[2] = {g.space[0].at(i / ny), g.dims == 2 ? g.space[1].at(i % ny) : 0.0};
    rate[i] = rbar(z);
  }
  const double rate_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  PolicyTable t = solve_mfg_on_grid(s, g, rate, options);
  t.report.profile.add("rate", rate_seconds);
  t.report.seconds += rate_seconds;
  mark_non_finite_diverged(t);
  return t;
}

}  // namespace mfswarm
