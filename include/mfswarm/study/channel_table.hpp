#pragma once
// The channel model's figures at given UAV heights and horizontal UAV-user distances, for each of
// a list of 3GPP models: `mfswarm channel` prints them, the Python module's mfswarm.channel returns
// them as arrays. Every input is checked before anything is computed.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/config/scenario.hpp"

namespace mfswarm::study {

// One distance's link: path losses, LOS probability and shadowing stds, the unfaded rates of a
// LOS and a NLOS link without shadowing (gain 1) and the expected rate over LOS/NLOS, shadowing
// and fading [bit/s].
struct ChannelRow {
  LinkBudget budget;
  double rate_los = 0.0, rate_nlos = 0.0, expected = 0.0;
};

// One model at one height: its parameters and a row per distance.
struct ChannelTable {
  ChannelScenario scenario{};
  double height = 0.0;  // [m]
  ChannelParams params;
  std::vector<ChannelRow> rows;
};

// The YAML names of the channel scenarios (the field table's), in ChannelScenario's order.
std::span<const std::string_view> channel_scenario_names();

// Model names (YAML names, or `all`); empty: `config` alone. InputError on `key` for a name that
// is not a model.
std::vector<ChannelScenario> parse_channel_scenarios(const std::vector<std::string>& names,
                                                     ChannelScenario config,
                                                     const std::string& key);

// The tables of every model at every height (s's channel otherwise), a row per distance d2d [m].
// Throws InputError naming `d2d_key` for a distance outside a model's range and `height_key` for a
// height outside it, every problem together.
std::vector<ChannelTable> channel_tables(const Scenario& s,
                                         const std::vector<ChannelScenario>& models,
                                         const std::vector<double>& heights,
                                         const std::vector<double>& d2d,
                                         const std::string& d2d_key = "--d2d",
                                         const std::string& height_key = "--height");

}  // namespace mfswarm::study
