// Channel: rates, their means over fading, shadowing and LOS state, and the per-step draws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/core/rng.hpp"

namespace mfswarm {
// Outside the anonymous namespace: gcc flags a fixture (and its parameter) there once the
// file is part of a unity build (-Wsubobject-linkage).
struct McCase {
  ChannelScenario model;
  double h, d2d;  // [m]
  ShadowingModel sh;
  FadingModel fa;
  std::uint32_t seed;
  const char* name;
};

class ChannelRateMc : public ::testing::TestWithParam<McCase> {};

namespace {

ChannelParams link_at(double h, ShadowingModel shadowing, FadingModel fading,
                      ChannelScenario model = ChannelScenario::umi_av) {
  ChannelParams c = ChannelParams::from(paper_defaults());
  c.scenario = model;
  c.altitude = h;
  c.shadowing = shadowing;
  c.fading = fading;
  return c;
}

// E_g[R] for g ~ Exp(1) by brute force, independent of E1: with g = e^t,
// int R(g) e^(-g) dg = int R(e^t) exp(t - e^t) dt, trapezoid with step 0.005 on [-60, 5]
// (smooth, decaying both ways: spectrally accurate).
double rayleigh_mean_by_quadrature(const ChannelParams& c, double loss_db) {
  const double h = 0.005;
  double sum = 0.0;
  for (double t = -60.0; t <= 5.0; t += h)
    sum += link_rate(c, loss_db, std::exp(t)) * std::exp(t - std::exp(t));
  return sum * h;
}

struct McEstimate {
  double mean = 0, half_width = 0;  // sample mean and 99% CI half-width 2.576 s / sqrt(n) [bit/s]
};

// Monte Carlo over the per-step draws: u_los, u_fade ~ U(0,1), z ~ N(0,1) from seeded Philox.
McEstimate monte_carlo(const ChannelParams& c, double d2d, int n, std::uint32_t seed) {
  const Rng rng(seed, 0);
  const LinkBudget b = link_budget(c, d2d);
  double s = 0.0, s2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto u = rng.uniform2(static_cast<std::uint32_t>(i), 0, Purpose::test, 0);
    const auto z = rng.normal2(static_cast<std::uint32_t>(i), 0, Purpose::test, 1);
    const double r = draw_rate(c, b, u[0], z[0], u[1]);
    s += r;
    s2 += r * r;
  }
  const double mean = s / n;
  const double var = (s2 / n - mean * mean) * n / (n - 1.0);
  return {mean, 2.576 * std::sqrt(var / n)};
}

// One Monte Carlo case: a model's link at (h, d2d) under a shadowing and a fading model.

}  // namespace

// The Rayleigh closed form B e^(1/a) E1(1/a) / ln 2 against direct integration over g, from
// strong (a ~ 1e9) to weak links (a ~ 1e-3), relative 1e-11.
TEST(ChannelRate, RayleighClosedFormMatchesIntegralOverGain) {
  const ChannelParams c = link_at(300.0, ShadowingModel::paper, FadingModel::rayleigh);
  for (double loss : {60.0, 89.0, 110.0, 130.0, 150.0, 180.0}) {
    const double want = rayleigh_mean_by_quadrature(c, loss);
    EXPECT_NEAR(faded_rate(c, loss), want, 1e-11 * want) << "loss=" << loss;
    // Jensen: the log is concave, so fading lowers the mean rate.
    EXPECT_LT(faded_rate(c, loss), link_rate(c, loss, 1.0));
  }
}

TEST(ChannelRate, NoFadingAndNoShadowingGiveThePlainRate) {
  ChannelParams c = link_at(100.0, ShadowingModel::paper, FadingModel::none);
  c.shadow_sigma_db = 0.0;
  const LinkBudget b = link_budget(c, 1000.0);
  ASSERT_LT(b.p_los, 0.5);
  const double want =
      b.p_los * link_rate(c, b.pl_los_db, 1.0) + (1.0 - b.p_los) * link_rate(c, b.pl_nlos_db, 1.0);
  EXPECT_NEAR(expected_rate(c, 1000.0), want, 1e-12 * want);
  EXPECT_EQ(fading_gain(c, 0.3), 1.0);
}

// Gauss–Hermite over 8 dB shadowing: the integrand in z is smooth (rate ~ linear in the loss while
// SNR >> 1), so 20 nodes agree with 64 to 1e-10 relative.
TEST(ChannelRate, ShadowingQuadratureHasConverged) {
  ChannelParams c = link_at(300.0, ShadowingModel::paper, FadingModel::rayleigh);
  for (double d : {0.0, 150.0, 1000.0}) {
    c.hermite_nodes = 64;
    const double fine = expected_rate(c, d);
    c.hermite_nodes = 20;
    EXPECT_NEAR(expected_rate(c, d), fine, 1e-10 * fine) << "d2d=" << d;
    c.hermite_nodes = 3;  // a coarse rule is measurably off, so the comparison has teeth
    EXPECT_GT(std::abs(expected_rate(c, d) - fine), 1e-8 * fine) << "d2d=" << d;
  }
}

