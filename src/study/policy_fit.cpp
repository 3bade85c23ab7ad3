// A policy file checked against the scenario it is flown in (policy_fit.hpp).
#include "mfswarm/study/policy_fit.hpp"

#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/policy_match.hpp"

namespace mfswarm::study {

std::string check_policy_fits(const PolicyTable& policy, const Scenario& s,
                              const std::string& policy_path, const std::string& config_path,
                              const std::string& shown_by) {
  const SourceLocation policy_file{policy_path, 0, 0};
  io::check_policy_dims(policy.dims, s.geometry.dims, policy_path,
                        config_path.empty() ? "defaults and --set" : config_path);
  if (policy.config_yaml.empty())
    throw InputError("--policy",
                     "'" + policy_path +
                         "' has no config attribute, so it cannot be "
                         "checked against the scenario; solve again with mfswarm solve",
                     policy_file);
  const Scenario solved = load_scenario_string(policy.config_yaml, policy_path + " (config)");
  const std::vector<io::KeyDifference> diffs =
      io::policy_key_differences(dump_yaml(solved), dump_yaml(s));
  if (diffs.empty()) return io::policy_scale_warning(solved, s);
  const SourceLocation config{config_path.empty() ? "defaults and --set" : config_path, 0, 0};
  std::vector<Problem> problems;
  for (const io::KeyDifference& d : diffs)
    problems.push_back({d.key,
                        "the policy '" + policy_path + "' was solved with " + d.policy_value +
                            ", the scenario has " + d.current_value +
                            "; solve again for this scenario, or use the policy's config (" +
                            (shown_by.empty() ? "mfswarm info " + policy_path : shown_by) +
                            " shows it)",
                        config});
  throw InputError(std::move(problems));
}

void require_policy(const Scenario& s, bool has_policy, const std::string& key) {
  if (has_policy || s.sim.control == ControlMode::none ||
      s.sim.control == ControlMode::cucker_smale)
    return;
  throw InputError(key,
                   "is required unless sim.control = none or cucker_smale; write one with "
                   "`mfswarm solve`, or add --set sim.control=none");
}

PolicyFields flight_fields(const Scenario& s) {
  // Only `local` control reads more of the table than v*, R-bar and the MF prediction.
  return s.sim.control == ControlMode::local ? PolicyFields::all : PolicyFields::flight;
}

}  // namespace mfswarm::study
