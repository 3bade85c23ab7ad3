#pragma once
// Reliability metrics of a policy, for `mfswarm tune` and the matched sweep: the same definition
// on the mean-field prediction (what the search judges) and on a simulated run (what verifies
// it). Both are taken on the run's sample times t_k = k sim.dt at the samples where collisions
// are counted (every sim.collision_every steps).
//   time_avg_collision_fraction  mean of c(t_k) over the counted samples [-]
//   final_collision_fraction     c at the last counted sample [-]
//   time_below                   the time after which c stays below `threshold` [s]: the last
//                                down-crossing, linear between samples (so that it moves
//                                continuously with gamma); 0 when c starts below, T when c is
//                                still at or above the threshold at the last sample (capped)
#include <string>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/sim/run_result.hpp"
#include "mfswarm/sim/statistics.hpp"

namespace mfswarm::study {

enum class Metric { time_avg_collision_fraction, final_collision_fraction, time_below };

struct MetricSpec {
  Metric metric = Metric::time_avg_collision_fraction;
  double threshold = 0.2;  // time_below only [-]
};

const char* to_string(Metric m);
const char* units(Metric m);  // "1" or "s"

// "time_avg_collision_fraction" etc.; InputError naming `key` and the allowed names otherwise.
Metric parse_metric(const std::string& key, const std::string& name);

// The metric of one collision-fraction row c(t_k) (NaN where not counted) on `time`.
double metric_of_series(const double* c, const UniformAxis& time, const MetricSpec& m);

// The metric of the policy's mean-field prediction, on the samples a run of `s` would count.
double mf_metric(const PolicyTable& policy, const Scenario& s, const MetricSpec& m);

// The metric of every replication of a run, with its mean and 95% CI.
MeanCi simulated_metric(const RunResult& run, const MetricSpec& m);

}  // namespace mfswarm::study
