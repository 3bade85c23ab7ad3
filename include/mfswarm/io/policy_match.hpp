#pragma once
// Does a policy fit a scenario? A policy is solved for one scenario; the simulator may change only
// what the table does not depend on. Comparison is key by key on canonical YAML dumps
// (config/load.hpp dump_yaml), flattened to "section.field" keys.
#include <string>
#include <vector>

#include "mfswarm/config/scenario.hpp"

namespace mfswarm::io {

struct KeyDifference {
  std::string key;            // e.g. "mfg.gamma"
  std::string policy_value;   // as in the policy's config; "(absent)" when missing
  std::string current_value;  // as in the current config; "(absent)" when missing
};

// True for the keys the policy table depends on: geometry (except num_uavs), users, initial,
// wind, channel (except the bandwidth keys), costs, airframe, mfg and time.horizon. sim.* and
// output.* may differ between solving and simulating. A policy solved for one airframe is refused
// under another; under kinetic (both) the rotary-wing keys are not compared.
bool affects_policy(const std::string& key);

// A policy table of `policy_dims` dimensions for a scenario of `scenario_dims`: throws InputError
// on the key geometry.dims, naming the policy file and both values, when they differ (a line
// policy cannot fly the plane, nor a plane policy the line). `config` is where the scenario came
// from.
void check_policy_dims(int policy_dims, int scenario_dims, const std::string& policy_file,
                       const std::string& config);

// The keys that affect the policy and differ between the two YAML texts, in the order of
// `policy_yaml` (then keys only in `current_yaml`). Throws InputError when a text is not YAML.
std::vector<KeyDifference> policy_key_differences(const std::string& policy_yaml,
                                                  const std::string& current_yaml);

// A policy may fly another N, but with shared bandwidth (total / N) the per-UAV bandwidth enters
// R-bar and so the policy. Empty when N and the per-UAV bandwidth are those of the solve;
// otherwise one line naming geometry.num_uavs and both bandwidths, for stderr and the run file.
std::string policy_scale_warning(const Scenario& solved, const Scenario& current);

}  // namespace mfswarm::io
