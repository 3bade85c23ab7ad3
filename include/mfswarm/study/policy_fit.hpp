#pragma once
// A policy checked against the scenario that flies it (`simulate`, `nash`, and the Python
// module's simulate()).
#include <string>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/policy/policy_table.hpp"

namespace mfswarm::study {

// Refuses (InputError on --policy or the differing keys) a policy solved for another scenario,
// naming every differing key with both values; `config_path` is --config (empty: the defaults).
// Returns the warning (empty when none) when only N or the per-UAV bandwidth differ. The message
// says what shows the policy's config: `shown_by`, or (empty) `mfswarm info <policy_path>`.
std::string check_policy_fits(const PolicyTable& policy, const Scenario& s,
                              const std::string& policy_path, const std::string& config_path,
                              const std::string& shown_by = "");

// Refuses (InputError on `key`, e.g. "--policy") a flight without a policy unless s.sim.control
// flies without one (none, cucker_smale).
void require_policy(const Scenario& s, bool has_policy, const std::string& key);

// The fields a flight of `s` reads from its policy: all of them for `local` control, else the
// velocity, R-bar and the mean-field prediction.
PolicyFields flight_fields(const Scenario& s);

}  // namespace mfswarm::study
