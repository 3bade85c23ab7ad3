// The checks of an ε-Nash request (nash_request.hpp).
#include "mfswarm/study/nash_request.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mfswarm/core/error.hpp"

namespace mfswarm::study {

std::vector<int> nash_sizes(const std::vector<double>& values, const std::string& key) {
  std::vector<int> sizes;
  for (double v : values) {
    if (!(v >= 2.0) || v > kMaxNashSize || v != std::floor(v)) {
      char got[32];
      std::snprintf(got, sizeof got, "%g", v);
      throw InputError(key, "every size must be a whole number of UAVs from 2 to " +
                                std::to_string(kMaxNashSize) + "; got " + got +
                                ", e.g. --sizes 10,100,1000");
    }
    sizes.push_back(static_cast<int>(v));
  }
  if (sizes.empty()) throw InputError(key, "give at least one size, e.g. --sizes 10,100");
  return sizes;
}

void check_nash_request(const Scenario& s, const NashOptions& o, const std::string& config) {
  if (o.replications > 0 && o.uav_runs > 0)
    throw InputError("--uav-runs", "give --replications or --uav-runs, not both");
  if (o.replications == 1)
    throw InputError("--replications", "a CI needs at least 2 replications; got 1");
  const SourceLocation where{config.empty() ? "defaults and --set" : config, 0, 0};
  std::vector<Problem> problems;
  if (s.sim.control != ControlMode::table)
    problems.push_back({"sim.control",
                        "nash needs table control (the others fly the table and do not react to "
                        "the deviator); set sim.control: table",
                        where});
  if (s.wind.common_share != 0.0)
    problems.push_back({"wind.common_share",
                        "nash needs independent wind (the best response is against the others' "
                        "law, which a common gust correlates); set wind.common_share: 0",
                        where});
  if (s.users.types != UserTypes::one)
    problems.push_back({"users.types",
                        "nash prices the best response of one UAV of a one-population table; the "
                        "best response within a user type is not built yet (docs/types.md); set "
                        "users.types: one",
                        where});
  if (!problems.empty()) throw InputError(std::move(problems));
}

NashMemory nash_memory(const Scenario& s, const std::vector<int>& sizes, int threads,
                       double policy_bytes) {
  NashMemory m{s,
               {.solve = true,
                .simulate = true,
                .solve_threads = threads,
                .sim_threads = threads,
                .policy_bytes = policy_bytes}};
  m.largest.geometry.num_uavs = *std::max_element(sizes.begin(), sizes.end());
  return m;
}

}  // namespace mfswarm::study
