// mfswarm: mean-field UAV swarm control, from YAML scenario to HDF5 policy and Monte Carlo runs.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/common.hpp"
#include "cli/failure.hpp"
#include "cli/ranks.hpp"
#include "mfswarm/core/version.hpp"

int main(int argc, char** argv) {
  using namespace mfswarm;
  const cli::ranks::Session mpi(argc, argv);  // MPI under mpirun / srun; nothing otherwise
  CLI::App app{"mfswarm: mean-field game control of massive UAV swarms (Kim, Park, Bennis, Kim)",
               "mfswarm"};
  app.set_version_flag("--version", std::string("mfswarm ") + kVersion);
  app.require_subcommand(1);
  app.footer(
      "Examples:\n"
      "  mfswarm config --config configs/paper.yaml\n"
      "  mfswarm channel --height 300 --d2d 0:300:50\n"
      "  mfswarm solve --config configs/paper.yaml -o policy.h5\n"
      "  mfswarm simulate --config configs/paper.yaml --policy policy.h5 -o run.h5\n"
      "Exit codes: 0 ok, 1 runtime failure, 2 bad input, 3 solver diverged, 4 tune target\n"
      "unreachable, 130 interrupted.");
  int exit_code = cli::kOk;
  cli::register_all(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    if (cli::ranks::rank() == 0) app.exit(e);  // prints the message and the usage hint
    return cli::kBadInput;
  } catch (const cli::ranks::RankFailure& e) {
    // A failure the ranks of an MPI job agreed on before any work: printed once, by rank 0.
    if (cli::ranks::rank() == 0) std::cerr << e.text;
    return e.code;
  } catch (...) {
    std::string text;
    const int code = cli::describe_failure(std::current_exception(), text);
    std::cerr << text;
    return code;
  }
  return exit_code;
}
