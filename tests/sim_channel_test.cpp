// The per-step channel draws of the simulator: LOS frequency, shadowing moments, Rayleigh gains,
// independence across steps; the mean rate of moving UAVs equals R-bar under either
// channel.consistency. Rates are inverted back to the drawn loss and gain with the channel
// layer's own formulas. Each statistical bound is 5 standard errors of its estimator.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../src/sim/sim_internal.hpp"
#include "mfswarm/core/units.hpp"
#include "mfswarm/sim/step.hpp"
#include "sim_fixtures.hpp"

namespace mfswarm {
namespace {

// N UAVs all at horizontal distance d2d from their users (users at x = 0, UAVs at x = d2d).
struct LinkBench {
  Scenario s;
  StepParams p;
  SwarmState st;
  UserLinks users;
  Rng rng{7, 3};
  LinkBench(Scenario sc, double d2d)
      : s(sc), p(StepParams::make(s, nullptr, ChannelParams::from(s))) {
    st.resize(p.n, 1);
    for (double& x : st.x) x = d2d;
    users.x.assign(p.n, 0.0);
    users.y.assign(p.n, 0.0);
  }
  void draw(int step) {
    st.step = step;
    channel_phase(p, rng, users, st);
  }
  // g 10^{-loss/10} from a drawn rate: R = B log2(1 + g P 10^{-loss/10} / (N0 B)).
  double gain_over_loss(int i) const {
    const ChannelParams& c = p.channel;
    return std::expm1(st.rate[i] / c.bandwidth_hz * std::log(2.0)) * c.noise_w_per_hz *
           c.bandwidth_hz / c.tx_power_w;
  }
};

Scenario base(int n) {
  Scenario s = test::small_line(n, 1.0, 1);
  s.geometry.x_max = 2000.0;
  return s;
}

TEST(SimChannel, LosFrequencyMatchesTheModel) {
  // At h = 50 m and d2d = 500 m the UMi-AV LOS probability is well inside (0, 1).
  const int n = 40000;
  Scenario s = base(n);
  s.geometry.altitude = 50.0;
  LinkBench b(s, 500.0);
  const double p_los = link_budget(b.p.channel, 500.0).p_los;
  ASSERT_GT(p_los, 0.2);
  ASSERT_LT(p_los, 0.9);
  for (int step : {0, 1, 17}) {
    b.draw(step);
    double k = 0;
    for (auto l : b.st.los) k += l;
    EXPECT_NEAR(k / n, p_los, 5.0 * std::sqrt(p_los * (1 - p_los) / n)) << "step " << step;
  }
}

TEST(SimChannel, ShadowingMomentsAndIndependenceAcrossSteps) {
  // No fading: loss = PL_LOS + S exactly, with S ~ N(0, 8^2) dB.
  const int n = 40000;
  Scenario s = base(n);
  s.channel.fading = FadingModel::none;
  LinkBench b(s, 100.0);
  const LinkBudget lb = link_budget(b.p.channel, 100.0);
  ASSERT_EQ(lb.p_los, 1.0);
  std::vector<double> s0(n);
  b.draw(4);
  for (int i = 0; i < n; ++i) s0[i] = -10.0 * std::log10(b.gain_over_loss(i)) - lb.pl_los_db;
  double m = 0, v = 0;
  for (double x : s0) m += x;
  m /= n;
  for (double x : s0) v += (x - m) * (x - m);
  v /= n;
  const double sig = s.channel.shadow_sigma_db;
  EXPECT_NEAR(m, 0.0, 5.0 * sig / std::sqrt(n));
  EXPECT_NEAR(v, sig * sig, 5.0 * std::sqrt(2.0 / n) * sig * sig);
  // The next step's shadowing is a fresh draw (i.i.d. per step): correlation ~ N(0, 1/n).
  b.draw(5);
  double c = 0;
  for (int i = 0; i < n; ++i)
    c += (s0[i] - m) * (-10.0 * std::log10(b.gain_over_loss(i)) - lb.pl_los_db);
  EXPECT_NEAR(c / (n * v), 0.0, 5.0 / std::sqrt(n));
}

TEST(SimChannel, RayleighGainsAreExponential) {
  // No shadowing: g = gain_over_loss * 10^{PL/10} ~ Exp(1): mean 1, P(g > 1) = e^{-1}.
  const int n = 40000;
  Scenario s = base(n);
  s.channel.shadow_sigma_db = 0.0;
  LinkBench b(s, 100.0);
  const LinkBudget lb = link_budget(b.p.channel, 100.0);
  b.draw(2);
  double mean = 0, above = 0;
  for (int i = 0; i < n; ++i) {
    const double g = b.gain_over_loss(i) * db_to_linear(lb.pl_los_db);
    ASSERT_GT(g, 0.0);
    mean += g;
    above += g > 1.0 ? 1 : 0;
  }
  EXPECT_NEAR(mean / n, 1.0, 5.0 / std::sqrt(n));
  const double q = std::exp(-1.0);
  EXPECT_NEAR(above / n, q, 5.0 * std::sqrt(q * (1 - q) / n));
}

// The simulator's table of link_budget on d2d, at random distances over the domain, for every
// model at heights where P_LOS < 1 and where it is 1: path losses within 2 (link_step / h)^2 dB
// (step.hpp), plus 4e-3 dB on RMa-AV's NLOS where its max switches; P_LOS within link_step / 18
// m (its kink at d1 >= 18 m). RMa-AV flies a 10 km domain, where the node cap widens the step.
TEST(SimChannel, TabulatedBudgetMatchesTheChannelLayer) {
  struct Case {
    ChannelScenario model;
    double h, x_max;  // [m]
  };
  const Case cases[] = {
      {ChannelScenario::umi_av, 50.0, 2000.0},  {ChannelScenario::umi_av, 300.0, 2000.0},
      {ChannelScenario::uma_av, 22.6, 2000.0},  {ChannelScenario::uma_av, 50.0, 2000.0},
      {ChannelScenario::uma_av, 300.0, 2000.0}, {ChannelScenario::rma_av, 10.1, 10000.0},
      {ChannelScenario::rma_av, 25.0, 10000.0}, {ChannelScenario::rma_av, 300.0, 10000.0}};
  for (const Case& k : cases) {
    Scenario s = base(10);
    s.channel.scenario = k.model;
    s.geometry.altitude = k.h;
    s.geometry.x_max = k.x_max;
    const StepParams p = StepParams::make(s, nullptr, ChannelParams::from(s));
    EXPECT_LE(p.link_table.size(), 3u * ((1u << 16) + 2));
    const double tol = 2.0 * (p.link_step / k.h) * (p.link_step / k.h);
    const double kink = k.model == ChannelScenario::rma_av ? 4e-3 : 0.0;
    const std::string at =
        std::string(channel_validity(k.model).name) + " h=" + std::to_string(k.h);
    for (int i = 0; i < 4000; ++i) {
      const double d = (k.x_max - 120.0) * ((i * 0.6180339887) - std::floor(i * 0.6180339887));
      const LinkBudget want = link_budget(p.channel, d), got = tabulated_budget(p, d);
      ASSERT_NEAR(got.pl_los_db, want.pl_los_db, tol) << at << " d2d=" << d;
      ASSERT_NEAR(got.pl_nlos_db, want.pl_nlos_db, tol + kink) << at << " d2d=" << d;
      ASSERT_NEAR(got.p_los, want.p_los, p.link_step / 18.0) << at << " d2d=" << d;
      ASSERT_EQ(got.sigma_los_db, want.sigma_los_db);
    }
  }
}

// The channel phase's LOS states and rates, bit for bit, against the same draws put through
// tabulated_budget, draw_los and draw_loss_db one UAV at a time: on the plane, with UAVs spread
// over the whole link table (beyond its end too) and a user each.
TEST(SimChannel, PhaseEqualsTheBudgetAndLossFunctionsBitForBit) {
  const int n = 3000;
  Scenario s = base(n);
  s.geometry.dims = 2;
  s.geometry.y_max = 2000.0;
  s.channel.fading = FadingModel::rayleigh;
  const StepParams p = StepParams::make(s, nullptr, ChannelParams::from(s));
  SwarmState st;
  st.resize(n, 2);
  UserLinks users;
  users.x.assign(n, 0.0);
  users.y.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    st.x[i] = 2000.0 * ((i * 0.6180339887) - std::floor(i * 0.6180339887));
    st.y[i] = 2000.0 * ((i * 0.7548776662) - std::floor(i * 0.7548776662));
  }
  const Rng rng(11, 2);
  st.step = 5;
  channel_phase(p, rng, users, st);
  const detail::ChannelBlockConstants c = detail::channel_block_constants(p);
  detail::PhiloxBlock los = detail::philox_block_of(rng, 5, Purpose::los);
  SwarmState want = st;
  for (int b0 = 0; b0 < n; b0 += detail::kChannelBlock) {
    const int len = std::min(n, b0 + detail::kChannelBlock) - b0;
    std::vector<double> u_los(len), u_fade(len), z(len + 1), arg(len);
    detail::draw_link_uniforms(los, b0, len, u_los.data(), u_fade.data());
    detail::draw_normals(rng, 5, Purpose::shadowing, static_cast<std::uint32_t>(b0 >> 1),
                         (len + 1) / 2, z.data());
    for (int j = 0; j < len; ++j) {
      const int i = b0 + j;
      const LinkBudget lb = tabulated_budget(p, std::sqrt(st.x[i] * st.x[i] + st.y[i] * st.y[i]));
      want.los[i] = draw_los(lb, u_los[j]) ? 1 : 0;
      arg[j] = c.log_snr0 - detail::kLn10Over10 * draw_loss_db(lb, u_los[j], z[j]);
    }
    detail::block_rates(c, want, b0, len, u_fade.data(), arg.data());
  }
  int in_los = 0;
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(st.los[i], want.los[i]) << i;
    ASSERT_EQ(st.rate[i], want.rate[i]) << i;
    in_los += st.los[i];
  }
  EXPECT_GT(in_los, 0);  // both branches taken
  EXPECT_LT(in_los, n);
}

