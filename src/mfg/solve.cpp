#include "mfswarm/mfg/solve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/mfg/fixed_point.hpp"
#include "mfswarm/mfg/grid.hpp"
#include "mfswarm/mfg/workers.hpp"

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
  if (g.dims == 1) {
    for (int i = 0; i < g.cells(); ++i) {
      const double z[2] = {g.space[0].at(i), 0.0};
      rate[i] = rbar(z);
    }
  } else {
    // The disc average depends on the distance q to the disc's centre alone: each distinct q of
    // the cell centres is evaluated once (on a square grid about the centre, 8 cells share one).
    const int ny = g.space[1].size;
    std::vector<std::pair<double, int>> by_q(g.cells());
    for (int i = 0; i < g.cells(); ++i)
      by_q[i] = {std::hypot(g.space[0].at(i / ny) - s.users.center_x,
                            g.space[1].at(i % ny) - s.users.center_y),
                 i};
    std::sort(by_q.begin(), by_q.end());
    std::vector<double> distinct;
    for (const auto& [q, i] : by_q)
      if (distinct.empty() || q != distinct.back()) distinct.push_back(q);
    // Each distance on its own (a quadrature over the disc): split over the solver's threads.
    std::vector<double> value(distinct.size());
    Workers team(std::max(1, std::min(options.threads, static_cast<int>(distinct.size()))));
    team.range(static_cast<int>(distinct.size()), [&](int b, int e, int) {
      for (int k = b; k < e; ++k) value[k] = rbar.at_distance(distinct[k]);
    });
    size_t k = 0;
    for (const auto& [q, i] : by_q) {
      if (q != distinct[k]) ++k;
      rate[i] = value[k];
    }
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
