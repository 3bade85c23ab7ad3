#pragma once
// The agent-based Monte Carlo simulator: N UAVs x R replications, Euler–Maruyama under the wind
// model, control from the policy table (or none), channel draws, exact collision counts,
// statistics. docs/model.md sections 3, 4 and 9.
#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/sim/run_result.hpp"

namespace mfswarm {

// Where a run stands, for a progress display.
struct SimProgress {
  int replications_done = 0, replications_total = 0;
  std::int64_t steps_done = 0, steps_total = 0;  // time steps summed over replications [-]
  int num_uavs = 0;                              // N [-]
  double time = 0.0;     // simulated time reached by the replication that reports [s]
  double horizon = 0.0;  // T [s]
};

struct SimOptions {
  // Threads: replications run in parallel; when there are fewer replications than threads, each
  // replication splits its phases over slabs of UAVs on the spare ones. <= 0: all cores.
  int threads = 1;
  // Called (from any worker thread, serialised) at least every kProgressInterval of wall time
  // while steps finish, and after every replication; the CLI draws a progress bar.
  std::function<void(const SimProgress&)> progress;
  // When set to true the run stops early (interrupted): the running replications end at their
  // next step, no further one starts, and no statistics are computed.
  const std::atomic<bool>* stop = nullptr;
  // Only replications [first_replication, first_replication + replication_count) are flown (the
  // rows of the others stay NaN / 0), and the statistics are left to compute_statistics, once the
  // other blocks are merged in. replication_count < 0: every replication, statistics included.
  int first_replication = 0;
  int replication_count = -1;
};

// Flies s.sim.replications replications of s.geometry.num_uavs UAVs over s.horizon. `policy` may be
// null only when s.sim.control is none or cucker_smale, which flies without it (otherwise the UAVs
// fly with v = 0 and every UAV-step is counted in the `out_of_table` counter). Results are
// bit-identical for any `threads`. Throws InputError only from ChannelParams::from (the channel's
// validity range).
inline constexpr double kProgressInterval = 0.25;  // [s]

RunResult simulate(const Scenario& s, const PolicyTable* policy, const SimOptions& options = {});

// Means, 95% CIs and the run summaries from the per-replication rows and counters of `run`
// (a replication's summaries only when it completed every step). simulate() calls it.
void compute_statistics(RunResult& run);

// The mean-field prediction of the collision fraction (policy->collision_fraction) on `time`:
// linear in time between the table's levels, held at its ends; empty when `policy` is null or
// has none. A run's collision_fraction_mf is this on its sample times.
std::vector<double> mf_collision_prediction(const PolicyTable* policy, const UniformAxis& time);

}  // namespace mfswarm
