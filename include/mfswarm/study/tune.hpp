#pragma once
// Tuning one config key so that the mean-field prediction of a reliability metric meets a target
// (`mfswarm tune`, and the matched baselines of a sweep): find_target (core/root_find.hpp) over
// the key on a log scale, each evaluation a whole mean-field solve warm-started from the solved
// value nearest to it (in log value; the first is a cold start). Deterministic: the same base
// scenario and request give the same evaluations, bit for bit.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/core/root_find.hpp"
#include "mfswarm/io/h5.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/sim/run_result.hpp"
#include "mfswarm/study/reliability.hpp"

namespace mfswarm::study {

struct TuneRequest {
  std::string key;            // a numeric config key, e.g. mfg.gamma or costs.w_c
  double lo = 0.0, hi = 0.0;  // the range, 0 < lo < hi
  MetricSpec metric;
  double target = 0.0;
  double tolerance = 1e-4;  // |MF metric - target| accepted [metric units]
  int max_evaluations = 40;
};

// One evaluation of the search.
struct TuneStep {
  double value = 0.0;    // the key's value
  double metric = 0.0;   // the MF prediction of the metric
  int iterations = 0;    // fixed-point iterations of its solve
  double seconds = 0.0;  // wall time of its solve [s]
  SolveStatus status = SolveStatus::converged;
  std::string phase;  // "bracket" or "refine"
};

struct TuneOutcome {
  TargetStatus status = TargetStatus::unreachable;
  double value = 0.0;      // the chosen value: the evaluation closest to the target
  double metric = 0.0;     // its MF metric
  std::string value_text;  // the value as written into the config ("%.17g")
  double bracket_lo = 0.0, bracket_hi = 0.0;
  std::vector<TuneStep> history;
  Scenario scenario;   // the base with key = value
  PolicyTable policy;  // its solve
};

// A value for messages: "%.6g".
std::string g6(double v);

// "key=value" with the shortest text that reads back as the same double.
std::string tune_override(const std::string& key, double value);

// Checks the request before any solve: the key takes a number, both ends give a valid scenario,
// 0 < lo < hi, a finite target. Throws InputError naming `where` (e.g. "--range").
void check_tune_request(const Scenario& base, const TuneRequest& r);

// Runs the search. SolverDiverged (pipeline.hpp) propagates; a solve that does not converge is
// reported through `warn` and kept in the history with its status. `progress` (may be empty)
// hears of every evaluation. Once `stop` is true the running solve stops and Stopped is thrown.
TuneOutcome tune(const Scenario& base, const TuneRequest& r,
                 const std::function<void(const std::string&)>& warn,
                 const std::function<void(const TuneStep&)>& progress = {},
                 const std::atomic<bool>* stop = nullptr);

// "the target time_avg_collision_fraction = 0.01 is not reachable ..." with the closest value;
// empty when the outcome is `found`.
std::string describe_miss(const TuneRequest& r, const TuneOutcome& o);

// Writes the request and the search history into `g`: attributes key, metric, target,
// threshold, tolerance, range_lo, range_hi, status, value, value_text, mf_metric; datasets
// history/{value, metric, iterations, seconds, converged, refine}.
void write_tune(const h5::Group& g, const TuneRequest& r, const TuneOutcome& o);

// The verifying run's metric (its mean, CI and replications that define it) and whether the
// search's mean-field metric lies within its 95% CI.
struct TuneVerification {
  MeanCi sim;
  bool agrees = false;
};
TuneVerification verify_tune(const TuneRequest& r, const TuneOutcome& o, const RunResult& run);

// The whole tune file into the empty root `f`: provenance (kind "tune", the chosen scenario's
// config, `command`), write_tune, the verification (sim_metric, sim_metric_ci95,
// sim_metric_defined, verified), the run's floor, and groups `policy` and `run`.
void write_tune_file(const h5::Group& f, const TuneRequest& r, const TuneOutcome& o,
                     const RunResult& run, const TuneVerification& v, const std::string& command);

}  // namespace mfswarm::study
