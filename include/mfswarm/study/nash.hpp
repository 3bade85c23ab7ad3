#pragma once
// `mfswarm nash`: the ε-Nash gap of a policy table at finite N (docs/model.md section 9, "The
// ε-Nash gap of the table at finite N"). For each swarm size N:
//   - the deviation: the best response of one UAV over controls of its own (t, z) while the N - 1
//     others fly the table (mfg/best_response.hpp), and its mean-field gap J(table) - J(BR);
//   - the Monte Carlo estimate of the same gain with N agents: per replication, the swarm flies
//     the table and D deviators fly the best response beside it, each with the noise and start of
//     the swarm's UAV it replaces (common random numbers: the others do not react, so only the
//     deviator's own path changes). Each deviator's J over [0, T] is summed against the N - 1
//     others of the swarm, conforming and deviating, and their difference is the gain.
// A realised gain estimates a lower bound of ε(N) (one deviation of the class, not its supremum).
#include <atomic>
#include <functional>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/policy/policy_table.hpp"

namespace mfswarm::study {

struct NashOptions {
  std::vector<int> sizes;  // N of each size [-]
  int replications = 0;    // per size; 0: sim.replications [-]
  // > 0: replications per size ceil(uav_runs / N) (at least 2) instead, so that every size flies
  // about the same number of UAV-runs [-]
  long long uav_runs = 0;
  int deviators = 0;  // per replication; 0: min(N, kDefaultDeviators) [-]
  int threads = 1;    // replications in parallel; results do not depend on it
  // This process's block [first, first + count) of a size's `total` replications (MPI); empty:
  // all of them.
  std::function<void(int total, int& first, int& count)> block;
  // The deviators fly this table instead of each size's best response (same dims and axes): a
  // restricted deviation of the user's, or the table itself (a zero gain, bit for bit).
  const PolicyTable* deviation = nullptr;
  // Set to true: stop within a step of every running replication (or after the running best
  // response); the size being flown is dropped, the sizes finished before are kept.
  const std::atomic<bool>* stop = nullptr;
  // After each replication: the size's index, replications done and their total (this block).
  std::function<void(int size, int done, int total)> progress;
};
inline constexpr int kDefaultDeviators = 16;
inline constexpr double kFloorMargin = 10.0;  // [-] see NashResult::fit_mf

// Mean and 95% CI half-width (1.96 standard errors over replications).
struct Estimate {
  double mean = 0.0, ci95 = 0.0;
};

// Least squares of log y = log a + slope log N, weighted by each point's CI (the delta method:
// sd(log y) = ci / (1.96 y)), over the points with y > 0 and a CI below y (resolved points).
struct PowerFit {
  int points = 0;
  double slope = 0.0, slope_ci95 = 0.0, amplitude = 0.0;
};
PowerFit fit_power_law(const std::vector<double>& n, const std::vector<double>& y,
                       const std::vector<double>& ci95);

// Runs replications [first, last) on `threads` threads (each replication on one): one(worker, r,
// row) writes replication r's kNashRowWidth values into `row`, with worker < threads indexing
// the caller's per-thread state. The rows do not depend on the thread count when each depends on
// r only. After each replication, done(count so far). Returns false when `stop` was set.
bool run_replications(int first, int last, int threads, const std::atomic<bool>* stop,
                      const std::function<void(int worker, int r, double* row)>& one,
                      std::vector<double>& rows, const std::function<void(int done)>& done = {});

// Mean and 95% CI of column `column` of rows of kNashRowWidth values, skipping NaN.
Estimate column_estimate(const std::vector<double>& rows, int column);

// Per replication: the mean over its deviators of J conforming, J deviating and their difference.
inline constexpr int kNashRowWidth = 3;

struct NashSize {
  int num_uavs = 0;
  double share = 0.0;  // (N - 1) / N [-]
  int replications = 0, deviators = 0;
  // The mean field: J of the table and of the best response, their gap, the HJB's value of the
  // best response [cost*s]; the largest |v_BR - v_table| over the table's levels and cells [m/s].
  double cost_table_mf = 0.0, cost_best_mf = 0.0, gap_mf = 0.0, value_best_mf = 0.0;
  double max_deviation = 0.0;
  // The mean field's prediction of the Monte Carlo gain: J(table) - J(what the deviators fly),
  // gap_mf unless NashOptions::deviation is set [cost*s].
  double gain_mf = 0.0;
  std::vector<double> rows;  // replications x kNashRowWidth, NaN where not flown (other blocks)
  // From the rows (nash_statistics): J conforming, J deviating, the gain [cost*s].
  Estimate cost_conform, cost_deviate, gain;
};

struct NashResult {
  std::vector<NashSize> sizes;
  // The mean-field gap at share 1 (N -> infinity): the numerics' floor [cost*s].
  double gap_floor_mf = 0.0;
  // ε(N) against N: the mean-field gap over the sizes where it exceeds kFloorMargin times the
  // floor, and the Monte Carlo gain over the sizes where it is resolved from zero.
  PowerFit fit_mf, fit_mc;
  double seconds = 0.0;  // [s]
};

// Replications of size n under `o` (replications, uav_runs, else s.sim.replications).
int nash_replications(const Scenario& s, const NashOptions& o, int n);

// Validates nothing (the CLI does): s is validated, sim.control = table, `table` solved for s.
// Flies this block of each size's replications; statistics and fits only when the block is
// every replication (else call nash_statistics once the rows are merged). Bit-identical for any
// thread count. Returns false when stopped: `out` then holds the sizes finished before, in order,
// with their statistics (a size's numbers do not depend on the sizes after it).
bool nash_gap(const Scenario& s, const PolicyTable& table, const NashOptions& o, NashResult& out);

// Estimates and fits from the rows of every size.
void nash_statistics(NashResult& r);

}  // namespace mfswarm::study
