// `mfswarm run`: solve, then simulate, in one command. The run file embeds the policy in its
// group `policy` (so `mfswarm simulate --policy run.h5` can reuse it); with --keep-policy FILE
// the policy goes to its own file instead.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/common.hpp"
#include "cli/interrupt.hpp"
#include "cli/pipeline.hpp"
#include "cli/progress.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/run_file.hpp"
#include "mfswarm/sim/simulate.hpp"

namespace mfswarm::cli {
namespace {

struct RunOptions {
  CommonOptions common;
  std::string keep_policy;  // --keep-policy FILE
};

int run_run(const RunOptions& o) {
  const Scenario s = load_scenario(o.common);
  check_writable(o.common.output, "-o");
  if (!o.keep_policy.empty()) check_writable(o.keep_policy, "--keep-policy");
  const std::string yaml = dump_yaml(s);
  const SigintGuard guard;

  PolicyTable policy;
  {
    Progress progress(show_progress(o.common), "solve");
    std::string warning;
    policy = solve_checked(
        s,
        [&](int it, double rm, double rv) {
          char buf[128];
          std::snprintf(buf, sizeof buf, "iteration %d  residual m %.2e  v %.2e", it, rm, rv);
          progress.text(buf);
        },
        [&](const std::string& w) { warning = w; });
    progress.finish();
    if (!warning.empty()) std::cerr << "warning: " << warning << '\n';
  }
  if (!o.common.quiet) std::cout << "solve: " << describe_solve(policy) << '\n';
  if (interrupt_flag().load()) {
    std::cerr << "run: interrupted; nothing was written\n";
    return kInterrupted;
  }

  RunResult run;
  {
    Progress progress(show_progress(o.common), "simulate");
    SimOptions so;
    so.threads = thread_count(o.common);
    so.progress = [&](int done, int total) { progress.bar(done, total); };
    so.stop = &interrupt_flag();
    run = simulate(s, &policy, so);
    progress.finish();
  }
  if (interrupt_flag().load()) {
    std::cerr << "run: interrupted; nothing was written\n";
    return kInterrupted;
  }

  const io::StorageOptions store{s.output.compression, s.output.per_replication};
  if (!o.keep_policy.empty())
    io::save_policy_file(o.keep_policy, policy, {yaml, "mfswarm run"}, s.output.compression);
  io::save_run_file(o.common.output, run, {yaml, "mfswarm run"},
                    o.keep_policy.empty() ? &policy : nullptr, store);
  if (!o.common.quiet) {
    std::cout << "simulate: " << run.replications << " replications of " << run.num_uavs
              << " UAVs in " << run.seconds << " s -> " << o.common.output << '\n';
    for (const Summary& m : run.summaries) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "  %-32s %.6g +- %.2g %s", m.name.c_str(), m.mean, m.ci95,
                    m.units.c_str());
      std::cout << buf << '\n';
    }
  }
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
