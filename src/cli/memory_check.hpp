#pragma once
// The memory check of every command that solves or simulates, made before any work
// (study/memory_fit.hpp): an estimate that does not fit is refused with exit 2 and what would fit
// (docs/robustness.md, "Memory"). Here: the ranks of an MPI job on one machine, the printed line,
// and a sweep's points.
#include <string>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/core/memory.hpp"
#include "mfswarm/core/memory_limit.hpp"
#include "mfswarm/study/memory_fit.hpp"

namespace mfswarm::cli {

using study::estimate_work;
using study::memory_line;
using study::require_fit;
using study::with_process;
using study::Work;

// The check of one command: estimates `w` on `s`, prints the line on stderr unless `quiet` and
// refuses what does not fit. With the environment variable MFSWARM_SKIP_MEMORY_CHECK set it
// only prints.
void check_memory(const Scenario& s, const Work& w, bool quiet);

// A sweep's points (scenario and work each, run `jobs` at a time): the indices of those that do
// not fit alone (each with its reason), and how many of the others may run at once so that the
// largest of them fit together (at most `jobs`, at least 1).
struct SweepFit {
  std::vector<int> skipped;
  std::vector<std::string> reasons;  // per skipped point
  int jobs = 1;
  MemoryEstimate largest;  // the largest point that fits, process included
  MemoryLimit limit;
};
SweepFit fit_sweep(const std::vector<Scenario>& scenarios, const std::vector<Work>& works,
                   int jobs);

}  // namespace mfswarm::cli
