// Channel: properties of every ChannelScenario over its validity range (monotone losses, NLOS
// against LOS, P_LOS in [0, 1]), and the branches of UMa-AV and RMa-AV's formulas: continuity of
// P_LOS at d1, P_LOS = 1 above 100 m / 40 m, RMa-AV's LOS exponent switch at 146.8 m.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/core/units.hpp"

namespace mfswarm {
namespace {

ChannelParams link_of(ChannelScenario m, double h, double user_height = 0.0) {
  ChannelParams c = ChannelParams::from(paper_defaults());
  c.scenario = m;
  c.altitude = h;
  c.user_height = user_height;
  return c;
}

// Heights on both sides of each model's branches, inside its range [m].
std::vector<double> heights_of(ChannelScenario m) {
  switch (m) {
    case ChannelScenario::umi_av:
      return {22.6, 50.0, 100.0, 200.0, 300.0};
    case ChannelScenario::uma_av:
      return {22.6, 50.0, 99.9, 100.0, 100.1, 200.0, 300.0};
    case ChannelScenario::rma_av:
      return {10.1, 25.0, 39.9, 40.0, 40.1, 146.0, 148.0, 300.0};
  }
  return {};
}

std::string model_name(const ::testing::TestParamInfo<ChannelScenario>& info) {
  return std::string(channel_validity(info.param).name).substr(0, 3);
}

}  // namespace

// Outside the anonymous namespace: gcc flags a fixture there once the file is part of a unity
// build (-Wsubobject-linkage).
class ChannelModel : public ::testing::TestWithParam<ChannelScenario> {};

// Over 0 <= d2D <= the model's limit: losses increase with distance, P_LOS stays in [0, 1] and
// does not increase. PL_NLOS >= PL_LOS: a max in UMi-AV's and RMa-AV's formulas; for UMa-AV,
// whose table has none, this checks it numerically for users on the ground and at 1.5 m.
TEST_P(ChannelModel, LossesIncreaseAndLosProbabilityFalls) {
  const double d_max = channel_validity(GetParam()).d2d_max;
  for (double hu : {0.0, 1.5})
    for (double h : heights_of(GetParam())) {
      const ChannelParams c = link_of(GetParam(), h, hu);
      LinkBudget prev = link_budget(c, 0.0);
      for (double d = 0.0; d <= d_max; d += d_max / 997.0) {
        const LinkBudget b = link_budget(c, d);
        const std::string at =
            "h=" + std::to_string(h) + " hu=" + std::to_string(hu) + " d2d=" + std::to_string(d);
        if (d > 0.0) {
          EXPECT_GT(b.pl_los_db, prev.pl_los_db) << at;
          EXPECT_GT(b.pl_nlos_db, prev.pl_nlos_db) << at;
        }
        EXPECT_GE(b.pl_nlos_db, b.pl_los_db) << at;
        EXPECT_GE(b.p_los, 0.0) << at;
        EXPECT_LE(b.p_los, prev.p_los + 1e-15) << at;
        EXPECT_LE(b.p_los, 1.0) << at;
        prev = b;
      }
    }
}

// `paper` shadowing: the one channel.shadow_sigma_db for both states of every model.
TEST_P(ChannelModel, PaperShadowingIsOneSigma) {
  ChannelParams c = link_of(GetParam(), 50.0);
  c.shadow_sigma_db = 6.5;
  const LinkBudget b = link_budget(c, 700.0);
  EXPECT_EQ(b.sigma_los_db, 6.5);
  EXPECT_EQ(b.sigma_nlos_db, 6.5);
}

INSTANTIATE_TEST_SUITE_P(Models, ChannelModel,
                         ::testing::Values(ChannelScenario::umi_av, ChannelScenario::uma_av,
                                           ChannelScenario::rma_av),
                         model_name);

// Below the height where P_LOS = 1, the formula is 1 up to d1 and continuous there:
// d1/d2D + e^(-d2D/p1)(1 - d1/d2D) -> 1 as d2D -> d1. UMa-AV d1 = 460 log10 h - 700 (81.5 m at
// 50 m, 219.8 m at 99.9 m); RMa-AV d1 = 1350.8 log10 h - 1602 (286.4 m at 25 m, 560.6 m at
// 39.9 m). At 22.6 m (UMa-AV) and 10.1 m (RMa-AV) the floor d1 = 18 m binds.
TEST(ChannelLosBranches, ProbabilityIsContinuousAtD1) {
  struct Case {
    ChannelScenario m;
    double h, d1;
  };
  const Case cases[] = {
      {ChannelScenario::uma_av, 50.0, 460.0 * std::log10(50.0) - 700.0},
      {ChannelScenario::uma_av, 99.9, 460.0 * std::log10(99.9) - 700.0},
      {ChannelScenario::uma_av, 22.6, 18.0},
      {ChannelScenario::rma_av, 25.0, 1350.8 * std::log10(25.0) - 1602.0},
      {ChannelScenario::rma_av, 39.9, 1350.8 * std::log10(39.9) - 1602.0},
      {ChannelScenario::rma_av, 10.1, 18.0},
  };
  for (const Case& k : cases) {
    const ChannelParams c = link_of(k.m, k.h);
    const std::string at = std::string(channel_validity(k.m).name) + " h=" + std::to_string(k.h);
    EXPECT_GT(k.d1, 17.99) << at;
    EXPECT_EQ(link_budget(c, k.d1 * (1 - 1e-12)).p_los, 1.0) << at;
    EXPECT_NEAR(link_budget(c, k.d1 * (1 + 1e-9)).p_los, 1.0, 1e-9) << at;
    EXPECT_LT(link_budget(c, k.d1 * (1 + 1e-6)).p_los, 1.0) << at;
    EXPECT_LT(link_budget(c, k.d1 * 1.01).p_los, 1.0 - 1e-5) << at;
  }
}

// P_LOS = 1 at every distance above 100 m (UMa-AV) and 40 m (RMa-AV); at exactly 100 m and 40 m
// the distance-dependent branch still applies (h <= 100 m, h <= 40 m).
TEST(ChannelLosBranches, ProbabilityIsOneAboveTheBranchHeight) {
  for (double h : {100.1, 150.0, 300.0}) {
    const ChannelParams c = link_of(ChannelScenario::uma_av, h);
    for (double d = 0.0; d <= 4000.0; d += 250.0) EXPECT_EQ(link_budget(c, d).p_los, 1.0) << h;
  }
  for (double h : {40.1, 100.0, 300.0}) {
    const ChannelParams c = link_of(ChannelScenario::rma_av, h);
    for (double d = 0.0; d <= 10000.0; d += 500.0) EXPECT_EQ(link_budget(c, d).p_los, 1.0) << h;
  }
  EXPECT_LT(link_budget(link_of(ChannelScenario::uma_av, 100.0), 1000.0).p_los, 0.9);
  EXPECT_LT(link_budget(link_of(ChannelScenario::rma_av, 40.0), 2000.0).p_los, 0.9);
}

// RMa-AV LOS: max(23.9 - 1.8 log10 h, 20) log10 d3D + 20 log10(40 pi fc / 3). From
// h = 10^(3.9 / 1.8) = 146.78 m up the exponent is 20: exactly free space.
TEST(ChannelRma, LosExponentSwitchesToFreeSpaceAt147m) {
  const auto free_space = [](const ChannelParams& c, double d3d) {
    return 20.0 * std::log10(40.0 * kPi * d3d * c.carrier_ghz / 3.0);
  };
  for (double d : {0.0, 500.0, 10000.0}) {
    const ChannelParams lo = link_of(ChannelScenario::rma_av, 146.0);
    const ChannelParams hi = link_of(ChannelScenario::rma_av, 148.0);
    const LinkBudget a = link_budget(lo, d), b = link_budget(hi, d);
    const double excess = (23.9 - 1.8 * std::log10(146.0) - 20.0) * std::log10(a.d3d);
    EXPECT_GT(excess, 0.0);
    EXPECT_NEAR(a.pl_los_db - free_space(lo, a.d3d), excess, 1e-11) << d;
    EXPECT_NEAR(b.pl_los_db, free_space(hi, b.d3d), 1e-11) << d;
  }
}

// RMa-AV NLOS = max(PL_LOS, -12 + (35 - 5.3 log10 h) log10 d3D + FS_1m): at 300 m the formula's
// slope 21.87 barely exceeds LOS's 20, so it stays below LOS for d3D < 10^(12 / 1.87) m, far
// beyond 10 km: NLOS equals LOS. At 10.1 m NLOS is above LOS beyond d3D = 38 m.
TEST(ChannelRma, NlosMaxBindsAtHighAltitude) {
  const ChannelParams high = link_of(ChannelScenario::rma_av, 300.0);
  for (double d = 0.0; d <= 10000.0; d += 500.0) {
    const LinkBudget b = link_budget(high, d);
    EXPECT_EQ(b.pl_nlos_db, b.pl_los_db) << d;
  }
  const ChannelParams low = link_of(ChannelScenario::rma_av, 10.1);
  EXPECT_EQ(link_budget(low, 0.0).pl_nlos_db, link_budget(low, 0.0).pl_los_db);
  EXPECT_GT(link_budget(low, 1000.0).pl_nlos_db, link_budget(low, 1000.0).pl_los_db + 5.0);
}

// UMa-AV's NLOS formula has no max with LOS (Table B-2): it lies below LOS only for
// d3D < 10^(13.06 / (24 - 7 log10 h)) m, 91.3 m at h = 300 m, so only with a user close under
// the UAV: h = 300 m, user at 290 m, d2D = 0 gives d3D = 10 m.
TEST(ChannelUma, NlosFormulaHasNoMaxWithLos) {
  const LinkBudget b = link_budget(link_of(ChannelScenario::uma_av, 300.0, 290.0), 0.0);
  EXPECT_NEAR(b.d3d, 10.0, 1e-12);
  EXPECT_NEAR(b.pl_los_db, 28.0 + 22.0 + 20.0 * std::log10(2.0), 1e-12);
  EXPECT_NEAR(b.pl_nlos_db,
              -17.5 + 46.0 - 7.0 * std::log10(300.0) + 20.0 * std::log10(40.0 * kPi * 2.0 / 3.0),
              1e-12);
  EXPECT_LT(b.pl_nlos_db, b.pl_los_db);
}

}  // namespace mfswarm
