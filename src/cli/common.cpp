#include "cli/common.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <thread>

#include "cli/ranks.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/h5.hpp"

namespace mfswarm::cli {

void add_common_options(CLI::App& cmd, CommonOptions& opts, const std::string& output_help) {
  cmd.add_option("--config", opts.config, "Scenario YAML file (default: the paper's Section IV)")
      ->check(CLI::ExistingFile);
  cmd.add_option("--set", opts.sets, "Override one key, e.g. --set mfg.gamma=1 (repeatable)")
      ->allow_extra_args(false);
  cmd.add_option("--seed", opts.seed, "Random seed (overrides sim.seed)");
  cmd.add_option("--threads", opts.threads, "Worker threads; 0 = all cores")
      ->check(CLI::Range(0, 1024));
  cmd.add_flag("--quiet,-q", opts.quiet, "No progress output");
  if (!output_help.empty()) cmd.add_option("-o,--output", opts.output, output_help)->required();
  // The outputs' chunks are compressed on the command's threads.
  cmd.parse_complete_callback([&opts] { h5::set_compression_threads(thread_count(opts)); });
}

std::vector<std::string> scenario_overrides(const CommonOptions& opts) {
  std::vector<std::string> sets = opts.sets;
  if (opts.seed) sets.push_back("sim.seed=" + std::to_string(*opts.seed));
  return sets;
}

Scenario load_scenario(const CommonOptions& opts) {
  const std::vector<std::string> sets = scenario_overrides(opts);
  if (opts.config.empty()) return apply_overrides(paper_defaults(), sets);
  return load_scenario_file(opts.config, sets);
}

int thread_count(const CommonOptions& opts) {
  if (opts.threads > 0) return opts.threads;
  const unsigned n = std::thread::hardware_concurrency();
  // The ranks of an MPI job on one machine share its cores.
  return n == 0 ? 1 : std::max(1, static_cast<int>(n) / ranks::local_size());
}

bool show_progress(const CommonOptions& opts) { return !opts.quiet && isatty(STDERR_FILENO) == 1; }

io::OutputLock lock_output(const std::string& path, const std::string& flag,
                           const std::string& command) {
  if (ranks::rank() != 0) return {};
  io::OutputLock lock(path, flag, command);
  if (!lock.warning().empty()) std::cerr << "warning: " << lock.warning() << '\n';
  return lock;
}

}  // namespace mfswarm::cli
