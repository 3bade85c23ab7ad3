#pragma once
// What one sweep point evaluates. An ordinary point is solved and simulated. A matched point
// (SweepPoint::match) first solves its reference point's scenario for the target (the
// reference's mean-field metric), tunes its own key until its mean-field metric meets that
// target (cli/tune.hpp), then simulates the tuned value: the equal-reliability baseline.
#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "cli/sweep_spec.hpp"
#include "cli/tune.hpp"
#include "mfswarm/io/h5.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/sim/run_result.hpp"

namespace mfswarm::cli {

struct PointResult {
  SweepPoint point;  // a matched point: the tuned scenario, its override appended
  PolicyTable policy;
  RunResult run;
  struct Tuned {
    TuneRequest request;  // with the target
    TuneOutcome outcome;  // its policy moved into PointResult::policy
  };
  std::optional<Tuned> tuned;
};

// Evaluates `p`; false when `stop` was set before it finished (the result is then incomplete and
// must not be written). Solver warnings go to `warn`; SolverDiverged propagates.
bool evaluate_point(const SweepPoint& p, int sim_threads, const std::atomic<bool>* stop,
                    const std::function<void(const std::string&)>& warn, PointResult& out);

// The matching record of a matched point in its group: attributes matched_to, tuned_key,
// tuned_value, match_status, match_metric, match_target, and the search in group `tune`
// (write_tune). Nothing for an ordinary point.
void write_match(const h5::Group& g, const PointResult& r);

}  // namespace mfswarm::cli
