#pragma once
// The resident memory a Monte Carlo run will need, from the validated scenario alone (simulate.cpp,
// swarm_state.hpp, step.hpp): what RunResult collects and what each replication's thread holds.
// The policy table it flies is the caller's (mfg/memory.hpp estimates it).
#include "mfswarm/config/scenario.hpp"
#include "mfswarm/core/memory.hpp"

namespace mfswarm {

// The run of `s` on `threads` threads, as the terms:
//   series     every time series per replication (R x nt doubles each)
//   snapshots  positions every sim.snapshot_every steps (R x ns x N x dims floats)
//   swarm      per replication thread the swarm's arrays, its users and the step's scratch
MemoryEstimate estimate_simulate_memory(const Scenario& s, int threads);

}  // namespace mfswarm
