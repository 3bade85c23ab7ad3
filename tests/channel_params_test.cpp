// Channel: ChannelParams::from, its unit conversions and its validity errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/core/error.hpp"

namespace mfswarm {
namespace {

// The problems of from(s), or none when it does not throw.
std::vector<Problem> problems_of(const Scenario& s) {
  try {
    (void)ChannelParams::from(s);
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

// 23 dBm = 0.2 W (to 10^0.3 / 10 = 0.19953 W); -173 dBm/Hz = 10^-20.3 W/Hz; B = 20 MHz / 100.
TEST(ChannelParams, ConvertsThePaperUnits) {
  const ChannelParams c = ChannelParams::from(paper_defaults());
  EXPECT_NEAR(c.tx_power_w, std::pow(10.0, 2.3) * 1e-3, 1e-16);
  EXPECT_NEAR(c.noise_w_per_hz / std::pow(10.0, -20.3), 1.0, 1e-14);
  EXPECT_DOUBLE_EQ(c.bandwidth_hz, 200e3);
  EXPECT_EQ(c.altitude, 300.0);
  EXPECT_EQ(c.user_height, 0.0);
  EXPECT_EQ(c.shadow_sigma_db, 8.0);
  EXPECT_EQ(c.hermite_nodes, 20);
  Scenario s = paper_defaults();
  s.channel.bandwidth_mode = BandwidthMode::per_uav;
  s.channel.bandwidth_per_uav_hz = 1e6;
  EXPECT_EQ(ChannelParams::from(s).bandwidth_hz, 1e6);
}

// Each model's range (channel_validity): UMi-AV and UMa-AV 22.5 m < h <= 300 m, d2D <= 4 km;
// RMa-AV 10 m < h <= 300 m, d2D <= 10 km. Outside it: one problem naming the key and the model.
struct Range {
  ChannelScenario model;
  const char* name;
  double h_min, d2d_max;         // [m]
  const char* altitude_message;  // the range as the message prints it
};

class ChannelParamsRange : public ::testing::TestWithParam<Range> {};

TEST_P(ChannelParamsRange, AltitudeRangeIsHalfOpen) {
  const Range& r = GetParam();
  Scenario s = paper_defaults();
  s.channel.scenario = r.model;
  for (double ok : {r.h_min * (1 + 1e-9), 100.0, 300.0}) {
    s.geometry.altitude = ok;
    EXPECT_TRUE(problems_of(s).empty()) << ok;
  }
  for (double bad : {r.h_min, r.h_min - 0.5, 300.5, -1.0, std::nan("")}) {
    s.geometry.altitude = bad;
    const auto p = problems_of(s);
    ASSERT_EQ(p.size(), 1u) << bad;
    EXPECT_EQ(p[0].key, "geometry.altitude");
    EXPECT_TRUE(contains(p[0].message, r.altitude_message)) << p[0].message;
    EXPECT_TRUE(contains(p[0].message, r.name)) << p[0].message;
  }
  s.geometry.altitude = 301.0;
  EXPECT_TRUE(contains(problems_of(s)[0].message, "301 m")) << problems_of(s)[0].message;
}

// Domain [0, d2d_max + 120] with users on [120, 180]: the farthest pair is exactly d2d_max; 50 m
// more is refused at geometry.x_max with the model's limit.
TEST_P(ChannelParamsRange, DistanceRangeNamesTheDomainKey) {
  const Range& r = GetParam();
  Scenario s = paper_defaults();
  s.channel.scenario = r.model;
  s.geometry.x_max = r.d2d_max + 120.0;
  EXPECT_TRUE(problems_of(s).empty());
  s.geometry.x_max += 50.0;
  const auto p = problems_of(s);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key, "geometry.x_max");
  EXPECT_TRUE(contains(p[0].message, "d2D <= " + std::to_string(static_cast<int>(r.d2d_max))))
      << p[0].message;
  EXPECT_TRUE(contains(p[0].message, r.name)) << p[0].message;
}

INSTANTIATE_TEST_SUITE_P(
    Models, ChannelParamsRange,
    ::testing::Values(Range{ChannelScenario::umi_av, "UMi-AV", 22.5, 4000.0, "22.5 m < h <= 300 m"},
                      Range{ChannelScenario::uma_av, "UMa-AV", 22.5, 4000.0, "22.5 m < h <= 300 m"},
                      Range{ChannelScenario::rma_av, "RMa-AV", 10.0, 10000.0, "10 m < h <= 300 m"}),
    [](const auto& info) { return std::string(info.param.name).substr(0, 3); });

// Line: the farthest pair is a domain end against the far end of the user segment.
// Domain [0, 4100], users on [120, 180]: 4100 - 120 = 3980 m is fine; [0, 4150] gives 4030 m.
TEST(ChannelParams, LargestDistanceOnTheLine) {
  Scenario s = paper_defaults();
  EXPECT_DOUBLE_EQ(max_d2d(s), 180.0);  // 0 against 180
  s.geometry.x_max = 4100.0;
  EXPECT_DOUBLE_EQ(max_d2d(s), 3980.0);
  EXPECT_TRUE(problems_of(s).empty());
  s.geometry.x_max = 4150.0;
  const auto p = problems_of(s);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key, "geometry.x_max");
  EXPECT_TRUE(contains(p[0].message, "4030 m")) << p[0].message;
  EXPECT_TRUE(contains(p[0].message, "d2D <= 4000 m")) << p[0].message;
  s = paper_defaults();
  s.geometry.x_min = -4000.0;
  ASSERT_EQ(problems_of(s).size(), 1u);
  EXPECT_EQ(problems_of(s)[0].key, "geometry.x_min");
}

// Plane: farthest corner of the domain from the disc centre, plus the radius.
// Domain [0, 300]^2, disc centre (150, 150), radius 30: 150 sqrt(2) + 30 = 242.13 m.
TEST(ChannelParams, LargestDistanceInThePlane) {
  Scenario s = paper_defaults();
  s.geometry.dims = 2;
  EXPECT_NEAR(max_d2d(s), 150.0 * std::sqrt(2.0) + 30.0, 1e-12);
  s.geometry.x_max = 3000.0;
  s.geometry.y_max = 3000.0;
  EXPECT_NEAR(max_d2d(s), std::hypot(2850.0, 2850.0) + 30.0, 1e-9);
  EXPECT_EQ(problems_of(s).size(), 1u);
}

TEST(ChannelParams, ReportsEveryProblemTogether) {
  Scenario s = paper_defaults();
  s.geometry.altitude = 500.0;
  s.channel.hermite_nodes = 0;
  s.channel.user_nodes = 65;
  s.channel.bandwidth_total_hz = 0.0;
  s.channel.carrier_ghz = -2.0;
  const auto p = problems_of(s);
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0].key, "geometry.altitude");
  EXPECT_EQ(p[1].key, "channel.carrier_ghz");
  EXPECT_EQ(p[2].key, "channel.bandwidth_total_hz");
  EXPECT_EQ(p[3].key, "channel.hermite_nodes");
  EXPECT_TRUE(contains(p[3].message, "1..64")) << p[3].message;
  EXPECT_EQ(p[4].key, "channel.user_nodes");
  EXPECT_THROW(UserAveragedRate{s}, InputError);
}

TEST(ChannelParams, UserHeightMustBeBelowTheUav) {
  Scenario s = paper_defaults();
  s.users.height = 300.0;
  const auto p = problems_of(s);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key, "users.height");
}

}  // namespace mfswarm
