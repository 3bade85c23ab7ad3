#pragma once
// The memory check of every command that solves or simulates, made before any work: the
// estimated peak (mfg/memory.hpp, sim/memory.hpp, and the process itself as measured now)
// against the memory the process may use (core/memory_limit.hpp). An estimate that does not fit
// is refused with exit 2 and what would fit (docs/robustness.md, "Memory").
#include <string>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/core/memory.hpp"
#include "mfswarm/core/memory_limit.hpp"

namespace mfswarm::cli {

// What a command does with a scenario, which sets what it holds at its peak.
struct Work {
  bool solve = true;          // solves it (false: `simulate` flies a loaded table)
  bool simulate = false;      // flies the swarm after the solve
  int solve_threads = 1;      // threads of the solve
  int sim_threads = 1;        // threads of the Monte Carlo run
  int searches = 0;           // `tune`: the solves whose velocity the search keeps
  double policy_bytes = 0.0;  // `simulate`: the loaded table [bytes]
};

// The peak of `w` on `s` without the process itself: the larger of the solve (with a tune's
// kept tables) and the run that follows (the table, the run's arrays, one field's copy as the
// file is written).
MemoryEstimate estimate_work(const Scenario& s, const Work& w);

// `e` with the process's resident size now as the term "process", less `counted`: what `e`
// counts that is resident already (`simulate`'s loaded table).
MemoryEstimate with_process(MemoryEstimate e, double counted = 0.0);

// "memory: estimated peak 976 MB (fields 700 MB, ...); limit 23.1 GB (available)".
std::string memory_line(const MemoryEstimate& e, const MemoryLimit& limit);

// Throws InputError (key "memory") when `e` exceeds the limit: the estimate, the limit and what
// fits instead (the smallest mfg.dx and the largest time.horizon at which `w` fits, geometry).
void require_fit(const Scenario& s, const Work& w, const MemoryEstimate& e,
                 const MemoryLimit& limit);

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
