// `mfswarm run`: solve, then simulate, in one command. The run file embeds the policy in its
// group `policy` (so `mfswarm simulate --policy run.h5` can reuse it); with --keep-policy FILE
// the policy goes to its own file instead.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "cli/common.hpp"
#include "cli/failure.hpp"
#include "cli/interrupt.hpp"
#include "cli/memory_check.hpp"
#include "cli/ranks.hpp"
#include "cli/terminal_steps.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/run_file.hpp"
#include "mfswarm/study/pipeline.hpp"

namespace mfswarm::cli {
using study::describe_solve;

namespace {

struct RunOptions {
  CommonOptions common;
  std::string keep_policy;  // --keep-policy FILE
};

int run_run(const RunOptions& o) {
  Scenario s;
  io::OutputLock lock, policy_lock;
  ranks::agree_on_setup(
      [&] {
        s = load_scenario(o.common);
        check_writable(o.common.output, "-o");
        if (!o.keep_policy.empty()) check_writable(o.keep_policy, "--keep-policy");
        lock = lock_output(o.common.output, "-o", "mfswarm run");
        if (!o.keep_policy.empty())
          policy_lock = lock_output(o.keep_policy, "--keep-policy", "mfswarm run");
        const int threads = thread_count(o.common);
        check_memory(s, {.simulate = true, .solve_threads = threads, .sim_threads = threads},
                     o.common.quiet || ranks::rank() != 0);
      },
      describe_failure);
  const std::string yaml = dump_yaml(s);
  const bool root = ranks::rank() == 0;
  const SigintGuard guard;

  // Under MPI every rank solves (deterministic, so all hold the same table), then the ranks share
  // the replications.
  CommonOptions solve_options = o.common;
  solve_options.quiet = o.common.quiet || !root;
  const PolicyTable policy = solve_with_progress(s, solve_options);
  if (!solve_options.quiet) std::cout << "solve: " << describe_solve(policy) << '\n';
  if (ranks::max_over_ranks(interrupt_flag().load() ? kInterrupted : kOk) != kOk) {
    if (root) std::cerr << "run: interrupted; nothing was written\n";
    return kInterrupted;
  }
  RunResult run;
  if (!simulate_with_progress(s, &policy, o.common, run)) {
    if (root) std::cerr << "run: interrupted; nothing was written\n";
    return kInterrupted;
  }
  if (!root) return kOk;  // rank 0 holds every replication and writes the files

  const io::StorageOptions store{s.output.compression, s.output.per_replication};
  if (!o.keep_policy.empty())
    io::save_policy_file(o.keep_policy, policy, {yaml, "mfswarm run"}, s.output.compression);
  io::save_run_file(o.common.output, run, {yaml, "mfswarm run"},
                    o.keep_policy.empty() ? &policy : nullptr, store);
  if (!o.common.quiet) print_run_summary(s, run, o.common.output);
  return kOk;
}

}  // namespace

void register_run(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Solve the mean-field game, then simulate, in one go");
  add_common_options(*cmd, opts->common, "Run file to write (HDF5; embeds the policy)");
  cmd->add_option("--keep-policy", opts->keep_policy,
                  "Write the policy to this file instead of embedding it in the run file");
  cmd->footer(
      "Examples:\n"
      "  mfswarm run --config configs/quick.yaml -o run.h5\n"
      "  mfswarm run --config configs/paper_gust.yaml --keep-policy policy.h5 -o run.h5");
  cmd->callback([opts, &exit_code] { exit_code = run_run(*opts); });
}

}  // namespace mfswarm::cli