// The mean of the simulator's drawn rates (tabulated budget, Philox draws) over n = 40000 links at
// one distance against the channel layer's E[R] by quadrature, within 5 standard errors: UMa-AV
// at h = 50 m, 1.5 km (P_LOS = 0.67) and RMa-AV at 25 m, 3 km (P_LOS = 0.59), 3GPP shadowing.
TEST(SimChannel, MeanDrawnRateMatchesTheExpectedRate) {
  struct Case {
    ChannelScenario model;
    double h, d2d;  // [m]
  };
  for (const Case& k :
       {Case{ChannelScenario::uma_av, 50.0, 1500.0}, Case{ChannelScenario::rma_av, 25.0, 3000.0}}) {
    const int n = 40000;
    Scenario s = base(n);
    s.geometry.x_max = 4000.0;
    s.channel.scenario = k.model;
    s.channel.shadowing = ShadowingModel::tgpp;
    s.geometry.altitude = k.h;
    LinkBench b(s, k.d2d);
    b.draw(3);
    double m = 0, m2 = 0;
    for (double r : b.st.rate) {
      m += r;
      m2 += r * r;
    }
    m /= n;
    const double se = std::sqrt((m2 / n - m * m) / (n - 1.0));
    const double want = expected_rate(b.p.channel, k.d2d);
    EXPECT_NEAR(m, want, 5.0 * se) << channel_validity(k.model).name;
    EXPECT_LT(5.0 * se, 0.02 * want);
  }
}

