// The canonical dump reads back to the same scenario, bit for bit, field by field.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <random>
#include <string>
#include <string_view>

#include "mfswarm/config/fields.hpp"
#include "mfswarm/config/load.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::cat;

// A valid scenario in which every field differs from the default, except users.types (its other
// values need a random pairing) and channel.scenario (it has a single enumerator so far). Values
// with long expansions (1/3, 0.1 + 0.2) test exactness.
Scenario every_field_changed() {
  Scenario s = paper_defaults();
  s.geometry = {2, 120.5, -10.25, 89.75, 5.5, 55.5, 37, 1.75};
  s.users = {40.125, 30.5, 12.5, 1.5, UserTypes::one, 3, Pairing::sorted, {}, {}};
  s.initial = {20.5, 40.25, 1.0 / 3.0};
  s.wind = {WindModel::ou, 1.25, -0.5, 0.2, 2.5, 0.35, 0.1 + 0.2};
  s.channel = {ChannelScenario::umi_av,
               3.5,
               20.5,
               -170.25,
               BandwidthMode::per_uav,
               1e7,
               1.5e5,
               ShadowingModel::tgpp,
               6.5,
               FadingModel::none,
               12,
               8,
               ChannelConsistency::spatial};
  s.costs = {
      0.75, 2.5, 0.125, 1.7, 1e3, Congestion::collision, 3.25, 0.8, BaselineSelection::flock};
  s.airframe = {
      AirframeModel::rotary_wing, 80.5, 90.25, 125.0, 4.5, 0.55, 1.2, 0.06, 0.5, 28.5, 45.0, 6.5};
  s.horizon = 12.5;
  s.mfg = {0.1,
           0.25,
           0.25,
           0.025,
           FpkScheme::muscl,
           Iteration::picard,
           1e-8,
           77,
           0.3,
           5,
           0.2,
           1e-10,
           123,
           5,
           0.6,
           1,
           4,
           VelocityStorage::double_precision};
  s.sim = {0.0125,
           9,
           4294967295u,
           ControlMode::local,
           LocalRate::instantaneous,
           3,
           CollisionEngine::brute,
           10,
           0.75,
           2.5,
           2.25,
           1.25,
           CsMethod::mesh};
  s.output = {0, false};
  return s;
}

void expect_same(const Scenario& a, const Scenario& b) {
  for (const std::string& key : differing_keys(a, b)) {
    const Field& f = *find_field(key);
    ADD_FAILURE() << key << ": " << format_value(f, f.get(a)) << " vs "
                  << format_value(f, f.get(b));
  }
}

TEST(ConfigDump, DefaultsRoundTrip) {
  const Scenario s = paper_defaults();
  expect_same(load_scenario_string(dump_yaml(s), "dump"), s);
}

TEST(ConfigDump, EveryFieldChangedRoundTrips) {
  const Scenario s = every_field_changed();
  ASSERT_TRUE(validate(s).empty()) << validate(s).front().str();
  EXPECT_EQ(differing_keys(s, paper_defaults()).size(), scenario_fields().size() - 2);
  expect_same(load_scenario_string(dump_yaml(s), "dump"), s);
}

// Shortest round-trip printing is exact for any double: random bit patterns over 600 decades.
TEST(ConfigDump, RandomDoublesRoundTripExactly) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> decade(-300.0, 300.0), mantissa(1.0, 10.0);
  Scenario s = paper_defaults();
  for (int i = 0; i < 300; ++i) {
    s.mfg.gamma = mantissa(rng) * std::pow(10.0, decade(rng));  // any value > 0 is valid
    s.wind.mean_x = -mantissa(rng) * std::pow(10.0, decade(rng) / 10);
    const Scenario back = load_scenario_string(dump_yaml(s), "dump");
    ASSERT_EQ(back.mfg.gamma, s.mfg.gamma) << format_value(*find_field("mfg.gamma"), s.mfg.gamma);
    ASSERT_EQ(back.wind.mean_x, s.wind.mean_x);
  }
}

TEST(ConfigDump, EveryKeyInOrderWithUnitComment) {
  const std::string text = dump_yaml(paper_defaults());
  std::size_t pos = 0;
  std::string_view section;
  for (const Field& f : scenario_fields()) {
    if (f.section() != section) {
      section = f.section();
      pos = text.find(cat({"\n", section, ":\n"}), pos);
      ASSERT_NE(pos, std::string::npos) << section;
    }
    const std::string line_start = cat({"\n  ", f.name(), ": "});
    const std::size_t at = text.find(line_start, pos);
    ASSERT_NE(at, std::string::npos) << f.key;
    const std::string line = text.substr(at + 1, text.find('\n', at + 1) - at - 1);
    EXPECT_NE(line.find(cat({"# [", f.unit, "] "})), std::string::npos) << line;
    pos = at + 1;
  }
  EXPECT_NE(text.find("  std: 5.477225575051661 "), std::string::npos);
  EXPECT_NE(text.find("  shadowing: paper "), std::string::npos);
}

}  // namespace
}  // namespace mfswarm
