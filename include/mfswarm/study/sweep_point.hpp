#pragma once
// One sweep point, evaluated and stored in its file of the sweep folder (io/sweep_store.hpp).
// Shared by `sweep` and any command that evaluates points of a sweep. An ordinary point is solved
// and simulated. A matched point (SweepPoint::match) first solves its reference point's scenario
// for the target (the reference's mean-field metric), tunes its own key until its mean-field
// metric meets that target (study/tune.hpp), then simulates the tuned value: the equal-reliability
// baseline. A matched point thus depends on no other point's result, so it may run on any rank in
// any order and its data are the same.
#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "mfswarm/io/h5.hpp"
#include "mfswarm/io/provenance.hpp"
#include "mfswarm/io/sweep_store.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/sim/run_result.hpp"
#include "mfswarm/study/sweep_spec.hpp"
#include "mfswarm/study/tune.hpp"

namespace mfswarm::study {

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

// Evaluates `p` with `sim_threads` Monte Carlo threads; false when `stop` became true before it
// finished (the result is then incomplete and must not be written). Solver warnings go to
// `warn`. Throws SolverDiverged or InputError like solve / simulate.
bool evaluate_point(const SweepPoint& p, int sim_threads, const std::atomic<bool>* stop,
                    const std::function<void(const std::string&)>& warn, PointResult& out);

// The matching record of a matched point in its group: attributes matched_to, tuned_key,
// tuned_value, match_status, match_metric, match_target, match_mf_metric, and the search in group
// `tune` (write_tune). Nothing for an ordinary point.
void write_match(const h5::Group& g, const PointResult& r);

// How a point is stored.
struct PointStorage {
  io::StorageOptions run;    // the base scenario's output.* keys
  bool keep_policy = false;  // the full policy table; otherwise its density overview
};

// Writes the file of point `r.point` of the sweep `index` atomically: attributes variant, model,
// baseline, key, value_text, value (NaN for a non-numeric value), overrides, config, and the
// floor of its run (io/floor_attributes.hpp); groups `run` and `policy` (full or overview); a
// matched point's record (write_match).
void save_point(const std::string& index, const io::SweepIdentity& id, const io::Provenance& prov,
                const PointResult& r, const PointStorage& store);

}  // namespace mfswarm::study
