#include "mfswarm/study/sweep_point.hpp"

#include <limits>

#include "mfswarm/config/load.hpp"
#include "mfswarm/io/floor_attributes.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/run_file.hpp"
#include "mfswarm/sim/simulate.hpp"
#include "mfswarm/study/pipeline.hpp"
#include "mfswarm/study/value_list.hpp"

namespace mfswarm::study {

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
  return !(stop && stop->load());  // an interrupted run is incomplete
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

void save_point(const std::string& index, const io::SweepIdentity& id, const io::Provenance& prov,
                const PointResult& r, const PointStorage& store) {
  const SweepPoint& p = r.point;
  io::Provenance point_prov = prov;
  point_prov.config_yaml = dump_yaml(p.scenario);  // the point's effective config
  io::write_point_file(index, p.name, id, point_prov, [&](h5::File& g) {
    g.set_string("variant", p.variant);
    g.set_string("model", p.model);
    g.set_int("baseline", p.baseline ? 1 : 0);
    g.set_string("key", p.key);
    g.set_string("value_text", p.value);
    // The swept value as a number for plotting; NaN for a non-numeric key such as an enum name.
    double value = std::numeric_limits<double>::quiet_NaN();
    try {
      value = parse_number("--values", p.value);
    } catch (const InputError&) {
    }
    g.set_double("value", value);
    std::string overrides;
    for (const std::string& o : p.overrides) overrides += o + "\n";
    g.set_string("overrides", overrides);
    const int z = store.run.compression;
    if (store.keep_policy)
      io::write_policy(g.create_group("policy"), r.policy, z);
    else
      io::write_policy_overview(g.create_group("policy"), r.policy, z);
    io::write_run(g.create_group("run"), r.run, store.run);
    io::write_run_floor(g, r.run);  // the floor (and a baseline's ceiling) at the root too
    write_match(g, r);
  });
}

}  // namespace mfswarm::study
