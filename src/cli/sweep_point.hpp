#pragma once
// One sweep point, evaluated and stored: solve, simulate, and write its file of the sweep folder
// (io/sweep_store.hpp). Shared by `sweep` and any command that evaluates points of a sweep.
#include <atomic>
#include <functional>
#include <string>

#include "cli/sweep_spec.hpp"
#include "mfswarm/io/provenance.hpp"
#include "mfswarm/io/sweep_store.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/sim/run_result.hpp"

namespace mfswarm::cli {

struct PointResult {
  PolicyTable policy;
  RunResult run;
};

// Solves and simulates point `p` with `threads` Monte Carlo threads. Returns false when `stop`
// became true (the result is then incomplete and must not be written). `warn` receives the
// solver's non-convergence warning. Throws SolverDiverged or InputError like solve / simulate.
bool evaluate_point(const SweepPoint& p, int threads, const std::atomic<bool>* stop,
                    const std::function<void(const std::string&)>& warn, PointResult& out);

// How a point is stored.
struct PointStorage {
  io::StorageOptions run;    // the base scenario's output.* keys
  bool keep_policy = false;  // the full policy table; otherwise its density overview
};

// Writes point `p`'s file of the sweep `index` atomically: attributes variant, model, baseline,
// key, value_text, value (NaN for a non-numeric value), overrides, config; groups `run` and
// `policy` (full or overview).
void save_point(const std::string& index, const io::SweepIdentity& id, const io::Provenance& prov,
                const SweepPoint& p, const PointResult& r, const PointStorage& store);

}  // namespace mfswarm::cli
