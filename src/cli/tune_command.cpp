// `mfswarm tune`: the value of one config key (e.g. mfg.gamma) at which the mean-field prediction
// of a reliability metric meets a target, found by bracketing and Brent's method on a log scale
// (study/tune.hpp); the chosen value is then verified by simulation. The output file holds the
// chosen value, its policy, the verifying run and the search history; it is written atomically,
// and not at all when the target cannot be met (exit code 4).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/common.hpp"
#include "cli/failure.hpp"
#include "cli/interrupt.hpp"
#include "cli/memory_check.hpp"
#include "cli/ranks.hpp"
#include "cli/terminal_steps.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/io/atomic.hpp"
#include "mfswarm/study/pipeline.hpp"
#include "mfswarm/study/tune.hpp"
#include "mfswarm/study/value_list.hpp"

namespace mfswarm::cli {
using study::check_tune_request;
using study::describe_miss;
using study::g6;
using study::parse_metric;
using study::parse_number;
using study::tune;
using study::TuneOutcome;
using study::TuneRequest;
using study::TuneStep;

namespace {

struct TuneOptions {
  CommonOptions common;
  std::string key, range, target;
  double threshold = 0.2;
  double tolerance = 1e-4;
  int max_evaluations = 40;
};

// --range lo:hi and --target metric=value into the request.
TuneRequest parse_request(const TuneOptions& o) {
  TuneRequest r;
  r.key = o.key;
  const size_t colon = o.range.find(':');
  if (colon == std::string::npos || o.range.find(':', colon + 1) != std::string::npos)
    throw InputError("--range", "'" + o.range + "' is not lo:hi, e.g. --range 0.01:1000");
  r.lo = parse_number("--range", o.range.substr(0, colon));
  r.hi = parse_number("--range", o.range.substr(colon + 1));
  const size_t eq = o.target.find('=');
  if (eq == std::string::npos)
    throw InputError("--target", "'" + o.target +
                                     "' is not metric=value, e.g. --target "
                                     "time_avg_collision_fraction=0.15");
  r.metric.metric = parse_metric("--target", o.target.substr(0, eq));
  r.target = parse_number("--target", o.target.substr(eq + 1));
  r.metric.threshold = o.threshold;
  r.tolerance = o.tolerance;
  r.max_evaluations = o.max_evaluations;
  return r;
}

int run_tune(const TuneOptions& o) {
  // Every input is checked before any work (on every rank of an MPI job, which agree on it).
  Scenario base;
  TuneRequest r;
  io::OutputLock lock;
  ranks::agree_on_setup(
      [&] {
        base = load_scenario(o.common);
        r = parse_request(o);
        check_writable(o.common.output, "-o");
        lock = lock_output(o.common.output, "-o", "mfswarm tune");
        check_tune_request(base, r);
        // The search solves on one thread and keeps every evaluation's velocity (cli/tune.hpp).
        check_memory(base,
                     {.simulate = true,
                      .sim_threads = thread_count(o.common),
                      .searches = r.max_evaluations},
                     o.common.quiet || ranks::rank() != 0);
      },
      describe_failure);
  // Under MPI every rank searches (deterministic, so all find the same value), then the ranks
  // share the verifying run's replications and rank 0 writes the file.
  const bool root = ranks::rank() == 0;
  const bool verbose = !o.common.quiet && root;
  const std::string metric = to_string(r.metric.metric);
  const SigintGuard guard;

  TuneOutcome t;
  bool stopped = false;
  try {
    t = tune(
        base, r,
        [root](const std::string& w) {
          if (root) std::cerr << "warning: " << w << '\n';
        },
        [&](const TuneStep& s) {
          if (verbose)
            std::cerr << "tune: " << r.key << " = " << g6(s.value) << " -> " << metric << " "
                      << g6(s.metric) << " (" << s.iterations << " iterations, " << g6(s.seconds)
                      << " s" << (s.status == SolveStatus::converged ? "" : ", NOT converged")
                      << ")\n";
          if (interrupt_flag().load()) throw study::Stopped();  // between two solves
        },
        &interrupt_flag());  // within a solve
  } catch (const study::Stopped&) {
    stopped = true;
  }
  if (ranks::max_over_ranks(stopped ? kInterrupted : kOk) != kOk) {
    if (root) std::cerr << "tune: interrupted; nothing was written\n";
    return kInterrupted;
  }
  if (t.status != TargetStatus::found) {
    if (root) std::cerr << "error: " << describe_miss(r, t) << "; nothing was written\n";
    return kUnreachable;
  }
  if (verbose)
    std::cout << "tune: " << r.key << " = " << g6(t.value) << " gives the mean-field " << metric
              << " " << g6(t.metric) << " (target " << g6(r.target) << " +- " << g6(r.tolerance)
              << ") after " << t.history.size() << " solves\n";

  // Verification: fly the swarm with the chosen policy.
  RunResult run;
  if (!simulate_with_progress(t.scenario, &t.policy, o.common, run)) {
    if (root) std::cerr << "tune: interrupted; nothing was written\n";
    return kInterrupted;
  }
  if (!root) return kOk;  // rank 0 holds every replication and writes the file
  const study::TuneVerification v = study::verify_tune(r, t, run);
  io::write_file_atomically(o.common.output, [&](h5::File& f) {
    study::write_tune_file(f, r, t, run, v, "mfswarm tune");
  });
  if (verbose) {
    std::cout << "verify: simulated " << metric << " " << g6(v.sim.mean) << " +- " << g6(v.sim.ci95)
              << " (95% CI, " << v.sim.defined << " replications): "
              << (v.agrees ? "the mean-field prediction lies within it"
                           : "the mean-field prediction lies OUTSIDE it")
              << " -> " << o.common.output << '\n';
  }
  return kOk;
}

}  // namespace

void register_tune(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<TuneOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tune", "Find the value of a key (e.g. mfg.gamma) that meets a reliability target");
  add_common_options(*cmd, opts->common,
                     "Output file (HDF5): the chosen value, its policy, the verifying run and "
                     "the search history");
  cmd->add_option("--key", opts->key, "Numeric config key to tune, e.g. mfg.gamma or costs.w_c")
      ->required();
  cmd->add_option("--range", opts->range, "Search range lo:hi, 0 < lo < hi (log scale)")
      ->required();
  cmd->add_option("--target", opts->target,
                  "metric=value with metric time_avg_collision_fraction, "
                  "final_collision_fraction or time_below [s]")
      ->required();
  cmd->add_option("--threshold", opts->threshold,
                  "Collision-fraction threshold of time_below (default 0.2)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--tolerance", opts->tolerance,
                  "Accepted |MF metric - target| (default 1e-4, in the metric's units)");
  cmd->add_option("--max-evaluations", opts->max_evaluations,
                  "Solves the search may spend (default 40)")
      ->check(CLI::Range(2, 1000));
  cmd->footer(
      "Example:\n"
      "  mfswarm tune --config configs/paper_gust.yaml --key mfg.gamma --range 0.01:1000 \\\n"
      "      --target time_avg_collision_fraction=0.19 -o tuned.h5\n"
      "The search judges on the mean-field prediction, then simulates the chosen value.\n"
      "Exit codes: 0 written, 2 bad input, 3 a solve diverged, 4 the target cannot be met in\n"
      "the range (the closest achievable value is printed), 130 interrupted; nothing is\n"
      "written unless 0.");
  cmd->callback([opts, &exit_code] { exit_code = run_tune(*opts); });
}

}  // namespace mfswarm::cli
