// The analytic cases of docs/model.md section 10: pure drift-diffusion (no control) and the
// linear-quadratic game with wind, each against its closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "mfg_lq_case.hpp"
#include "mfswarm/config/scenario.hpp"
#include "mfswarm/mfg/collision.hpp"
#include "mfswarm/mfg/fixed_point.hpp"
#include "mfswarm/mfg/grid.hpp"
#include "mfswarm/mfg/transport.hpp"

namespace mfswarm {
namespace {

struct Moments {
  double mean = 0.0, var = 0.0;
};

// Mean and variance of the piecewise-constant density (cell averages m); the cell's own
// dx^2 / 12 is taken out so that cell averages of N(mu, s^2) give back about s^2.
Moments moments(const double* m, const UniformAxis& x) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;
  for (int i = 0; i < x.size; ++i) {
    s0 += m[i];
    s1 += m[i] * x.at(i);
    s2 += m[i] * x.at(i) * x.at(i);
  }
  const double mean = s1 / s0;
  return {mean, s2 / s0 - mean * mean - x.step * x.step / 12.0};
}

struct DriftDiffusion {
  double std_error = 0.0;        // relative error of the std at T [-]
  double collision_error = 0.0;  // relative error of the collision functional at T [-]
  double mean_error = 0.0;       // [m]
};

// The paper's grid and wind with v = 0: m(t) = N(210 + A t, 30 + eta^2 t).
DriftDiffusion drift_diffusion(FpkScheme scheme) {
  Scenario s = paper_defaults();
  const Grid g = make_grid(s);
  const int n = g.cells();
  std::vector<double> m = initial_density(s, g);
  const std::vector<double> b(n, s.wind.mean_x);
  FpkStepper fpk(scheme, n, g.dx(), position_diffusion(s));
  for (int k = 0; k < g.steps(); ++k) fpk.step(m.data(), b.data(), b.data(), g.dt());
  const double T = s.horizon;
  const double var = s.initial.std * s.initial.std + s.wind.eta * s.wind.eta * T;
  const Moments mo = moments(m.data(), g.space[0]);
  const double cf = collision_fraction(m.data(), n, g.dx(), s.geometry.safety_distance);
  const double cf_exact = std::erf(s.geometry.safety_distance / (2.0 * std::sqrt(var)));
  DriftDiffusion out;
  out.std_error = std::abs(std::sqrt(mo.var) / std::sqrt(var) - 1.0);
  out.collision_error = std::abs(cf / cf_exact - 1.0);
  out.mean_error = std::abs(mo.mean - (s.initial.mean_x + s.wind.mean_x * T));
  std::printf("drift-diffusion scheme %d: std error %.3e, collision error %.3e, mean error %.3e\n",
              static_cast<int>(scheme), out.std_error, out.collision_error, out.mean_error);
  return out;
}

}  // namespace

TEST(MfgAnalytic, DriftDiffusionDefaultSchemeKeepsTheSpread) {
  const DriftDiffusion d = drift_diffusion(paper_defaults().mfg.scheme);
  EXPECT_LT(d.std_error, 1e-3);  // the bound: std within 0.1% at T = 40 s
  // The collision functional within 0.01% (the bound was 0.5%; before the functional was
  // sharpened its cell averaging alone gave -0.067%).
  EXPECT_LT(d.collision_error, 1e-4);
  EXPECT_LT(d.mean_error, 1e-3);
}

TEST(MfgAnalytic, DriftDiffusionMusclIsCloseToo) {
  const DriftDiffusion d = drift_diffusion(FpkScheme::muscl);
  EXPECT_LT(d.std_error, 1e-2);
  EXPECT_LT(d.collision_error, 2e-2);
}

TEST(MfgAnalytic, DriftDiffusionUpwindFailsTheTest) {
  // Numerical diffusion |A| dx (1 - CFL) / 2 = 0.525 m^2/s, 100 times nu: the spread is numerical.
  const DriftDiffusion d = drift_diffusion(FpkScheme::upwind);
  EXPECT_GT(d.std_error, 0.5);
  EXPECT_GT(d.collision_error, 0.3);
}

