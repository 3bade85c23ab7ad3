// `mfswarm nash`: the ε-Nash gap of a policy table at finite N (study/nash.hpp): for each swarm
// size, one UAV's best response while the others fly the table, its mean-field gap and its
// Monte Carlo gain with common random numbers -> nash.h5.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/common.hpp"
#include "cli/failure.hpp"
#include "cli/interrupt.hpp"
#include "cli/memory_check.hpp"
#include "cli/progress.hpp"
#include "cli/ranks.hpp"
#include "cli/terminal_steps.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/nash_file.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/policy_match.hpp"
#include "mfswarm/study/nash.hpp"
#include "mfswarm/study/nash_request.hpp"
#include "mfswarm/study/nash_table.hpp"
#include "mfswarm/study/pipeline.hpp"
#include "mfswarm/study/policy_fit.hpp"
#include "mfswarm/study/value_list.hpp"

namespace mfswarm::cli {
namespace {

struct NashCliOptions {
  CommonOptions common;
  std::string policy;              // --policy FILE; empty: solve the scenario first
  std::string deviation;           // --deviation FILE; empty: the best response
  std::vector<std::string> sizes;  // --sizes
  int replications = 0;            // --replications; 0: sim.replications
  long long uav_runs = 0;          // --uav-runs; 0: --replications per size
  int deviators = 0;               // --deviators; 0: min(N, 16)
};

std::vector<int> parse_sizes(const std::vector<std::string>& items) {
  return study::nash_sizes(study::parse_numbers("--sizes", items), "--sizes");
}

void print_summary(const study::NashResult& r, const std::string& path) {
  std::printf("nash: %zu size%s in %.1f s -> %s\n", r.sizes.size(), r.sizes.size() == 1 ? "" : "s",
              r.seconds, path.c_str());
  std::printf("  mean-field gap at N -> infinity (the numerics' floor): %.4g cost*s\n",
              r.gap_floor_mf);
  std::printf("  %8s %12s %12s %12s %12s %10s\n", "N", "J table", "gap MF", "gain MC", "+-95%",
              "|dv| max");
  for (const study::NashSize& z : r.sizes)
    std::printf("  %8d %12.6g %12.4g %12.4g %12.2g %10.3g\n", z.num_uavs, z.cost_table_mf, z.gap_mf,
                z.gain.mean, z.gain.ci95, z.max_deviation);
  auto fit = [](const char* what, const study::PowerFit& f) {
    if (f.points < 2)
      std::printf("  %s: fewer than 2 resolved sizes, no slope\n", what);
    else
      std::printf("  %s: ε ~ N^(%.3f +- %.3f) over %d sizes\n", what, f.slope, f.slope_ci95,
                  f.points);
  };
  fit("mean-field gap", r.fit_mf);
  fit("Monte Carlo gain", r.fit_mc);
}

int run_nash(const NashCliOptions& o) {
  Scenario s;
  std::vector<int> sizes;
  std::optional<PolicyTable> policy, deviation;
  std::string warning;
  io::OutputLock lock;
  ranks::agree_on_setup(
      [&] {
        s = load_scenario(o.common);
        sizes = parse_sizes(o.sizes);
        study::NashOptions request;
        request.replications = o.replications;
        request.uav_runs = o.uav_runs;
        study::check_nash_request(s, request, o.common.config);
        check_writable(o.common.output, "-o");
        lock = lock_output(o.common.output, "-o", "mfswarm nash");
        if (!o.policy.empty()) {
          policy = io::load_policy_file(o.policy);
          warning = study::check_policy_fits(*policy, s, o.policy, o.common.config);
        }
        const study::NashMemory need = study::nash_memory(s, sizes, thread_count(o.common),
                                                          policy ? resident_bytes(*policy) : 0.0);
        check_memory(need.largest, need.work, o.common.quiet || ranks::rank() != 0);
        if (!o.deviation.empty()) {
          deviation = io::load_policy_file(o.deviation);
          io::check_policy_dims(deviation->dims, s.geometry.dims, o.deviation,
                                o.common.config.empty() ? "defaults and --set" : o.common.config);
        }
      },
      describe_failure);
  const bool root = ranks::rank() == 0;
  if (!warning.empty() && root) std::cerr << "nash: warning: " << warning << "\n";
  const SigintGuard guard;
  if (!policy) {  // every rank solves (deterministic), as `run` does
    CommonOptions solve_options = o.common;
    solve_options.quiet = o.common.quiet || !root;
    policy = solve_with_progress(s, solve_options);
    if (ranks::max_over_ranks(policy->report.interrupted ? kInterrupted : kOk) != kOk) {
      if (root) std::cerr << "nash: interrupted during the solve; nothing was written\n";
      return kInterrupted;
    }
    if (!solve_options.quiet) std::cout << "solve: " << study::describe_solve(*policy) << '\n';
  }
  study::NashOptions no;
  no.sizes = sizes;
  no.replications = o.replications;
  no.deviators = o.deviators;
  no.deviation = deviation ? &*deviation : nullptr;
  no.threads = thread_count(o.common);
  no.uav_runs = o.uav_runs;
  no.block = ranks::replication_block;
  no.stop = &interrupt_flag();
  Progress progress(show_progress(o.common) && root, "nash");
  no.progress = [&](int size, int done, int total) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "N = %d: replication %d of %d", sizes[size], done, total);
    progress.text(buf);
  };
  study::NashResult result;
  const bool complete = study::nash_gap(s, *policy, no, result);
  progress.finish();
  const bool interrupted =
      ranks::max_over_ranks(complete && !interrupt_flag().load() ? kOk : kInterrupted) != kOk;
  if (interrupted) {  // keep the sizes that every rank finished
    const int done = -ranks::max_over_ranks(-static_cast<int>(result.sizes.size()));
    result.sizes.resize(static_cast<size_t>(done));
    if (done == 0) {
      if (root)
        std::cerr << "nash: interrupted before the first size was done; nothing was written\n";
      return kInterrupted;
    }
  }
  if (ranks::size() > 1) {
    for (study::NashSize& z : result.sizes) {
      int first = 0, count = 0;
      ranks::replication_block(z.replications, first, count);
      ranks::gather_rows(z.rows, z.replications, study::kNashRowWidth, first, count);
    }
    if (root) study::nash_statistics(result);
  }
  if (!root) return interrupted ? kInterrupted : kOk;
  io::NashTable table = study::nash_table(result);
  table.requested.assign(sizes.begin(), sizes.end());
  io::save_nash_file(o.common.output, table, {dump_yaml(s), "mfswarm nash", warning});
  if (interrupted) {
    std::cerr << "nash: interrupted; the " << result.sizes.size() << " of " << sizes.size()
              << " sizes done are in " << o.common.output << " (complete = 0)\n";
    return kInterrupted;
  }
  if (!o.common.quiet) print_summary(result, o.common.output);
  return kOk;
}

}  // namespace

