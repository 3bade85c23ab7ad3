#include "cli/sweep_point.hpp"

#include <limits>

#include "cli/pipeline.hpp"
#include "cli/value_list.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/run_file.hpp"
#include "mfswarm/sim/simulate.hpp"

namespace mfswarm::cli {

bool evaluate_point(const SweepPoint& p, int threads, const std::atomic<bool>* stop,
                    const std::function<void(const std::string&)>& warn, PointResult& out) {
  out.policy = solve_checked(p.scenario, {}, warn);
  if (stop && stop->load()) return false;
  SimOptions so;
  so.threads = threads;
  so.stop = stop;
  out.run = simulate(p.scenario, &out.policy, so);
  return !(stop && stop->load());  // an interrupted run is incomplete
}

void save_point(const std::string& index, const io::SweepIdentity& id, const io::Provenance& prov,
                const SweepPoint& p, const PointResult& r, const PointStorage& store) {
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
  });
}

}  // namespace mfswarm::cli
