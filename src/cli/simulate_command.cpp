// `mfswarm simulate`: config + policy.h5 -> Monte Carlo swarm -> run.h5.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/common.hpp"
#include "cli/failure.hpp"
#include "cli/memory_check.hpp"
#include "cli/ranks.hpp"
#include "cli/terminal_steps.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/run_file.hpp"
#include "mfswarm/study/policy_fit.hpp"

namespace mfswarm::cli {
namespace {

struct SimulateOptions {
  CommonOptions common;
  std::string policy;  // --policy FILE
};

int run_simulate(const SimulateOptions& o) {
  // Every input is checked before any work, on every rank: scenario, output path, policy and its
  // fit.
  Scenario s;
  std::optional<PolicyTable> policy;
  std::string warning;
  io::OutputLock lock;
  ranks::agree_on_setup(
      [&] {
        s = load_scenario(o.common);
        check_writable(o.common.output, "-o");
        lock = lock_output(o.common.output, "-o", "mfswarm simulate");
        study::require_policy(s, !o.policy.empty(), "--policy");
        if (!o.policy.empty()) {
          policy = io::load_policy_file(o.policy, study::flight_fields(s));
          warning = study::check_policy_fits(*policy, s, o.policy, o.common.config);
        }
        check_memory(s,
                     {.solve = false,
                      .simulate = true,
                      .sim_threads = thread_count(o.common),
                      .policy_bytes = policy ? resident_bytes(*policy) : 0.0},
                     o.common.quiet || ranks::rank() != 0);
      },
      describe_failure);
  if (!warning.empty() && ranks::rank() == 0) std::cerr << "simulate: warning: " << warning << "\n";

  RunResult run;
  if (!simulate_with_progress(s, policy ? &*policy : nullptr, o.common, run)) {
    if (ranks::rank() == 0) std::cerr << "simulate: interrupted; nothing was written\n";
    return kInterrupted;
  }
  if (ranks::rank() != 0) return kOk;  // rank 0 holds every replication and writes the file

  io::save_run_file(o.common.output, run, {dump_yaml(s), "mfswarm simulate", warning}, nullptr,
                    {s.output.compression, s.output.per_replication});
  if (!o.common.quiet) print_run_summary(s, run, o.common.output);
  return kOk;
}

}  // namespace

void register_simulate(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Fly R replications of N UAVs with a policy and write the statistics (HDF5)");
  add_common_options(*cmd, opts->common, "Run file to write (HDF5), e.g. run.h5");
  cmd->add_option("--policy", opts->policy,
                  "Policy file from `mfswarm solve` (or a run file of `mfswarm run`); may be "
                  "omitted with sim.control = none or cucker_smale");
  cmd->footer(
      "Examples:\n"
      "  mfswarm simulate --config configs/quick.yaml --policy policy.h5 -o run.h5\n"
      "  mfswarm simulate --config configs/quick.yaml --set sim.control=none -o drift.h5\n"
      "The policy must have been solved for the same scenario (sim.* and output.* may differ; "
      "another geometry.num_uavs or per-UAV bandwidth is flown with a warning, also stored in "
      "the run file's `warnings` attribute).\n"
      "Ctrl-C stops the run cleanly without writing (exit code 130).");
  cmd->callback([opts, &exit_code] { exit_code = run_simulate(*opts); });
}

}  // namespace mfswarm::cli
