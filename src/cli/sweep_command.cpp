// mfswarm sweep: one config key over a list of values, or a grid of keys, crossed with named
// variants; every point is solved and simulated, and lands in its own file of the sweep folder
// (io/sweep_store.hpp), written atomically, so an interrupted sweep (Ctrl-C, a kill, a full disk)
// keeps every finished point and re-running the same command skips them. Under MPI, rank 0 hands
// the points out one at a time to the threads of every rank as they finish (ranks.hpp); each rank
// writes the points it computes.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <mutex>
#include <thread>

#include "cli/common.hpp"
#include "cli/failure.hpp"
#include "cli/interrupt.hpp"
#include "cli/memory_check.hpp"
#include "cli/ranks.hpp"
#include "cli/sweep_axes.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/sweep_store.hpp"
#include "mfswarm/study/pipeline.hpp"
#include "mfswarm/study/sweep_grid.hpp"
#include "mfswarm/study/sweep_point.hpp"
#include "mfswarm/study/sweep_spec.hpp"

namespace mfswarm::cli {
using study::describe_solve;
using study::evaluate_point;
using study::expand;
using study::PointResult;
using study::PointStorage;
using study::save_point;
using study::sweep_grid;
using study::SweepPoint;
using study::SweepSpec;

namespace {

struct SweepOptions {
  CommonOptions common;
  SweepAxesOptions axes;
  int jobs = 0;
  bool keep_policies = false;
  bool extend = false;
};

// --extend: keeps every complete point of the earlier sweep in `out` that the new sweep has too,
// under its new name (names carry the point's position), and removes the others. A point is the
// same when its variant and its effective config are; matched points are always run again, since
// they depend on their reference point and search. Returns the number of points kept.
int extend_output(const std::string& out, const io::SweepIdentity& id,
                  const std::vector<SweepPoint>& points, bool quiet) {
  if (ranks::size() > 1)
    throw InputError("--extend",
                     "extend the sweep in one process (without mpirun) first; the extended sweep "
                     "then resumes under MPI");
  std::vector<io::StoredPoint> stored = io::stored_points(out, id.config_yaml);
  std::vector<bool> used(stored.size(), false);
  std::vector<std::pair<std::string, std::string>> keep;
  int removed = 0;
  for (const io::StoredPoint& f : stored) removed += f.sweep_yaml != id.sweep_yaml ? 1 : 0;
  for (const SweepPoint& p : points) {
    if (p.match) continue;
    const std::string config = dump_yaml(p.scenario);
    for (size_t i = 0; i < stored.size(); ++i) {
      const io::StoredPoint& f = stored[i];
      if (used[i] || !f.complete || f.matched || f.variant != p.variant ||
          !same_config(f.config_yaml, config))
        continue;
      used[i] = true;
      if (f.sweep_yaml != id.sweep_yaml) {
        keep.emplace_back(f.name, p.name);
        --removed;
      }
      break;
    }
  }
  io::extend_points(out, id, keep);
  if (!quiet && ranks::rank() == 0)
    std::cerr << "sweep: --extend kept " << keep.size() << " points of the earlier sweep"
              << (removed > 0 ? ", removed " + std::to_string(removed) + " it no longer has" : "")
              << "\n";
  return static_cast<int>(keep.size());
}

// The memory of the points not yet complete: which do not fit alone (skipped, and the sweep refused
// when that is all of them) and how many of the rest fit at once. A point solves on one thread;
// a matched one keeps its search's tables (cli/tune.hpp).
SweepFit fit_in_memory(const std::vector<SweepPoint>& points,
                       const std::vector<std::string>& complete, int threads, int jobs) {
  std::vector<Scenario> scenarios;
  std::vector<Work> works;
  std::vector<int> index;
  for (size_t i = 0; i < points.size(); ++i) {
    if (std::binary_search(complete.begin(), complete.end(), points[i].name)) continue;
    const SweepPoint& p = points[i];
    scenarios.push_back(p.scenario);
    works.push_back({.simulate = true,
                     .sim_threads = threads,
                     .searches = p.match ? p.match->request.max_evaluations : 0});
    index.push_back(static_cast<int>(i));
  }
  SweepFit f = fit_sweep(scenarios, works, jobs > 0 ? jobs : threads);
  for (int& k : f.skipped) k = index[static_cast<size_t>(k)];
  if (!scenarios.empty() && f.skipped.size() == scenarios.size())
    throw InputError("memory", "no point of the sweep fits; the first, " +
                                   points[static_cast<size_t>(f.skipped[0])].name + ": " +
                                   f.reasons[0]);
  return f;
}

int run_sweep(const SweepOptions& o) {
  // Every rank loads and checks the same input; they agree before any work (ranks.hpp).
  Scenario base;
  SweepSpec spec;
  std::vector<SweepPoint> points;
  io::SweepIdentity id;
  io::SweepGrid grid;
  std::vector<std::string> complete;
  SweepFit fit;
  const std::string& out = o.common.output;
  io::OutputLock lock;  // held until the index is final: a second sweep into `out` is refused
  ranks::agree_on_setup(
      [&] {
        load_sweep(o.common, o.axes, base, spec);
        points = expand(spec, base);
        check_writable(out, "-o");
        lock = lock_output(out, "-o", "mfswarm sweep");
        id = {dump_yaml(base), spec.yaml(), spec.sweep_key()};
        grid = sweep_grid(spec, points);
        io::check_sweep_output(out, id, o.extend);
        if (o.extend) extend_output(out, id, points, o.common.quiet);
        complete = io::complete_points(out, id);
        fit = fit_in_memory(points, complete, thread_count(o.common), o.jobs);
      },
      describe_failure);
  std::vector<std::string> not_run;  // for memory
  for (int i : fit.skipped) not_run.push_back(points[static_cast<size_t>(i)].name);

  std::vector<std::string> names;
  for (const SweepPoint& p : points) names.push_back(p.name);
  std::vector<int> pending;
  for (size_t i = 0; i < points.size(); ++i)
    if (!std::binary_search(complete.begin(), complete.end(), points[i].name) &&
        !std::binary_search(fit.skipped.begin(), fit.skipped.end(), static_cast<int>(i)))
      pending.push_back(static_cast<int>(i));
  const int skipped = static_cast<int>(points.size() - pending.size() - not_run.size());

  const bool root = ranks::rank() == 0;
  const bool verbose = !o.common.quiet && root;
  const bool progress = show_progress(o.common);
  const int threads = thread_count(o.common);
  // Points run in parallel; each point's Monte Carlo gets the cores its job leaves free.
  const int jobs =
      std::max(1, std::min({o.jobs > 0 ? o.jobs : threads, fit.jobs,
                            static_cast<int>(pending.size() + ranks::size() - 1) / ranks::size()}));
  const int sim_threads = std::max(1, threads / jobs);
  const io::Provenance prov{id.config_yaml, "mfswarm sweep"};
  const PointStorage store{{base.output.compression, base.output.per_replication}, o.keep_policies};
  if (root) {  // claims the output: a different sweep into it is refused from now on
    io::remove_stale_temporaries(out);
    io::write_sweep_index(out, id, prov, names, complete, grid, not_run);
  }
  if (verbose)
    std::cerr << "sweep: " << points.size() << " points (" << skipped << " already complete), "
              << jobs << " at a time" << (ranks::size() > 1 ? " on each of " : "")
              << (ranks::size() > 1 ? std::to_string(ranks::size()) + " ranks" : "") << " -> "
              << out << " (points in " << io::points_folder(out) << ")\n";
  if (verbose && !fit.largest.terms.empty())
    std::cerr << memory_line(fit.largest, fit.limit) << " for its largest point\n";

  const SigintGuard guard;
  std::atomic<bool>& interrupted = interrupt_flag();
  std::mutex mutex;  // guards `failure` and the output lines
  std::atomic<int> finished{0};
  std::exception_ptr failure;
  ranks::PointQueue queue(pending);
  const std::string who = ranks::size() > 1 ? "rank " + std::to_string(ranks::rank()) + ": " : "";
  auto worker = [&] {
    for (int i = queue.next(); i >= 0 && !interrupted.load(); i = queue.next()) {
      try {
        const SweepPoint& p = points[static_cast<size_t>(i)];
        PointResult r;
        if (!evaluate_point(
                p, sim_threads, &interrupted,
                [&](const std::string& w) {
                  std::lock_guard<std::mutex> lock(mutex);
                  std::cerr << "warning: " << p.name << ": " << w << "\n";
                },
                r))
          break;
        save_point(out, id, prov, r, store);
        const int n = ++finished;
        std::lock_guard<std::mutex> lock(mutex);
        if (progress || !o.common.quiet)
          std::cerr << who << "[" << n << " new, " << skipped << " before, of " << points.size()
                    << "] " << p.name << ": " << describe_solve(r.policy) << "; run "
                    << r.run.seconds << " s\n";
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        queue.stop();  // no more points, here or (through rank 0) anywhere
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();

  // The index lists every point complete so far, before waiting for the other ranks (which a
  // killed rank would make wait forever), and again once all are done.
  if (root)
    io::write_sweep_index(out, id, prov, names, io::complete_points(out, id), grid, not_run);
  queue.finish();
  const int status = ranks::max_over_ranks(failure              ? kFailure
                                           : interrupted.load() ? kInterrupted
                                                                : kOk);
  std::vector<std::string> now;
  if (root) {
    now = io::complete_points(out, id);
    io::write_sweep_index(out, id, prov, names, now, grid, not_run);
  }

  if (failure) std::rethrow_exception(failure);
  if (status == kInterrupted || status == kFailure) {
    if (root)
      std::cerr << "sweep: " << (status == kInterrupted ? "interrupted" : "stopped by a failure")
                << "; " << now.size() << " of " << points.size() << " points are complete in "
                << out << "; run the same command to resume\n";
    return status == kInterrupted ? kInterrupted : kFailure;
  }
  if (!not_run.empty()) {  // the others ran: exit 0, and the index lists these as not run
    if (root)
      for (size_t k = 0; k < not_run.size(); ++k)
        std::cerr << "sweep: not run for memory: " << not_run[k] << ": " << fit.reasons[k] << "\n";
    if (root)
      std::cerr << "sweep: " << now.size() << " of " << points.size() << " points complete in "
                << out << "; " << not_run.size() << " not run for memory (index: not_run_memory)\n";
    return kOk;
  }
  if (verbose) std::cerr << "sweep: all " << points.size() << " points complete in " << out << "\n";
  return kOk;
}

}  // namespace

void register_sweep(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<SweepOptions>();
  CLI::App* cmd =
      app.add_subcommand("sweep", "Solve and simulate every point of a parameter sweep");
  add_common_options(*cmd, opts->common,
                     "Sweep index (HDF5); the points go to one file each in <name>.points/");
  add_sweep_axes_options(*cmd, opts->axes);
  cmd->add_flag("--extend", opts->extend,
                "Run a changed sweep into an existing output of the same base config: keep its "
                "points that are unchanged (same variant and config), remove the others");
  cmd->add_option("--jobs", opts->jobs, "Points run at the same time; 0 = one per thread")
      ->check(CLI::Range(0, 256));
  cmd->add_flag("--keep-policies", opts->keep_policies,
                "Store every point's full policy table (by default only its density overview)");
  cmd->footer(
      "Examples:\n"
      "  mfswarm sweep --config configs/paper.yaml --key mfg.gamma --values 0.1,1,10 \\\n"
      "      --variant mf --variant baseline:costs.w_e=0 -o gamma.h5\n"
      "  mfswarm sweep --config configs/quick.yaml --key mfg.gamma --values 1,10 \\\n"
      "      --key channel.scenario --values umi_av,uma_av -o grid.h5\n"
      "  mfswarm sweep --config configs/study_paper.yaml -o out/paper/study.h5\n"
      "  mpirun -n 4 mfswarm sweep --config configs/study_paper.yaml -o out/paper/study.h5\n"
      "Each point is a file in <output without .h5>.points/, indexed by the output file.\n"
      "Re-running the same command resumes: complete points are kept. Ctrl-C stops cleanly.\n"
      "While a sweep writes an output (it locks <output>.lock), another is refused: exit 2.\n"
      "After adding points or variants to a sweep, --extend keeps the points that did not change.\n"
      "A point whose estimated memory exceeds the limit is not run: it is listed at the end and\n"
      "in the index's not_run_memory (exit 2 only when no point fits).");
  cmd->callback([opts, &exit_code] { exit_code = run_sweep(*opts); });
}

}  // namespace mfswarm::cli
