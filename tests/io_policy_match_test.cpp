// Which scenario keys a policy depends on, and the key-by-key comparison of two configs.
#include <gtest/gtest.h>

#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/policy_match.hpp"

namespace mfswarm {
namespace {

TEST(PolicyMatch, KeysThatShapeThePolicy) {
  for (const char* key : {"geometry.altitude", "geometry.dims", "users.extent", "initial.std",
                          "wind.eta", "channel.carrier_ghz", "channel.shadowing", "costs.w_e",
                          "mfg.gamma", "mfg.dx", "time.horizon"})
    EXPECT_TRUE(io::affects_policy(key)) << key;
  for (const char* key :
       {"geometry.num_uavs", "channel.bandwidth_mode", "channel.bandwidth_total_hz",
        "channel.bandwidth_per_uav_hz", "channel.consistency", "sim.seed", "sim.replications",
        "output.compression", "time.other"})
    EXPECT_FALSE(io::affects_policy(key)) << key;
}

TEST(PolicyMatch, NamesEveryDifferingKeyWithBothValues) {
  const std::string a =
      "geometry:\n  num_uavs: 100\n  altitude: 300\nmfg:\n  gamma: 10  # [1/m^2]\n"
      "sim:\n  seed: 1\ntime:\n  horizon: 30\n";
  const std::string b =
      "geometry:\n  num_uavs: 20\n  altitude: 250\nmfg:\n  gamma: 1\nsim:\n  seed: 2\n"
      "time:\n  horizon: 30\ncosts:\n  w_e: 0\n";
  const std::vector<io::KeyDifference> d = io::policy_key_differences(a, b);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].key, "geometry.altitude");
  EXPECT_EQ(d[0].policy_value, "300");
  EXPECT_EQ(d[0].current_value, "250");
  EXPECT_EQ(d[1].key, "mfg.gamma");
  EXPECT_EQ(d[1].policy_value, "10");
  EXPECT_EQ(d[1].current_value, "1");
  EXPECT_EQ(d[2].key, "costs.w_e");
  EXPECT_EQ(d[2].policy_value, "(absent)");
  EXPECT_TRUE(io::policy_key_differences(a, a).empty());
  EXPECT_THROW(io::policy_key_differences("a: [1, 2", b), InputError);
}

// A policy solved before channel.consistency existed (no such key) flies under either mode, and
// one solved under `independent` flies `spatial`: the key shapes the simulator's draws only.
TEST(PolicyMatch, ChannelConsistencyIsTheSimulatorsOwn) {
  const std::string old = "geometry:\n  altitude: 300\nchannel:\n  fading: rayleigh\n";
  const std::string now =
      "geometry:\n  altitude: 300\nchannel:\n  fading: rayleigh\n  consistency: spatial\n";
  EXPECT_TRUE(io::policy_key_differences(old, now).empty());
  Scenario a = paper_defaults(), b = a;
  b.channel.consistency = ChannelConsistency::spatial;
  EXPECT_TRUE(io::policy_key_differences(dump_yaml(a), dump_yaml(b)).empty());
}

// On canonical dumps: sim.* and N may change, a solver or cost key may not.
TEST(PolicyMatch, CanonicalDumpsOfTwoScenarios) {
  const Scenario base = paper_defaults();
  Scenario other = base;
  other.sim.seed = base.sim.seed + 1;
  other.sim.replications = base.sim.replications + 3;
  other.geometry.num_uavs = 50;
  other.output.compression = 4;
  EXPECT_TRUE(io::policy_key_differences(dump_yaml(base), dump_yaml(other)).empty());
  other.mfg.gamma = 0.1;
  other.wind.mean_x = -2.0;
  const std::vector<io::KeyDifference> d =
      io::policy_key_differences(dump_yaml(base), dump_yaml(other));
  ASSERT_EQ(d.size(), 2u);
  const io::KeyDifference& wind = d[0].key == "wind.mean_x" ? d[0] : d[1];
  const io::KeyDifference& gamma = d[0].key == "wind.mean_x" ? d[1] : d[0];
  EXPECT_EQ(wind.key, "wind.mean_x");
  EXPECT_EQ(std::stod(wind.policy_value), -3.0);
  EXPECT_EQ(std::stod(wind.current_value), -2.0);
  EXPECT_EQ(gamma.key, "mfg.gamma");
  EXPECT_EQ(std::stod(gamma.current_value), 0.1);  // the dump round-trips doubles exactly
}

// Another N (or per-UAV bandwidth) is flown with a warning naming geometry.num_uavs and both
// bandwidths; the same N and bandwidth give none.
TEST(PolicyMatch, ScaleWarningNamesNumUavsAndBothBandwidths) {
  const Scenario solved = paper_defaults();  // shared 20 MHz over N = 100: 200 kHz per UAV
  EXPECT_TRUE(io::policy_scale_warning(solved, solved).empty());
  Scenario other = solved;
  other.geometry.num_uavs = 80;  // 250 kHz per UAV
  std::string w = io::policy_scale_warning(solved, other);
  EXPECT_NE(w.find("geometry.num_uavs = 100"), std::string::npos) << w;
  EXPECT_NE(w.find("geometry.num_uavs = 80"), std::string::npos) << w;
  EXPECT_NE(w.find("200000 Hz"), std::string::npos) << w;
  EXPECT_NE(w.find("250000 Hz"), std::string::npos) << w;
  EXPECT_NE(w.find("enters the expected rate"), std::string::npos) << w;
  // per_uav mode: another N keeps the bandwidth, and the warning says the policy is unchanged.
  Scenario a = solved, b = solved;
  a.channel.bandwidth_mode = b.channel.bandwidth_mode = BandwidthMode::per_uav;
  b.geometry.num_uavs = 1000;
  w = io::policy_scale_warning(a, b);
  EXPECT_NE(w.find("geometry.num_uavs = 1000"), std::string::npos) << w;
  EXPECT_NE(w.find("the same bandwidth"), std::string::npos) << w;
  // The same N with another per-UAV bandwidth also warns.
  b = a;
  b.channel.bandwidth_per_uav_hz = 1e6;
  w = io::policy_scale_warning(a, b);
  EXPECT_NE(w.find("1000000 Hz"), std::string::npos) << w;
}

}  // namespace
}  // namespace mfswarm
