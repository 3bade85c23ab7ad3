#include "cli/terminal_steps.hpp"

#include <cstdint>
#include <cstdio>
#include <iostream>

#include "cli/interrupt.hpp"
#include "cli/progress.hpp"
#include "cli/ranks.hpp"
#include "mfswarm/sim/simulate.hpp"
#include "mfswarm/study/pipeline.hpp"

namespace mfswarm::cli {
using study::solve_with_options;

PolicyTable solve_with_progress(const Scenario& s, const CommonOptions& o) {
  Progress progress(show_progress(o), "solve");
  std::string warning;
  SolveOptions options;
  std::string grid;  // with mfg.coarse_grids, which grid is iterating
  if (s.mfg.coarse_grids > 0)
    options.on_grid = [&](double dx) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "dx %g m: ", dx);
      grid = buf;
    };
  options.stop = &interrupt_flag();  // set by Ctrl-C while a command's SigintGuard lives
  options.progress = [&](int iteration, double rm, double rv) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "iteration %d  residual m %.2e  v %.2e  (tolerance %.1e)",
                  iteration, rm, rv, s.mfg.tolerance);
    progress.text(grid + buf);
  };
  PolicyTable table = solve_with_options(
      s, options, [&](const std::string& w) { warning = w; }, thread_count(o));
  progress.finish();
  if (!warning.empty()) std::cerr << "warning: " << warning << '\n';
  return table;
}

bool simulate_with_progress(const Scenario& s, const PolicyTable* policy, const CommonOptions& o,
                            RunResult& run) {
  Progress progress(show_progress(o) && ranks::rank() == 0, "simulate",
                    !o.quiet && ranks::rank() == 0);
  SimOptions so;
  so.threads = thread_count(o);
  so.progress = [&](const SimProgress& pr) { progress.simulation(pr); };
  int first = 0, count = 0;  // this rank's block of replications (all of them on one rank)
  ranks::replication_block(s.sim.replications, first, count);
  if (ranks::size() > 1) {
    so.first_replication = first;
    so.replication_count = count;
  }
  {
    const SigintGuard guard;  // Ctrl-C sets interrupt_flag(); the simulator stops early
    so.stop = &interrupt_flag();
    run = simulate(s, policy, so);
  }
  progress.finish();
  if (ranks::max_over_ranks(interrupt_flag().load() ? kInterrupted : kOk) != kOk) return false;
  if (ranks::size() > 1) {  // rank 0 gathers every block; the statistics are those of one rank
    ranks::gather_replications(run, first, count);
    if (ranks::rank() == 0) compute_statistics(run);
  }
  return true;
}

void print_run_summary(const Scenario& s, const RunResult& run, const std::string& path) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "simulate: %d replications of %d UAVs over %g s in %.2f s",
                run.replications, run.num_uavs, s.horizon, run.seconds);
  std::cout << buf << " -> " << path << '\n';
  if (!run.collision_engine.empty())
    std::cout << "  collision engine: " << run.collision_engine
              << (s.sim.collision_engine == CollisionEngine::automatic ? " (auto)" : "") << '\n';
  for (const Summary& m : run.summaries) {
    if (m.defined == 0)
      std::snprintf(buf, sizeof buf, "  %-32s undefined in all %d replications", m.name.c_str(),
                    run.replications);
    else
      std::snprintf(buf, sizeof buf, "  %-32s %.6g +- %.2g %s (%d of %d replications)",
                    m.name.c_str(), m.mean, m.ci95, m.units == "1" ? "" : m.units.c_str(),
                    m.defined, run.replications);
    std::cout << buf << '\n';
  }
  // Counters: UAV-steps clamped at the policy table's edge, reflections, non-finite values.
  for (const Counter& c : run.counters) {
    std::int64_t total = 0;
    for (std::int64_t n : c.per_replication) total += n;
    if (total == 0 || c.name == "completed_steps") continue;
    std::snprintf(buf, sizeof buf, "  %-32s %lld over all replications", c.name.c_str(),
                  static_cast<long long>(total));
    std::cout << buf
              << (c.name == "out_of_table"    ? "  (UAV-steps outside the policy table)"
                  : c.name == "cs_unresolved" ? "  (close pairs' repulsion not resolved)"
                  : c.name == "cs_substeps"   ? "  (sub-steps of the close pairs' flow)"
                                              : "")
              << '\n';
  }
}

}  // namespace mfswarm::cli
