// `channel.consistency: spatial`: the shadowing and LOS-state latents are AR(1) in the distance
// moved, with the 3GPP correlation distances; the LOS state keeps the marginal P_LOS and flips as
// the latent's bivariate normal law says; the fading stays fresh; step 0 draws the stationary law.
// The phases are driven directly, UAVs moved by hand at a known speed (no wind). Each statistical
// bound is 5 standard errors of its estimator.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../src/sim/sim_internal.hpp"
#include "mfswarm/core/units.hpp"
#include "mfswarm/sim/step.hpp"
#include "sim_fixtures.hpp"

namespace mfswarm {
namespace {

// N UAVs in the plane, each at distance `radius` from its user (users at the origin), that fly
// along a straight line (`circle` false) or around their user (true) by `move` metres per step.
struct SpatialBench {
  Scenario s;
  StepParams p;
  SwarmState st;
  UserLinks users;
  Rng rng{11, 2};
  double radius, move, angle = 0.0;
  bool circle;
  SpatialBench(Scenario sc, double r, double step_move, bool around)
      : s(sc),
        p(StepParams::make(s, nullptr, ChannelParams::from(s))),
        radius(r),
        move(step_move),
        circle(around) {
    st.resize(p.n, 2, ChannelConsistency::spatial);
    users.x.assign(p.n, 0.0);
    users.y.assign(p.n, 0.0);
    place();
    channel_phase(p, rng, users, st);  // step 0
  }
  void place() {
    for (int i = 0; i < p.n; ++i) {
      st.x[i] = circle ? radius * std::cos(angle) : radius + 0.6 * move * st.step;
      st.y[i] = circle ? radius * std::sin(angle) : 0.8 * move * st.step;
    }
  }
  void advance() {  // t_k -> t_{k+1}: Delta = move exactly (a chord on the circle)
    angle += 2.0 * std::asin(0.5 * move / radius);
    ++st.step;
    place();
    channel_phase(p, rng, users, st);
  }
};

Scenario plane(int n, double altitude) {
  Scenario s = test::small_line(n, 1.0, 1);
  s.geometry.dims = 2;
  s.geometry.x_min = s.geometry.y_min = -2500.0;  // d2D up to 3.5 km: the link table's reach
  s.geometry.x_max = s.geometry.y_max = 2500.0;
  s.users.center_x = s.users.center_y = 0.0;
  s.users.extent = 10.0;
  s.geometry.altitude = altitude;
  s.channel.consistency = ChannelConsistency::spatial;
  return s;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0, sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

// Standard error of a sample correlation rho over n pairs: (1 - rho^2) / sqrt(n).
double corr_se(double rho, int n) { return (1.0 - rho * rho) / std::sqrt(n); }

TEST(SimSpatialChannel, ShadowingAutocorrelationIsExponentialInDistance) {
  // h = 300 m, d2D <= 160 m < d1: always LOS, so z keeps d_corr = 10 m (UMi, LOS). Without
  // fading the rate gives back S = sigma z exactly. 2 m per step: lags 1, 2, 5 steps are 2, 4,
  // 10 m, corr e^-0.2, e^-0.4, e^-1; the LOS latent's, e^(-Delta / 50 m).
  const int n = 20000;
  Scenario s = plane(n, 300.0);
  s.channel.fading = FadingModel::none;
  SpatialBench b(s, 100.0, 2.0, false);
  const CorrelationDistances d = correlation_distances(s.channel.scenario);
  ASSERT_EQ(d.shadow_los, 10.0);  // TR 38.901 Table 7.5-6 Part-1, UMi LOS
  ASSERT_EQ(d.los_state, 50.0);   // Table 7.6.3.1-2, UMi
  std::vector<std::vector<double>> z, g;
  for (int k = 0; k <= 6; ++k) {
    if (k > 0) b.advance();
    z.push_back(b.st.shadow_latent);
    g.push_back(b.st.los_latent);
    for (int i = 0; i < n; ++i) ASSERT_EQ(b.st.los[i], 1);
  }
  for (int lag : {1, 2, 5}) {
    const double want_z = std::exp(-2.0 * lag / d.shadow_los);
    const double want_g = std::exp(-2.0 * lag / d.los_state);
    EXPECT_NEAR(correlation(z[1], z[1 + lag]), want_z, 5.0 * corr_se(want_z, n)) << lag;
    EXPECT_NEAR(correlation(g[1], g[1 + lag]), want_g, 5.0 * corr_se(want_g, n)) << lag;
  }
  // Step 0 is the stationary law and independent of the other latent; later steps keep N(0, 1).
  EXPECT_NEAR(correlation(z[0], g[0]), 0.0, 5.0 / std::sqrt(n));
  for (int k : {0, 6}) {
    double m = 0, v = 0;
    for (double x : z[k]) m += x / n;
    for (double x : z[k]) v += (x - m) * (x - m) / n;
    EXPECT_NEAR(m, 0.0, 5.0 / std::sqrt(n)) << k;
    EXPECT_NEAR(v, 1.0, 5.0 * std::sqrt(2.0 / n)) << k;
  }
  // The rate carries S = sigma z on the tabulated PL_LOS (inverted: 1e-9 dB of round-off).
  const ChannelParams& c = b.p.channel;
  for (int i = 0; i < 100; ++i) {
    const double d2d = std::hypot(b.st.x[i], b.st.y[i]);
    const double snr = std::expm1(b.st.rate[i] / c.bandwidth_hz * std::log(2.0));
    const double loss = 10.0 * std::log10(c.tx_power_w / (c.noise_w_per_hz * c.bandwidth_hz * snr));
    EXPECT_NEAR(loss, tabulated_budget(b.p, d2d).pl_los_db + s.channel.shadow_sigma_db * z[6][i],
                1e-9)
        << i;
  }
}

TEST(SimSpatialChannel, NlosShadowingUsesTheNlosDistance) {
  // h = 25 m, d2D = 3000 m: P_LOS ~ d1 / d2D = 0.006; among the UAVs NLOS at both ends of a
  // 4 m lag, corr(z) = e^(-4 / 13) (UMi NLOS).
  const int n = 20000;
  SpatialBench b(plane(n, 25.0), 3000.0, 4.0, true);
  const std::vector<double> z0 = b.st.shadow_latent;
  const std::vector<std::uint8_t> l0 = b.st.los;
  b.advance();
  std::vector<double> a, c;
  for (int i = 0; i < n; ++i)
    if (l0[i] == 0 && b.st.los[i] == 0) a.push_back(z0[i]), c.push_back(b.st.shadow_latent[i]);
  const double want = std::exp(-4.0 / 13.0);  // TR 38.901 Table 7.5-6 Part-1, UMi NLOS
  const int m = static_cast<int>(a.size());
  ASSERT_GT(m, n * 0.98);
  EXPECT_NEAR(correlation(a, c), want, 5.0 * corr_se(want, m));
}

// P(Phi(g) < p, Phi(g') >= p) + P(Phi(g) >= p, Phi(g') < p) for g, g' N(0, 1) with correlation rho:
// 2 (p - Phi2(q, q; rho)), q = Phi^-1(p), Phi2 by the trapezoid rule on x < q.
double flip_probability(double p, double rho) {
  auto phi_cdf = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  double lo = -8.0, hi = 8.0;  // q by bisection
  for (int it = 0; it < 200; ++it) (phi_cdf(0.5 * (lo + hi)) < p ? lo : hi) = 0.5 * (lo + hi);
  const double q = 0.5 * (lo + hi), s = std::sqrt(1.0 - rho * rho);
  const int m = 20000;
  const double h = (q + 10.0) / m;
  double both = 0.0;
  for (int k = 0; k <= m; ++k) {
    const double x = -10.0 + k * h;
    const double f = std::exp(-0.5 * x * x) / std::sqrt(2.0 * kPi) * phi_cdf((q - rho * x) / s);
    both += (k == 0 || k == m ? 0.5 : 1.0) * f * h;
  }
  return 2.0 * (p - both);
}

TEST(SimSpatialChannel, LosStateKeepsItsMarginalAndFlipsAsTheLatentSays) {
  // h = 50 m, d2D = 500 m held fixed (UAVs circle their users): P_LOS well inside (0, 1). At
  // every step the LOS frequency is P_LOS; from step 1 to 2 the state flips with the probability
  // of the latent crossing Phi^-1(P_LOS), rho = e^(-Delta / 50 m): rarer for shorter steps. The
  // UAVs are independent, so both frequencies are binomial over N.
  const int n = 40000;
  double last_flips = 1.0;
  for (double move : {20.0, 5.0, 1.0}) {
    SpatialBench b(plane(n, 50.0), 500.0, move, true);
    const double p_los = link_budget(b.p.channel, 500.0).p_los;
    ASSERT_GT(p_los, 0.2);
    ASSERT_LT(p_los, 0.9);
    std::vector<std::uint8_t> before;
    for (int k = 0; k <= 3; ++k) {
      if (k > 0) b.advance();
      double los = 0;
      for (auto l : b.st.los) los += l;
      EXPECT_NEAR(los / n, p_los, 5.0 * std::sqrt(p_los * (1 - p_los) / n))
          << "move " << move << " step " << k;
      if (k == 1) before = b.st.los;
      if (k != 2) continue;
      double flips = 0.0;
      for (int i = 0; i < n; ++i) flips += before[i] != b.st.los[i] ? 1 : 0;
      flips /= n;
      const double want = flip_probability(p_los, std::exp(-move / 50.0));
      EXPECT_NEAR(flips, want, 5.0 * std::sqrt(want * (1 - want) / n)) << move;
      EXPECT_LT(flips, last_flips) << move;
      last_flips = flips;
    }
  }
}

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(SimSpatialChannel, QuantileTableKeepsTheLosProbability) {
  // Phi^-1 to ~1e-15 relative in either tail.
  for (double p : {1e-20, 1e-9, 0.01, 0.3, 0.5, 0.9, 0.99, 1.0 - 1e-9}) {
    const double q = detail::normal_quantile(p);
    EXPECT_NEAR(normal_cdf(q), p, 1e-13 * p) << p;
    EXPECT_NEAR(normal_cdf(-q), 1.0 - p, 1e-13 * (1.0 - p) + 1e-16) << p;
  }
  EXPECT_EQ(detail::normal_quantile(1.0), detail::kLatentBound);
  EXPECT_EQ(detail::normal_quantile(0.0), -detail::kLatentBound);
  // LOS is g < the interpolated Phi^-1(P_LOS): in probability Phi(q(d)) against P_LOS(d), within
  // link_step / d1 (d1 >= 18 m) in the interval holding the kink at d1, as the P_LOS column, and
  // within 5e-5 elsewhere (measured: < 3e-5, largest just beyond d1, where Phi^-1(P_LOS) has a
  // logarithmic singularity); at a height with P_LOS < 1 over most of the line and the paper's.
  for (double h : {50.0, 300.0}) {
    Scenario s = test::small_line(10, 1.0, 1);
    s.geometry.x_max = 2000.0;
    s.geometry.altitude = h;
    s.channel.consistency = ChannelConsistency::spatial;
    const StepParams p = StepParams::make(s, nullptr, ChannelParams::from(s));
    const int last = detail::link_table_last(p);
    double worst_kink = 0.0, worst = 0.0;
    for (int k = 0; k < 200000; ++k) {
      const double d = 1900.0 * ((k * 0.6180339887) - std::floor(k * 0.6180339887));
      int n = 0;
      double w = 0.0;
      detail::link_node(d, p.link_step, last, n, w);
      const double* q = p.los_quantile.data();
      const double err =
          std::abs(normal_cdf(q[n] + w * (q[n + 1] - q[n])) - link_budget(p.channel, d).p_los);
      const bool kink = p.link_table[3 * n + 2] == 1.0 && p.link_table[3 * n + 5] < 1.0;
      double& slot = kink ? worst_kink : worst;
      slot = std::max(slot, err);
    }
    std::printf("h = %g m: P_LOS error of the quantile table %.2e, in the kink's interval %.2e\n",
                h, worst, worst_kink);
    EXPECT_LT(worst, 5e-5) << h;
    EXPECT_LT(worst_kink, p.link_step / 18.0) << h;
  }
}

TEST(SimSpatialChannel, FadingStaysFreshEachStep) {
  // No shadowing: g = gain_over_loss * 10^(PL/10) ~ Exp(1) i.i.d. per step even without moving.
  const int n = 40000;
  Scenario s = plane(n, 300.0);
  s.channel.shadow_sigma_db = 0.0;
  SpatialBench b(s, 100.0, 0.0, false);
  const ChannelParams& c = b.p.channel;
  const double pl = tabulated_budget(b.p, 100.0).pl_los_db;
  auto gains = [&] {
    std::vector<double> g(n);
    for (int i = 0; i < n; ++i)
      g[i] = std::expm1(b.st.rate[i] / c.bandwidth_hz * std::log(2.0)) * c.noise_w_per_hz *
             c.bandwidth_hz / c.tx_power_w * std::pow(10.0, pl / 10.0);
    return g;
  };
  const std::vector<double> g0 = gains();
  b.advance();
  const std::vector<double> g1 = gains();
  double mean = 0;
  for (double x : g1) mean += x / n;
  EXPECT_NEAR(mean, 1.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(correlation(g0, g1), 0.0, 5.0 / std::sqrt(n));
}

}  // namespace
}  // namespace mfswarm