namespace {

struct LqErrors {
  double value = 0.0, control = 0.0, mean = 0.0, variance = 0.0;
};

LqErrors solve_lq(FpkScheme scheme, double dx) {
  const test::LqCase lq;
  const int n = static_cast<int>(std::lround((lq.hi - lq.lo) / dx));
  const UniformAxis x = UniformAxis::cells(lq.lo, lq.hi, n);
  const int steps = static_cast<int>(std::lround(lq.T / (0.1 * dx)));
  const double dt = lq.T / steps;
  const double nu = 0.5 * lq.sigma * lq.sigma;
  HjbStepper hjb(scheme, n, x.step, nu, lq.A);
  FpkStepper fpk(scheme, n, x.step, nu);
  std::vector<double> psi(n), c0(n), c1(n), M(n, 1.0), G(n, 0.0);
  std::vector<double> alpha(static_cast<size_t>(n) * (steps + 1));
  auto cost = [&](double t, std::vector<double>& c) {
    for (int i = 0; i < n; ++i) c[i] = 0.5 * lq.q * (x.at(i) - lq.mean(t)) * (x.at(i) - lq.mean(t));
  };
  for (int i = 0; i < n; ++i)
    psi[i] = 0.5 * lq.qT * (x.at(i) - lq.mean(lq.T)) * (x.at(i) - lq.mean(lq.T));
  LqErrors e;
  std::vector<double> p(n);
  for (int k = steps; k >= 0; --k) {
    const double t = k * dt;
    // Errors where the density lives: within 3 std of the mean.
    const double reach = 3.0 * std::sqrt(lq.variance(t));
    auto inside = [&](double, int i) { return std::abs(x.at(i) - lq.mean(t)) < reach; };
    cost(t, c0);
    if (k < steps) {
      cost(t + dt, c1);
      hjb.step(psi.data(), {c1.data(), M.data(), G.data()}, {c0.data(), M.data(), G.data()}, dt);
    }
    hjb.gradient(psi.data(), {c0.data(), M.data(), G.data()}, p.data());
    const double Pt = lq.P(t);
    for (int i = 0; i < n; ++i) {
      alpha[static_cast<size_t>(k) * n + i] = -p[i];  // v* = (G - p) / M
      if (inside(t, i))
        e.control = std::max(e.control, std::abs(-p[i] + Pt * (x.at(i) - lq.mean(t))));
    }
  }
  const double sv = std::sqrt(lq.variance(0.0));
  for (int i = 0; i < n; ++i) {
    const double d = x.at(i) - lq.mean(0.0);
    if (std::abs(d) < 3.0 * sv)
      e.value = std::max(e.value, std::abs(psi[i] - (0.5 * lq.P(0.0) * d * d + lq.c(0.0))));
  }
  Scenario s = paper_defaults();
  s.geometry.x_min = lq.lo;
  s.geometry.x_max = lq.hi;
  s.mfg.dx = x.step;
  s.initial.mean_x = lq.mean0;
  s.initial.std = lq.std0;
  Grid g;
  g.space[0] = x;
  std::vector<double> m = initial_density(s, g), b0(n), b1(n);
  for (int k = 0; k < steps; ++k) {
    for (int i = 0; i < n; ++i) {
      b0[i] = lq.A + alpha[static_cast<size_t>(k) * n + i];
      b1[i] = lq.A + alpha[static_cast<size_t>(k + 1) * n + i];
    }
    fpk.step(m.data(), b0.data(), b1.data(), dt);
  }
  const Moments mo = moments(m.data(), x);
  e.mean = std::abs(mo.mean - lq.mean(lq.T));
  e.variance = std::abs(mo.var - lq.variance(lq.T));
  std::printf("LQ scheme %d dx %.4f: value %.3e control %.3e mean %.3e variance %.3e\n",
              static_cast<int>(scheme), dx, e.value, e.control, e.mean, e.variance);
  return e;
}

}  // namespace

TEST(MfgAnalytic, LinearQuadraticGameConvergesAtTheSchemesOrder) {
  const LqErrors a = solve_lq(FpkScheme::weno5, 0.2);
  const LqErrors b = solve_lq(FpkScheme::weno5, 0.1);
  const LqErrors c = solve_lq(FpkScheme::weno5, 0.05);
  auto order = [](double coarse, double fine) { return std::log2(coarse / fine); };
  std::printf("orders value %.2f %.2f control %.2f %.2f mean %.2f %.2f variance %.2f %.2f\n",
              order(a.value, b.value), order(b.value, c.value), order(a.control, b.control),
              order(b.control, c.control), order(a.mean, b.mean), order(b.mean, c.mean),
              order(a.variance, b.variance), order(b.variance, c.variance));
  // Measured: value 2.0 (the Hamiltonian's coefficients are known at the time levels and
  // interpolated linearly between them: second order in time; WENO5 is exact on the quadratic
  // value), control 3.0, mean and variance 5 to 7 (the errors cancel between HJB and FPK).
  EXPECT_GT(order(a.value, b.value), 1.8);
  EXPECT_GT(order(b.value, c.value), 1.8);
  EXPECT_GT(order(a.control, b.control), 2.7);
  EXPECT_GT(order(b.control, c.control), 2.7);
  for (double o : {order(a.mean, b.mean), order(b.mean, c.mean), order(a.variance, b.variance),
                   order(b.variance, c.variance)})
    EXPECT_GT(o, 4.0);
  EXPECT_LT(c.value, 2e-6);
  EXPECT_LT(c.variance, 2e-6);
}

TEST(MfgAnalytic, LinearQuadraticUpwindIsFirstOrder) {
  const LqErrors a = solve_lq(FpkScheme::upwind, 0.2);
  const LqErrors b = solve_lq(FpkScheme::upwind, 0.1);
  const LqErrors c = solve_lq(FpkScheme::upwind, 0.05);
  auto order = [](double coarse, double fine) { return std::log2(coarse / fine); };
  std::printf("orders value %.2f %.2f control %.2f %.2f mean %.2f %.2f variance %.2f %.2f\n",
              order(a.value, b.value), order(b.value, c.value), order(a.control, b.control),
              order(b.control, c.control), order(a.mean, b.mean), order(b.mean, c.mean),
              order(a.variance, b.variance), order(b.variance, c.variance));
  // Measured 0.92 to 1.00 for every quantity.
  for (double o : {order(a.value, b.value), order(b.value, c.value), order(a.control, b.control),
                   order(b.control, c.control), order(a.variance, b.variance),
                   order(b.variance, c.variance)}) {
    EXPECT_GT(o, 0.8);
    EXPECT_LT(o, 1.2);
  }
}

}  // namespace mfswarm
