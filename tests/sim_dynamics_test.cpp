// Wind and SDE step: exact drift without noise, Brownian variance growth eta^2 t, the stationary OU
// gust variance sigma_u^2 / (2 theta), the OU -> Brownian limit, reflection and the common gust.
// Statistical assertions use N independent UAVs with a fixed seed; each bound is stated in units
// of the estimator's standard error (the relative standard error of a sample variance is
// sqrt(2 / N)).
#include <gtest/gtest.h>

#include <cmath>

#include "mfswarm/sim/step.hpp"
#include "sim_fixtures.hpp"

namespace mfswarm {
namespace {

// A wide line (no reflections for these horizons) with control none.
Scenario wide_line(int n) {
  Scenario s = test::small_line(n, 1.0, 1);
  s.geometry.x_min = 0.0;
  s.geometry.x_max = 3000.0;
  s.initial.mean_x = 1500.0;
  s.initial.std = 0.0;
  return s;
}

struct Flight {
  StepParams p;
  SwarmState st;
  Rng rng{1, 0};
  explicit Flight(const Scenario& s) : p(StepParams::make(s, nullptr, ChannelParams{})) {
    st.resize(p.n, p.dims);
    init_swarm(s, rng, st);
  }
  void fly(int steps) {
    for (int k = 0; k < steps; ++k) wind_sde_phase(p, rng, st);
  }
};

double variance(const std::vector<double>& v) {
  double m = 0.0, q = 0.0;
  for (double x : v) m += x;
  m /= v.size();
  for (double x : v) q += (x - m) * (x - m);
  return q / v.size();
}
double mean(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x;
  return m / v.size();
}

TEST(SimDynamics, NoNoiseNoControlFollowsTheDrift) {
  Scenario s = wide_line(50);
  s.initial.std = 20.0;
  s.wind.eta = 0.0;
  Flight f(s);
  const std::vector<double> x0 = f.st.x;
  f.fly(200);  // t = 10 s
  for (int i = 0; i < 50; ++i) EXPECT_NEAR(f.st.x[i], x0[i] + s.wind.mean_x * 10.0, 1e-9);
  // OU without gust noise, started at u0 = A + 1: u(t) = A + e^{-theta t} exactly.
  s.wind.model = WindModel::ou;
  s.wind.sigma_u = 0.0;
  s.wind.theta = 0.7;
  Flight g(s);
  for (double& u : g.st.ux) u = s.wind.mean_x + 1.0;
  const std::vector<double> y0 = g.st.x;
  g.fly(200);
  // The exact transition integrates the decaying gust: x = x0 + A t + (1 - e^{-theta t}) / theta.
  const double drift = s.wind.mean_x * 10.0 + (1.0 - std::exp(-0.7 * 10.0)) / 0.7;
  for (int i = 0; i < 50; ++i) {
    EXPECT_NEAR(g.st.ux[i], s.wind.mean_x + std::exp(-0.7 * 10.0), 1e-12);
    EXPECT_NEAR(g.st.x[i], y0[i] + drift, 1e-9);
  }
}

TEST(SimDynamics, BrownianVarianceGrowsAsEtaSquaredT) {
  const int n = 20000;
  Scenario s = wide_line(n);
  s.wind.eta = 0.5;
  Flight f(s);
  for (int block = 1; block <= 4; ++block) {
    f.fly(100);  // 5 s per block
    const double t = 5.0 * block, want = s.wind.eta * s.wind.eta * t;
    // 5 standard errors: sqrt(2/N) = 1% relative.
    EXPECT_NEAR(variance(f.st.x), want, 5.0 * std::sqrt(2.0 / n) * want) << "t = " << t;
    EXPECT_NEAR(mean(f.st.x), 1500.0 + s.wind.mean_x * t, 5.0 * std::sqrt(want / n));
  }
  EXPECT_EQ(f.st.reflections, 0);
}

TEST(SimDynamics, OuStationaryGustVariance) {
  const int n = 20000;
  Scenario s = wide_line(n);
  s.wind.model = WindModel::ou;
  s.wind.theta = 2.0;
  s.wind.sigma_u = 0.4;
  Flight f(s);
  const double want = 0.4 * 0.4 / (2.0 * 2.0);
  // Started from the stationary law; after 20 relaxation times the transition keeps it there.
  f.fly(200);
  EXPECT_NEAR(variance(f.st.ux), want, 5.0 * std::sqrt(2.0 / n) * want);
  EXPECT_NEAR(mean(f.st.ux), s.wind.mean_x, 5.0 * std::sqrt(want / n));
  // Started at u = A (variance 0): after 20 relaxation times the variance is the stationary one.
  Flight g(s);
  for (double& u : g.st.ux) u = s.wind.mean_x;
  g.fly(200);
  EXPECT_NEAR(variance(g.st.ux), want, 5.0 * std::sqrt(2.0 / n) * want);
}

// Moments of (u(t), z(t) - z(0)) from a stationary gust, no control (docs/model.md section 3):
// E dz = A t, Var u = s_u^2 = sigma_u^2 / (2 theta), Var dz = (sigma_u / theta)^2 (t - (1 -
// e^{-theta t}) / theta), Cov(u, dz) = sigma_u^2 (1 - e^{-theta t}) / (2 theta^2).
struct OuMoments {
  double mean_dz, var_u, var_dz, cov;
};
OuMoments ou_exact(double theta, double sigma_u, double a, double t) {
  const double e = std::exp(-theta * t), r = sigma_u / theta;
  return {a * t, sigma_u * sigma_u / (2.0 * theta), r * r * (t - (1.0 - e) / theta),
          sigma_u * sigma_u * (1.0 - e) / (2.0 * theta * theta)};
}
OuMoments ou_sampled(const std::vector<double>& u, const std::vector<double>& x,
                     const std::vector<double>& x0) {
  std::vector<double> dz(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) dz[i] = x[i] - x0[i];
  const double mu = mean(u), md = mean(dz);
  double c = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) c += (u[i] - mu) * (dz[i] - md);
  return {md, variance(u), variance(dz), c / x.size()};
}

TEST(SimDynamics, OuJointTransitionHasTheClosedFormMomentsOverAStepAndOverT) {
  // theta dt = 0.5 (paper_gust.yaml): the Euler position step it replaces had Var dz 41% low over
  // one step and 2% high per unit time in the long run, both far outside these bounds.
  const int n = 200000;
  Scenario s = wide_line(n);
  s.wind.model = WindModel::ou;
  s.wind.theta = 10.0;
  s.wind.sigma_u = 1.0;
  for (int steps : {1, 40}) {  // one step; T = 2 s, 20 relaxation times
    Flight f(s);
    const std::vector<double> x0 = f.st.x;
    f.fly(steps);
    const double t = steps * s.sim.dt;
    const OuMoments want = ou_exact(10.0, 1.0, s.wind.mean_x, t);
    const OuMoments got = ou_sampled(f.st.ux, f.st.x, x0);
    const double se = std::sqrt(2.0 / n);  // relative standard error of a sample variance
    EXPECT_NEAR(got.mean_dz, want.mean_dz, 5.0 * std::sqrt(want.var_dz / n)) << "t = " << t;
    EXPECT_NEAR(got.var_u, want.var_u, 5.0 * se * want.var_u) << "t = " << t;
    EXPECT_NEAR(got.var_dz, want.var_dz, 5.0 * se * want.var_dz) << "t = " << t;
    // Var of the sample covariance: (var_u var_dz + cov^2) / n.
    const double se_cov = std::sqrt((want.var_u * want.var_dz + want.cov * want.cov) / n);
    EXPECT_NEAR(got.cov, want.cov, 5.0 * se_cov) << "t = " << t;
    EXPECT_EQ(f.st.reflections, 0);
  }
}

TEST(SimDynamics, OuPositionNoiseIsContinuousWhereItsSeriesTakesOver) {
  // r^2 theta^3 / sigma_u^2 = tau - 2 tanh(tau / 2): a series below tau = 0.1, the formula above.
  Scenario s = wide_line(2);
  s.wind.model = WindModel::ou;
  s.wind.sigma_u = 1.0;
  s.wind.theta = 1.0;
  auto r_at = [&](double dt) {
    s.sim.dt = dt;
    return StepParams::make(s, nullptr, ChannelParams{}).ou_position_noise;
  };
  const double below = r_at(0.1 * (1.0 - 1e-9)), above = r_at(0.1 * (1.0 + 1e-9));
  EXPECT_NEAR(below / above, 1.0, 1e-8);
  // Small tau: r^2 -> sigma_u^2 dt^3 / 12 (a Brownian bridge's area).
  const double tiny = r_at(1e-4);
  EXPECT_NEAR(tiny * tiny / (1e-12 / 12.0), 1.0, 1e-7);
}

// Slow: 8e7 UAV-steps; skipped in the sanitizer run.
TEST(SimDynamicsSlow, OuTendsToBrownianForFastGusts) {
  // theta -> infinity with sigma_u / theta = eta: Var z(t) -> eta^2 t. With a stationary start the
  // integrated OU has Var = eta^2 (t - (1 - e^{-theta t}) / theta); at theta = 50, t = 2 the
  // correction is 1%.
  const int n = 20000;
  const double eta = 0.1, t = 2.0;
  auto var_at = [&](double theta) {
    Scenario s = wide_line(n);
    s.sim.dt = 0.001;
    s.wind.model = WindModel::ou;
    s.wind.theta = theta;
    s.wind.sigma_u = eta * theta;
    Flight f(s);
    f.fly(2000);
    return variance(f.st.x);
  };
  const double brownian = eta * eta * t;
  const double fast = var_at(50.0);
  const double exact = eta * eta * (t - (1.0 - std::exp(-50.0 * t)) / 50.0);
  EXPECT_NEAR(fast, exact, 5.0 * std::sqrt(2.0 / n) * exact);
  EXPECT_NEAR(fast, brownian, 0.06 * brownian);
  // A slow gust is far from the limit: eta^2 (t - (1 - e^{-1}) / 0.5) = 0.37 eta^2 t.
  const double slow = var_at(0.5);
  EXPECT_LT(slow, 0.5 * brownian);
}

TEST(SimDynamics, EdgesReflect) {
  Scenario s = wide_line(3);
  s.geometry.x_min = 0.0;
  s.geometry.x_max = 300.0;
  s.wind.eta = 0.0;
  s.sim.dt = 1.0;
  Flight f(s);
  f.st.x = {1.0, 299.0, 150.0};
  s.wind.mean_x = -3.0;  // p holds a pointer to s
  f.fly(1);
  EXPECT_DOUBLE_EQ(f.st.x[0], 2.0);  // 1 - 3 = -2 -> 2
  EXPECT_DOUBLE_EQ(f.st.x[1], 296.0);
  EXPECT_EQ(f.st.reflections, 1);
  s.wind.mean_x = 5.0;
  f.fly(1);
  EXPECT_DOUBLE_EQ(f.st.x[1], 299.0);  // 296 + 5 = 301 -> 299
  EXPECT_EQ(f.st.reflections, 2);
  // Many noisy steps: every UAV stays inside.
  Scenario b = test::small_line(2000, 1.0, 1);
  b.wind.eta = 3.0;
  Flight g(b);
  g.fly(4000);  // 200 s: the wind drift of 600 m pushes the swarm onto x = 0
  for (double x : g.st.x) {
    ASSERT_GE(x, 0.0);
    ASSERT_LE(x, 300.0);
  }
  EXPECT_GT(g.st.reflections, 0);
}

TEST(SimDynamics, FullyCommonGustKeepsDistances) {
  for (WindModel m : {WindModel::brownian, WindModel::ou}) {
    Scenario s = wide_line(100);
    s.initial.std = 30.0;
    s.wind.model = m;
    s.wind.eta = 0.5;
    s.wind.sigma_u = 0.5;
    s.wind.common_share = 1.0;
    Flight f(s);
    const std::vector<double> x0 = f.st.x;
    f.fly(100);
    for (int i = 1; i < 100; ++i)
      EXPECT_NEAR(f.st.x[i] - f.st.x[0], x0[i] - x0[0], 1e-9) << static_cast<int>(m);
    EXPECT_GT(std::abs(f.st.x[0] - x0[0] - s.wind.mean_x * 5.0), 1e-6);  // the swarm did move
  }
}

}  // namespace
}  // namespace mfswarm
