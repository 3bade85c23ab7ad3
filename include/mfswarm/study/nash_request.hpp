#pragma once
// The checks of an ε-Nash request before any work (`mfswarm nash` and the Python module's nash()):
// the swarm sizes, the replication counts, and what the estimator assumes of the scenario.
#include <string>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/study/memory_fit.hpp"
#include "mfswarm/study/nash.hpp"

namespace mfswarm::study {

inline constexpr int kMaxNashSize =
    1000000;  // N above this is refused: its O(N) cost sums per step

// The sizes as whole numbers of UAVs from 2 to kMaxNashSize; InputError on `key` (e.g. "--sizes")
// otherwise, or when there is none.
std::vector<int> nash_sizes(const std::vector<double>& values, const std::string& key);

// Refuses (InputError) --replications with --uav-runs, a single replication (no CI), and a
// scenario the estimator does not cover (docs/model.md section 9): the others must fly `table`
// control, which does not react to the deviator, and their wind must be independent of its.
// `config` names where the scenario came from (empty: defaults and --set).
void check_nash_request(const Scenario& s, const NashOptions& o, const std::string& config);

// What nash holds at its peak, for the memory check (memory_fit.hpp): the best response (what a
// solve holds) beside the table of `policy_bytes`, and the agents of the largest size on each of
// `threads` threads; `largest` is the scenario at that size.
struct NashMemory {
  Scenario largest;
  Work work;
};
NashMemory nash_memory(const Scenario& s, const std::vector<int>& sizes, int threads,
                       double policy_bytes);

}  // namespace mfswarm::study
