// `mfswarm config`: validates a scenario (file, --set, --seed) and prints the effective
// configuration as canonical YAML on stdout. Bad input throws InputError: main() prints every
// problem and exits with code 2.
#include <iostream>
#include <memory>

#include "cli/common.hpp"
#include "mfswarm/config/load.hpp"

namespace mfswarm::cli {

void register_config(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<CommonOptions>();
  CLI::App* cmd = app.add_subcommand(
      "config",
      "Validate a scenario and print the effective configuration (every key, with units) as YAML");
  add_common_options(*cmd, *opts, "");
  cmd->footer(
      "Examples:\n"
      "  mfswarm config --config configs/paper.yaml\n"
      "  mfswarm config --config configs/quick.yaml --set mfg.gamma=1 --set sim.replications=4 "
      "> effective.yaml\n"
      "Without --config the paper's Section IV scenario is the base. The output loads back to the "
      "same scenario. Exit code 2 and one message per problem when the configuration is invalid.");
  cmd->callback([opts, &exit_code] {
    const Scenario s = load_scenario(*opts);  // throws InputError with every problem
    std::cout << dump_yaml(s) << std::flush;
    exit_code = kOk;
  });
}

}  // namespace mfswarm::cli
