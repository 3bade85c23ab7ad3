#pragma once
// Whether a command's work fits in memory, judged before any work: the estimated peak
// (mfg/memory.hpp, sim/memory.hpp, and the process itself as measured now) against the memory the
// process may use (core/memory_limit.hpp). A peak that does not fit is refused with what would fit
// (docs/robustness.md, "Memory"). The CLI's commands and the Python module make the same check.
#include <string>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/core/memory.hpp"
#include "mfswarm/core/memory_limit.hpp"

namespace mfswarm::study {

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

// The estimate of `w` on `s` (process included) and the limit, for `sharers` processes on the
// machine holding the same work (the ranks of an MPI job; 1 otherwise).
struct MemoryNeed {
  MemoryEstimate estimate;
  MemoryLimit limit;
};
MemoryNeed memory_need(const Scenario& s, const Work& w, int sharers = 1);

// require_fit on memory_need's estimate, unless the environment variable
// MFSWARM_SKIP_MEMORY_CHECK is set (then nothing is refused).
void enforce_fit(const Scenario& s, const Work& w, const MemoryNeed& need);

}  // namespace mfswarm::study
