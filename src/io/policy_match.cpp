// Key-by-key comparison of the scenario a policy was solved for with the current one.
#include "mfswarm/io/policy_match.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <utility>

#include "mfswarm/core/error.hpp"

namespace mfswarm::io {
namespace {

using Flat = std::vector<std::pair<std::string, std::string>>;  // key path, scalar text

void flatten(const YAML::Node& node, const std::string& prefix, Flat& out) {
  if (node.IsMap()) {
    for (const auto& kv : node)
      flatten(kv.second, prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar(),
              out);
  } else if (node.IsSequence()) {
    std::string joined = "[";
    for (std::size_t i = 0; i < node.size(); ++i) joined += (i ? ", " : "") + YAML::Dump(node[i]);
    out.emplace_back(prefix, joined + "]");
  } else {
    out.emplace_back(prefix, node.IsNull() ? "null" : node.Scalar());
  }
}

Flat parse(const std::string& yaml, const char* which) {
  Flat out;
  try {
    flatten(YAML::Load(yaml), "", out);
  } catch (const YAML::Exception& e) {
    throw InputError("config",
                     std::string("the ") + which + " config is not valid YAML: " + e.what(),
                     SourceLocation{which, 0, 0});
  }
  return out;
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

bool affects_policy(const std::string& key) {
  if (key == "geometry.num_uavs") return false;
  if (starts_with(key, "channel.bandwidth")) return false;
  if (key == "channel.consistency") return false;  // the simulator's draws only: same R-bar
  for (const char* section :
       {"geometry.", "users.", "initial.", "wind.", "channel.", "costs.", "airframe.", "mfg."})
    if (starts_with(key, section)) return true;
  return key == "time.horizon";
}

void check_policy_dims(int policy_dims, int scenario_dims, const std::string& policy_file,
                       const std::string& config) {
  if (policy_dims == scenario_dims) return;
  auto name = [](int d) {
    return d == 2 ? std::string("the plane (dims: 2)") : "the line (dims: 1)";
  };
  throw InputError("geometry.dims",
                   "the policy '" + policy_file + "' is a table for " + name(policy_dims) +
                       ", the scenario flies " + name(scenario_dims) +
                       "; solve the scenario with `mfswarm solve`, or give a policy solved for " +
                       name(scenario_dims),
                   SourceLocation{config, 0, 0});
}

// Under the kinetic airframe the rotary-wing keys do not enter the policy: dropped from both texts
// when both are kinetic (a text without airframe.model is one from before airframes: kinetic).
void drop_unused_airframe_keys(Flat& a, Flat& b) {
  auto model = [](const Flat& f) {
    for (const auto& kv : f)
      if (kv.first == "airframe.model") return kv.second;
    return std::string("kinetic");
  };
  if (model(a) != "kinetic" || model(b) != "kinetic") return;
  for (Flat* f : {&a, &b})
    f->erase(std::remove_if(f->begin(), f->end(),
                            [](const auto& kv) {
                              return starts_with(kv.first, "airframe.") &&
                                     kv.first != "airframe.model";
                            }),
             f->end());
}

// users.type_count counts only under users.types: bins: dropped from both texts otherwise.
void drop_unused_type_count(Flat& a, Flat& b) {
  auto types = [](const Flat& f) {
    for (const auto& kv : f)
      if (kv.first == "users.types") return kv.second;
    return std::string("one");
  };
  if (types(a) == "bins" || types(b) == "bins") return;
  for (Flat* f : {&a, &b})
    f->erase(std::remove_if(f->begin(), f->end(),
                            [](const auto& kv) { return kv.first == "users.type_count"; }),
             f->end());
}

std::vector<KeyDifference> policy_key_differences(const std::string& policy_yaml,
                                                  const std::string& current_yaml) {
  Flat a = parse(policy_yaml, "policy's");
  Flat b = parse(current_yaml, "current");
  drop_unused_airframe_keys(a, b);
  drop_unused_type_count(a, b);
  auto find = [](const Flat& f, const std::string& key) -> const std::string* {
    for (const auto& kv : f)
      if (kv.first == key) return &kv.second;
    return nullptr;
  };
  std::vector<KeyDifference> out;
  for (const auto& [key, value] : a) {
    if (!affects_policy(key)) continue;
    const std::string* other = find(b, key);
    if (other == nullptr)
      out.push_back({key, value, "(absent)"});
    else if (*other != value)
      out.push_back({key, value, *other});
  }
  for (const auto& [key, value] : b)
    if (affects_policy(key) && find(a, key) == nullptr) out.push_back({key, "(absent)", value});
  return out;
}

std::string policy_scale_warning(const Scenario& solved, const Scenario& current) {
  const double b_solved = bandwidth_per_uav(solved), b_now = bandwidth_per_uav(current);
  const int n_solved = solved.geometry.num_uavs, n_now = current.geometry.num_uavs;
  if (n_solved == n_now && b_solved == b_now) return {};
  char text[512];
  std::snprintf(text, sizeof text,
                "the policy was solved for geometry.num_uavs = %d with a per-UAV bandwidth of "
                "%.9g Hz; this scenario has geometry.num_uavs = %d and %.9g Hz per UAV%s",
                n_solved, b_solved, n_now, b_now,
                b_solved == b_now
                    ? " (the same bandwidth, so the expected rate and the policy are unchanged)"
                    : "; the per-UAV bandwidth enters the expected rate R-bar and so the policy: "
                      "the swarm flies a policy solved for another bandwidth (solve again for "
                      "this scenario to fly its own)");
  return text;
}

}  // namespace mfswarm::io