// The simulated rate averages to the mean-field side's R-bar(x) (users uniform on the segment,
// random pairing) under both consistencies: `spatial` changes the time correlation, not the law
// at one step. 16 replications of 2000 UAVs fly 20 steps of 0.5 m each (by hand, no wind) from
// 40 distinct starts; each gives the mean of R_i - R-bar(x_i) over UAVs and steps, and their mean
// must lie within 5 standard errors (over replications) of 0.
class SimChannelMeanRate : public ::testing::TestWithParam<ChannelConsistency> {};

TEST_P(SimChannelMeanRate, EqualsRbarWithinItsCi) {
  const int n = 2000, reps = 16, steps = 20, starts = 40;
  Scenario s = base(n);
  s.geometry.x_max = 300.0;
  s.channel.consistency = GetParam();
  const StepParams p = StepParams::make(s, nullptr, ChannelParams::from(s));
  const UserAveragedRate rbar(s);
  std::vector<double> want(static_cast<std::size_t>(starts) * (steps + 1));  // R-bar [bit/s]
  auto x_of = [](int start, int k) { return 80.0 + 5.0 * start + 0.5 * k; };
  for (int a = 0; a < starts; ++a)
    for (int k = 0; k <= steps; ++k) want[a * (steps + 1) + k] = rbar.at(x_of(a, k));
  std::vector<double> diff(reps);
  for (int r = 0; r < reps; ++r) {
    const Rng rng(5, static_cast<std::uint32_t>(r));
    SwarmState st;
    UserLinks users;
    st.resize(n, 1, s.channel.consistency);
    init_users(s, rng, st, users);  // random pairing: independent of the UAVs
    double sum = 0.0;
    for (int k = 0; k <= steps; ++k) {
      st.step = k;
      for (int i = 0; i < n; ++i) st.x[i] = x_of(i % starts, k);
      channel_phase(p, rng, users, st);
      for (int i = 0; i < n; ++i) sum += st.rate[i] - want[(i % starts) * (steps + 1) + k];
    }
    diff[r] = sum / (static_cast<double>(n) * (steps + 1));
  }
  double m = 0, v = 0;
  for (double d : diff) m += d / reps;
  for (double d : diff) v += (d - m) * (d - m) / (reps - 1);
  const double se = std::sqrt(v / reps);
  EXPECT_NEAR(m, 0.0, 5.0 * se) << "R-bar " << want[0];
  EXPECT_LT(se, 0.01 * want[0]);  // the test resolves 1% of R-bar
}

INSTANTIATE_TEST_SUITE_P(BothConsistencies, SimChannelMeanRate,
                         ::testing::Values(ChannelConsistency::independent,
                                           ChannelConsistency::spatial),
                         [](const auto& info) {
                           return info.param == ChannelConsistency::spatial ? "spatial"
                                                                            : "independent";
                         });

}  // namespace
}  // namespace mfswarm
