#include "cli/sweep_point.hpp"

#include "cli/pipeline.hpp"
#include "mfswarm/sim/simulate.hpp"

namespace mfswarm::cli {

bool evaluate_point(const SweepPoint& p, int sim_threads, const std::atomic<bool>* stop,
                    const std::function<void(const std::string&)>& warn, PointResult& out) {
  out.point = p;
  if (p.match) {
    const SweepPoint::Match& m = *p.match;
    // The target: the reference's mean-field metric, from the same (cold) solve it gets itself.
    const PolicyTable reference = solve_checked(m.reference_scenario, {}, warn);
    PointResult::Tuned t;
    t.request = m.request;
    t.request.target = mf_metric(reference, m.reference_scenario, m.request.metric);
    if (stop && stop->load()) return false;
    struct Stopped {};  // Ctrl-C between two solves of the search
    try {
      t.outcome = tune(p.scenario, t.request, warn, [&](const TuneStep&) {
        if (stop && stop->load()) throw Stopped{};
      });
    } catch (const Stopped&) {
      return false;
    }
    if (t.outcome.status != TargetStatus::found) warn(describe_miss(t.request, t.outcome));
    out.point.scenario = t.outcome.scenario;
    out.point.overrides.push_back(tune_override(t.request.key, t.outcome.value));
    out.policy = std::move(t.outcome.policy);
    t.outcome.policy = PolicyTable{};
    out.tuned = std::move(t);
  } else {
    out.policy = solve_checked(p.scenario, {}, warn);
  }
  if (stop && stop->load()) return false;
  SimOptions so;
  so.threads = sim_threads;
  so.stop = stop;
  out.run = simulate(out.point.scenario, &out.policy, so);
  return !(stop && stop->load());
}

void write_match(const h5::Group& g, const PointResult& r) {
  if (!r.tuned || !r.point.match) return;
  const PointResult::Tuned& t = *r.tuned;
  g.set_string("matched_to", r.point.match->reference);
  g.set_string("tuned_key", t.request.key);
  g.set_double("tuned_value", t.outcome.value);
  g.set_string("match_status", to_string(t.outcome.status));
  g.set_string("match_metric", to_string(t.request.metric.metric));
  g.set_double("match_target", t.request.target);
  g.set_double("match_mf_metric", t.outcome.metric);
  write_tune(g.create_group("tune"), t.request, t.outcome);
}

}  // namespace mfswarm::cli
