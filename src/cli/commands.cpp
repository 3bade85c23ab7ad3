#include <CLI/CLI.hpp>

#include "cli/common.hpp"

namespace mfswarm::cli {

void register_all(CLI::App& app, int& exit_code) {
  register_config(app, exit_code);
  register_channel(app, exit_code);
  register_solve(app, exit_code);
  register_simulate(app, exit_code);
  register_run(app, exit_code);
  register_sweep(app, exit_code);
  register_tune(app, exit_code);
  register_ceiling(app, exit_code);
  register_nash(app, exit_code);
  register_info(app, exit_code);
}

}  // namespace mfswarm::cli