// Seeded Monte Carlo of draw_rate, n = 400000 samples per case: the quadrature mean must lie
// inside the estimate's 99% confidence interval (2.576 standard errors; about 0.1-0.3% of the
// rate). Per model: a link with P_LOS = 1, one with both states (3GPP sigmas) and one without
// fading where P_LOS is small.
TEST_P(ChannelRateMc, ExpectedRateLiesInMonteCarloConfidenceInterval) {
  const McCase& k = GetParam();
  const ChannelParams c = link_at(k.h, k.sh, k.fa, k.model);
  const double p_los = link_budget(c, k.d2d).p_los;
  const McEstimate mc = monte_carlo(c, k.d2d, 400000, k.seed);
  const double er = expected_rate(c, k.d2d);
  EXPECT_NEAR(er, mc.mean, mc.half_width) << "P_LOS=" << p_los;
  EXPECT_LT(mc.half_width, 0.005 * er);  // the interval is tight enough to mean something
}

constexpr auto kUmi = ChannelScenario::umi_av, kUma = ChannelScenario::uma_av,
               kRma = ChannelScenario::rma_av;
constexpr auto kPaper = ShadowingModel::paper, kTgpp = ShadowingModel::tgpp;
constexpr auto kRayleigh = FadingModel::rayleigh, kNoFading = FadingModel::none;

// P_LOS: UMi-AV 1, 0.77, 0.25; UMa-AV 1, 0.67 (h = 50 m, 1.5 km), 0.38; RMa-AV 1, 0.59
// (h = 25 m, 3 km), 0.0018 (10 km).
INSTANTIATE_TEST_SUITE_P(
    Models, ChannelRateMc,
    ::testing::Values(McCase{kUmi, 300.0, 150.0, kPaper, kRayleigh, 11, "UmiPaper"},
                      McCase{kUmi, 100.0, 300.0, kTgpp, kRayleigh, 12, "UmiBothStates"},
                      McCase{kUmi, 100.0, 1000.0, kPaper, kNoFading, 13, "UmiNoFading"},
                      McCase{kUma, 300.0, 150.0, kTgpp, kRayleigh, 21, "UmaLos"},
                      McCase{kUma, 50.0, 1500.0, kTgpp, kRayleigh, 22, "UmaBothStates"},
                      McCase{kUma, 22.6, 2000.0, kPaper, kNoFading, 23, "UmaNoFading"},
                      McCase{kRma, 148.0, 5000.0, kTgpp, kRayleigh, 31, "RmaLos"},
                      McCase{kRma, 25.0, 3000.0, kTgpp, kRayleigh, 32, "RmaBothStates"},
                      McCase{kRma, 10.1, 10000.0, kPaper, kNoFading, 33, "RmaNoFading"}),
    [](const auto& info) { return std::string(info.param.name); });

// The draw picks the state by u_los < P_LOS and applies S = sigma z and g = -ln u.
TEST(ChannelRate, DrawRateFollowsItsUniformsAndNormal) {
  const ChannelParams c = link_at(100.0, ShadowingModel::tgpp, FadingModel::rayleigh);
  const LinkBudget b = link_budget(c, 300.0);
  ASSERT_GT(b.p_los, 0.5);
  ASSERT_LT(b.p_los, 0.9);
  const double z = 0.7, u = 0.25;
  EXPECT_TRUE(draw_los(b, b.p_los - 1e-12));
  EXPECT_FALSE(draw_los(b, b.p_los + 1e-12));
  EXPECT_EQ(draw_loss_db(b, 0.1, z), b.pl_los_db + b.sigma_los_db * z);
  EXPECT_EQ(draw_loss_db(b, 0.95, z), b.pl_nlos_db + b.sigma_nlos_db * z);
  EXPECT_EQ(fading_gain(c, u), -std::log(u));
  EXPECT_DOUBLE_EQ(draw_rate(c, b, 0.1, z, u),
                   link_rate(c, b.pl_los_db + b.sigma_los_db * z, -std::log(u)));
  EXPECT_DOUBLE_EQ(draw_rate(c, b, 0.95, z, u),
                   link_rate(c, b.pl_nlos_db + b.sigma_nlos_db * z, -std::log(u)));
  EXPECT_LT(draw_rate(c, b, 0.95, z, u), draw_rate(c, b, 0.1, z, u));
}

// The paper's line: R-bar varies by about 2% because h = 300 m dominates d3D (docs/model.md section
// 4).
TEST(ChannelRate, PaperLinkRateVariesLittleAlongTheLine) {
  const ChannelParams c = ChannelParams::from(paper_defaults());
  const double near = expected_rate(c, 0.0), far = expected_rate(c, 180.0);
  EXPECT_GT(near, far);
  EXPECT_GT(1.0 - far / near, 0.01);
  EXPECT_LT(1.0 - far / near, 0.05);
}

}  // namespace mfswarm
