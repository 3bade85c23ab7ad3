// A policy file checked against the scenario it is flown in (policy_fit.hpp).
#include "cli/policy_fit.hpp"

#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/policy_match.hpp"

namespace mfswarm::cli {

// Refuses a policy solved for another scenario, naming every differing key with both values.
// Returns the warning (empty when none) when only N or the per-UAV bandwidth differ.
std::string check_policy_fits(const PolicyTable& policy, const Scenario& s,
                              const std::string& policy_path, const std::string& config_path) {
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
                            "; solve again for this scenario, or use the policy's config "
                            "(mfswarm info " +
                            policy_path + " shows it)",
                        config});
  throw InputError(std::move(problems));
}

}  // namespace mfswarm::cli
