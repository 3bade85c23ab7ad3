// `mfswarm solve`: config -> mean-field fixed point -> policy.h5.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "cli/common.hpp"
#include "cli/failure.hpp"
#include "cli/memory_check.hpp"
#include "cli/ranks.hpp"
#include "cli/terminal_steps.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/study/pipeline.hpp"

namespace mfswarm::cli {
using study::describe_solve;

namespace {

int run_solve(const CommonOptions& o) {
  // Every input is checked before any work (on every rank of an MPI job): the scenario, the
  // output path, then whether the solve fits in memory.
  Scenario s;
  io::OutputLock lock;
  ranks::agree_on_setup(
      [&] {
        s = load_scenario(o);
        check_writable(o.output, "-o");
        lock = lock_output(o.output, "-o", "mfswarm solve");
        check_memory(s, {.solve_threads = thread_count(o)}, o.quiet || ranks::rank() != 0);
      },
      describe_failure);
  if (ranks::rank() != 0) return kOk;  // one solve is not split: rank 0 solves and writes

  // Divergence throws SolverDiverged: main() prints it and exits 3, and nothing is written.
  const PolicyTable table = solve_with_progress(s, o);
  io::save_policy_file(o.output, table, {dump_yaml(s), "mfswarm solve"}, s.output.compression);
  if (!o.quiet) std::cout << "solve: " << describe_solve(table) << " -> " << o.output << '\n';
  return kOk;
}

}  // namespace

void register_solve(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<CommonOptions>();
  CLI::App* cmd = app.add_subcommand(
      "solve", "Solve the mean-field game for a scenario and write the policy table (HDF5)");
  add_common_options(*cmd, *opts, "Policy file to write (HDF5), e.g. policy.h5");
  cmd->footer(
      "Example:\n"
      "  mfswarm solve --config configs/quick.yaml --set mfg.gamma=10 -o policy.h5\n"
      "Exit codes: 0 written (a warning on stderr when not converged), 2 bad input or an\n"
      "estimated peak memory above the limit, 3 the solver diverged (nothing written).");
  cmd->callback([opts, &exit_code] { exit_code = run_solve(*opts); });
}

}  // namespace mfswarm::cli
