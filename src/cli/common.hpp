#pragma once
// What every subcommand shares: the common flags, loading the scenario through the one validation
// path, exit codes, and the terminal checks for progress output.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/io/atomic.hpp"
#include "mfswarm/io/output_lock.hpp"

// CLI11 is header-only and costs seconds per compile unit: only the files that build commands
// include it.
namespace CLI {
class App;
}  // namespace CLI

namespace mfswarm::cli {

// Exit codes of every subcommand.
enum Exit : int {
  kOk = 0,
  kFailure = 1,       // a runtime failure: I/O, a file that cannot be written
  kBadInput = 2,      // a bad config, flag or input file; nothing was written
  kDiverged = 3,      // the solver diverged (NaN); nothing was written
  kUnreachable = 4,   // `tune`: the target cannot be met in the range; nothing was written
  kInterrupted = 130  // SIGINT; finished work is kept
};

struct CommonOptions {
  std::string config;                 // --config FILE; empty: the paper's defaults
  std::vector<std::string> sets;      // --set key=value, in order
  std::optional<std::uint32_t> seed;  // --seed overrides sim.seed
  int threads = 0;                    // --threads; 0: all cores (over the ranks on the machine)
  std::string output;                 // -o FILE
  bool quiet = false;                 // --quiet: no progress output
};

// Adds --config, --set, --seed, --threads, --quiet and (when `output_help` is non-empty) -o.
void add_common_options(CLI::App& cmd, CommonOptions& opts, const std::string& output_help);

// Every --set, then --seed as sim.seed, in the order they apply.
std::vector<std::string> scenario_overrides(const CommonOptions& opts);

// The effective scenario: defaults or --config, then every --set and --seed, then validation.
// Throws InputError listing every problem.
Scenario load_scenario(const CommonOptions& opts);

// Number of worker threads: --threads, or when 0 all cores (shared by the MPI ranks on a machine).
int thread_count(const CommonOptions& opts);

// True when progress lines should be drawn: stderr is a terminal and --quiet is off.
bool show_progress(const CommonOptions& opts);

// Fails with InputError (a FileError) before any computing when `path`'s folder is missing or not
// writable (io/atomic.hpp).
using io::check_writable;

// Locks the output `path` for as long as the returned lock lives (io/output_lock.hpp): another
// process writing it makes this an InputError on `flag` (exit 2) before any work. `command` (e.g.
// "mfswarm sweep") is shown to a process that is refused. Under MPI rank 0 alone locks; the
// others get a lock that holds nothing. A file system without locks gets a warning on stderr.
io::OutputLock lock_output(const std::string& path, const std::string& flag,
                           const std::string& command);

// The subcommands; each lives in its own <name>_command.cpp and registers itself on `app`.
// A subcommand's callback throws InputError for bad input; main() turns it into exit code 2.
// It reports its exit code through `exit_code`.
void register_config(CLI::App& app, int& exit_code);
void register_channel(CLI::App& app, int& exit_code);
void register_solve(CLI::App& app, int& exit_code);
void register_simulate(CLI::App& app, int& exit_code);
void register_run(CLI::App& app, int& exit_code);
void register_sweep(CLI::App& app, int& exit_code);
void register_tune(CLI::App& app, int& exit_code);
void register_ceiling(CLI::App& app, int& exit_code);
void register_nash(CLI::App& app, int& exit_code);
void register_info(CLI::App& app, int& exit_code);

// Registers every subcommand (commands.cpp).
void register_all(CLI::App& app, int& exit_code);

}  // namespace mfswarm::cli
