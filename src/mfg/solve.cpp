#include "mfswarm/mfg/solve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/channel/energy_floor.hpp"
#include "mfswarm/channel/type_rate.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/mfg/fixed_point.hpp"
#include "mfswarm/mfg/grid.hpp"
#include "mfswarm/mfg/workers.hpp"

namespace mfswarm {
namespace {

// Fixed-point tolerance of a coarse grid's solve [-]: the fine grid starts about 1e-2 from its
// own fixed point (the gap between the grids' solutions, measured at dx = 2 -> 1 m in the paper
// plane), so converging the coarse one further than 1e-4 buys nothing.
constexpr double kCoarseTolerance = 1e-4;

// Each user type's R-bar_k at the cell centres and its mass (users.types other than `one`), the
// cells split over `threads` threads.
std::vector<TypeRate> type_rates_on_grid(const Scenario& s, const Grid& g, int threads) {
  const TypeRates tr(s);
  std::vector<TypeRate> out(tr.count());
  const int ny = g.dims == 2 ? g.space[1].size : 1;
  Workers team(std::max(1, threads));
  for (int k = 0; k < tr.count(); ++k) {
    out[k].mass = tr.mass(k);
    out[k].rate.assign(g.cells(), 0.0);
    team.range(g.cells(), [&](int b, int e, int) {
      for (int i = b; i < e; ++i)
        out[k].rate[i] = g.dims == 1 ? tr.at(k, g.space[0].at(i))
                                     : tr.at(k, g.space[0].at(i / ny), g.space[1].at(i % ny));
    });
  }
  return out;
}

// Names and users of the table's types, from the config's partition.
void describe_types(const Scenario& s, PolicyTable& t) {
  const TypePartition part = type_partition(s);
  char buf[160];
  for (int k = 0; k < static_cast<int>(t.types.size()); ++k) {
    PolicyType& pt = t.types[k];
    if (s.users.types == UserTypes::hotspot) {
      const Hotspot& h = s.users.hotspots[k];
      std::snprintf(buf, sizeof buf, "hotspot %d", k);
      pt.name = buf;
      std::snprintf(buf, sizeof buf, "the users of hotspot %d (centre x %g m, y %g m; share %g)", k,
                    h.center_x, h.center_y, h.share);
    } else {
      std::snprintf(buf, sizeof buf, "bin %d", k);
      pt.name = buf;
      std::snprintf(buf, sizeof buf, "the users with x in [%g, %g) m (share %g)",
                    std::max(part.edges[k], s.geometry.x_min),
                    std::min(part.edges[k + 1], s.geometry.x_max), part.mass[k]);
    }
    pt.users = buf;
  }
}

}  // namespace

Scenario coarser_grid(const Scenario& s) {
  Scenario c = s;
  c.mfg.dx = 2.0 * s.mfg.dx;
  // The step doubles with the cell (the same CFL numbers) where the coarse table still has
  // levels at the fine table's times.
  const long steps = std::lround(s.horizon / s.mfg.dt);
  if (steps % (2L * s.mfg.table_every) == 0) c.mfg.dt = 2.0 * s.mfg.dt;
  c.mfg.coarse_grids = s.mfg.coarse_grids - 1;
  c.mfg.tolerance = std::max(s.mfg.tolerance, kCoarseTolerance);
  return c;
}

void mark_non_finite_diverged(PolicyTable& t, int threads) {
  if (t.report.status == SolveStatus::diverged) return;
  for (const std::string& problem : check(t, threads)) {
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

  // Grid continuation: the scenario on cells twice as large first (itself continued from a
  // coarser one while mfg.coarse_grids allows), and its velocity is this grid's starting guess.
  // The coarse solve costs about a quarter of a fine one per iteration in the plane, and starts
  // the fine iteration within the discretisation error instead of at v = 0.
  const bool continued = s.mfg.coarse_grids > 0 && options.initial_policy == nullptr;
  SolveOptions here = options;
  PolicyTable coarse;
  if (continued) {
    const Scenario c = coarser_grid(s);
    SolveOptions co = options;
    co.anderson_stride = 0;  // each grid's own stride (its history within the same budget)
    coarse = velocity_only(solve_mfg(c, co));
    if (coarse.report.interrupted) return coarse;
    if (coarse.report.status == SolveStatus::converged) here.initial_policy = &coarse;
  }
  const Grid g = make_grid(s);
  if (options.on_grid) options.on_grid(g.dx());
  // Rbar on the grid: the expected rate averaged over users, LOS, shadowing and fading.
  const auto t0 = std::chrono::steady_clock::now();
  const UserAveragedRate rbar(s);
  const bool typed = s.users.types != UserTypes::one;
  std::vector<double> rate(g.cells());
  std::vector<TypeRate> type_rates;  // users.types: each type's R-bar_k and mass
  if (typed) {
    type_rates = type_rates_on_grid(s, g, options.threads);
  } else if (g.dims == 1) {
    for (int i = 0; i < g.cells(); ++i) {
      const double z[2] = {g.space[0].at(i), 0.0};
      rate[i] = rbar(z);
    }
  } else {
    // Each hotspot's average depends on the distance q to its centre alone: each distinct q of the
    // cell centres is evaluated once (on a square grid about the centre, 8 cells share one), split
    // over the solver's threads. A user map adds one term per map cell at every grid cell.
    const int ny = g.space[1].size;
    std::vector<std::pair<double, int>> by_q(g.cells());
    std::vector<double> distinct, value;
    Workers team(std::max(1, options.threads));
    for (int h = 0; h < rbar.hotspots(); ++h) {
      const Hotspot& spot = rbar.hotspot(h);
      for (int i = 0; i < g.cells(); ++i)
        by_q[i] = {std::hypot(g.space[0].at(i / ny) - spot.center_x,
                              g.space[1].at(i % ny) - spot.center_y),
                   i};
      std::sort(by_q.begin(), by_q.end());
      distinct.clear();
      for (const auto& [q, i] : by_q)
        if (distinct.empty() || q != distinct.back()) distinct.push_back(q);
      value.assign(distinct.size(), 0.0);
      team.range(static_cast<int>(distinct.size()), [&](int b, int e, int) {
        for (int k = b; k < e; ++k) value[k] = rbar.hotspot_at_distance(h, distinct[k]);
      });
      size_t k = 0;
      for (const auto& [q, i] : by_q) {
        if (q != distinct[k]) ++k;
        rate[i] += spot.share * value[k];
      }
    }
    if (rbar.has_map())
      team.range(g.cells(), [&](int b, int e, int) {
        for (int i = b; i < e; ++i)
          rate[i] += rbar.map_at(g.space[0].at(i / ny), g.space[1].at(i % ny));
      });
  }
  const double rate_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  PolicyTable t =
      typed ? solve_mfg_on_grid(s, g, type_rates, here) : solve_mfg_on_grid(s, g, rate, here);
  if (t.report.interrupted) return t;
  if (typed) describe_types(s, t);
  const EnergyFloor floor = energy_floor(s);  // stored beside R-bar (docs/model.md section 13)
  t.rate_best = floor.rate_best;
  t.energy_floor = floor.energy_floor;
  t.hover_floor = floor.hover_floor;
  t.loiter_rate_best = floor.loiter_rate_best;
  t.loiter_floor = floor.loiter_floor;
  t.report.profile.add("rate", rate_seconds);
  t.report.seconds += rate_seconds;
  if (continued) {
    const SolveReport& c = coarse.report;
    char what[200];
    std::snprintf(what, sizeof what,
                  "grid continuation: the solve at dx = %g m (%s in %d iterations, %.1f s)",
                  coarse.space[0].step, to_string(c.status), c.iterations, c.seconds);
    t.report.initial_guess =
        std::string(what) + (here.initial_policy
                                 ? ", its v sampled on this grid; its start: " + c.initial_guess
                                 : ", not used: v = 0");
    t.report.profile.add("coarse grids", c.seconds, c.iterations);
    t.report.seconds += c.seconds;
  }
  mark_non_finite_diverged(t, std::max(1, options.threads));
  return t;
}

}  // namespace mfswarm
