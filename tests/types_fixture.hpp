#pragma once
// configs/two_hotspots_types.yaml where types matter: a light airframe (a_m = 0.01 kg), weak
// flocking (w_f = 1e-3), no mean wind, the swarm starting half-way between the hotspots; a coarse
// grid (2 m, 0.2 s) and 10 replications keep it cheap. `more` are further --set overrides.
#include <string>
#include <vector>

#include "mfswarm/config/load.hpp"
#include "support/test_support.hpp"

namespace mfswarm::test {

inline Scenario light_two_hotspots(std::vector<std::string> more = {}) {
  const Scenario base =
      load_scenario_file((source_dir() / "configs" / "two_hotspots_types.yaml").string());
  std::vector<std::string> set = {"costs.a_m=0.01",     "costs.w_f=0.001",    "wind.mean_x=0",
                                  "initial.mean_x=150", "mfg.dx=2",           "mfg.dt=0.2",
                                  "sim.dt=0.2",         "sim.replications=10"};
  set.insert(set.end(), more.begin(), more.end());
  return apply_overrides(base, set);
}

}  // namespace mfswarm::test
