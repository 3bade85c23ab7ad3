#pragma once
// A policy file checked against the scenario that flies it (`simulate`, `nash`).
#include <string>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/policy/policy_table.hpp"

namespace mfswarm::cli {

// Refuses (InputError on --policy or the differing keys) a policy solved for another scenario,
// naming every differing key with both values; `config_path` is --config (empty: the defaults).
// Returns the warning (empty when none) when only N or the per-UAV bandwidth differ.
std::string check_policy_fits(const PolicyTable& policy, const Scenario& s,
                              const std::string& policy_path, const std::string& config_path);

}  // namespace mfswarm::cli