void register_nash(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<NashCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "nash", "Estimate the ε-Nash gap of the policy table at finite swarm sizes (HDF5)");
  add_common_options(*cmd, opts->common, "Nash file to write (HDF5), e.g. nash.h5");
  cmd->add_option("--policy", opts->policy,
                  "Policy file from `mfswarm solve` for this scenario; omitted: solve it first");
  cmd->add_option("--sizes", opts->sizes,
                  "Swarm sizes N, a list 10,100,1000 or a range start:stop:step")
      ->required()
      ->delimiter(',');
  cmd->add_option("--deviation", opts->deviation,
                  "Policy file the deviators fly instead of the best response (any table of the "
                  "same dims, e.g. one solved for another gamma): its gain is a lower bound of ε");
  cmd->add_option("--replications", opts->replications,
                  "Replications per size (default: sim.replications)")
      ->check(CLI::Range(0, 100000000));
  cmd->add_option("--uav-runs", opts->uav_runs,
                  "UAV-runs per size: ceil(K / N) replications of size N (at least 2), instead of "
                  "--replications")
      ->check(CLI::Range(0LL, 1000000000000LL));
  cmd->add_option("--deviators", opts->deviators,
                  "Deviating UAVs per replication (default: min(N, 16))")
      ->check(CLI::Range(0, 1000000));
  cmd->footer(
      "Examples:\n"
      "  mfswarm nash --config configs/paper_gust.yaml --sizes 10,100,1000 -o nash.h5\n"
      "  mfswarm nash --config configs/quick.yaml --policy policy.h5 --sizes 4,16,64 \\\n"
      "      --replications 400 -o nash.h5\n"
      "For each N: one UAV's best response over controls of its own (t, z) while the N - 1 others\n"
      "fly the table (one backward HJB sweep with the others' weight (N - 1)/N), its mean-field\n"
      "gap, and its Monte Carlo gain with common random numbers (docs/model.md section 9).\n"
      "Needs sim.control: table and wind.common_share: 0. Ctrl-C stops within a step of the\n"
      "running replications and writes the sizes done (the root attribute complete = 0), exit\n"
      "130; during the solve it stops after the running iteration and writes nothing.");
  cmd->callback([opts, &exit_code] { exit_code = run_nash(*opts); });
}

}  // namespace mfswarm::cli
