// The channel model's figures over heights and distances (channel_table.hpp).
#include "mfswarm/study/channel_table.hpp"

#include <algorithm>

#include "mfswarm/config/fields.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/study/value_list.hpp"

namespace mfswarm::study {
namespace {

std::string num(double v) { return shortest(v); }

}  // namespace

std::span<const std::string_view> channel_scenario_names() {
  return find_field("channel.scenario")->names;
}

std::vector<ChannelScenario> parse_channel_scenarios(const std::vector<std::string>& items,
                                                     ChannelScenario config,
                                                     const std::string& key) {
  if (items.empty()) return {config};
  const auto names = channel_scenario_names();
  std::vector<ChannelScenario> out;
  std::vector<Problem> problems;
  for (const std::string& token : expand_values(key, items)) {
    if (token == "all") {
      for (std::size_t i = 0; i < names.size(); ++i) out.push_back(static_cast<ChannelScenario>(i));
      continue;
    }
    const auto it = std::find(names.begin(), names.end(), token);
    if (it != names.end()) {
      out.push_back(static_cast<ChannelScenario>(it - names.begin()));
      continue;
    }
    std::string allowed;
    for (std::string_view n : names) allowed += std::string(n) + ", ";
    problems.push_back(
        {key, "'" + token + "' is not a channel scenario; allowed: " + allowed + "all", {}});
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  return out;
}

std::vector<ChannelTable> channel_tables(const Scenario& s,
                                         const std::vector<ChannelScenario>& models,
                                         const std::vector<double>& heights,
                                         const std::vector<double>& d2d, const std::string& d2d_key,
                                         const std::string& height_key) {
  // Check every input before computing anything.
  std::vector<Problem> problems;
  std::vector<ChannelTable> tables;
  for (ChannelScenario m : models) {
    const ChannelValidity& v = channel_validity(m);
    for (double d : d2d)
      if (!(d >= 0.0 && d <= v.d2d_max))
        problems.push_back({d2d_key,
                            "horizontal distance " + num(d) + " m is outside the " + v.name +
                                " model's range 0 <= d2D <= " + num(v.d2d_max) + " m",
                            {}});
    for (double h : heights) {
      Scenario sh = s;
      sh.channel.scenario = m;
      sh.geometry.altitude = h;
      try {
        tables.push_back({m, h, ChannelParams::from(sh), {}});
      } catch (const InputError& e) {
        for (Problem p : e.problems()) {
          if (p.key == "geometry.altitude") p.key = height_key;
          problems.push_back(p);
        }
      }
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));

  for (ChannelTable& t : tables) {
    t.rows.reserve(d2d.size());
    for (double d : d2d) {
      ChannelRow r;
      r.budget = link_budget(t.params, d);
      r.rate_los = link_rate(t.params, r.budget.pl_los_db, 1.0);
      r.rate_nlos = link_rate(t.params, r.budget.pl_nlos_db, 1.0);
      r.expected = expected_rate(t.params, r.budget);
      t.rows.push_back(r);
    }
  }
  return tables;
}

}  // namespace mfswarm::study
