#pragma once
// The solve and simulate steps of `solve`, `simulate`, `run` and `tune` on a terminal: progress
// lines, Ctrl-C and the ranks of an MPI job around the study pipeline (study/pipeline.hpp).
#include <atomic>
#include <string>

#include "cli/common.hpp"
#include "mfswarm/config/scenario.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/sim/run_result.hpp"

namespace mfswarm::cli {

// solve_checked with a progress line on a terminal; the non-convergence warning goes to stderr.
// Ctrl-C under a command's SigintGuard stops it: the table comes back with report.interrupted.
PolicyTable solve_with_progress(const Scenario& s, const CommonOptions& o);

// Flies the swarm with a progress bar on a terminal; Ctrl-C stops it early. Returns false when
// interrupted on any rank (the result is then incomplete and must not be written). Under MPI the
// ranks fly contiguous blocks of the replications and `run` is complete on rank 0 only, which
// alone writes it.
bool simulate_with_progress(const Scenario& s, const PolicyTable* policy, const CommonOptions& o,
                            RunResult& run);

// "simulate: 50 replications of 100 UAVs over 40 s in 1.6 s -> run.h5" and one line per summary.
void print_run_summary(const Scenario& s, const RunResult& run, const std::string& path);

}  // namespace mfswarm::cli
