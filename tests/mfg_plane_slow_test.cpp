// The linear-quadratic game with wind in the plane (slow: three grids up to 200 x 200 cells).
// With c = q/2 |z - mbar|^2 the costs separate, so each axis is the line's game (mfg_lq_case.hpp)
// with its own wind and initial mean: value u = sum over axes of 1/2 P (z_d - mbar_d)^2 + c(t),
// control -P (z_d - mbar_d), means and variances per axis. Observed orders as on the line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "mfg_lq_case.hpp"
#include "mfswarm/config/scenario.hpp"
#include "mfswarm/mfg/fixed_point.hpp"
#include "mfswarm/mfg/grid.hpp"
#include "mfswarm/mfg/transport.hpp"
#include "mfswarm/mfg/workers.hpp"

namespace mfswarm {
namespace {

struct PlaneLqErrors {
  double value = 0.0, control = 0.0, mean = 0.0, variance = 0.0;  // worst over both axes
};

PlaneLqErrors solve_plane_lq(double dx) {
  test::LqCase ax, ay;  // the x axis is the line's case; y has its own wind and start
  ay.A = -0.3;
  ay.mean0 = 0.4;
  const double lo = -5.0, hi = 5.0;
  const int n1 = static_cast<int>(std::lround((hi - lo) / dx)), n = n1 * n1;
  const UniformAxis x = UniformAxis::cells(lo, hi, n1);
  const int steps = static_cast<int>(std::lround(ax.T / (0.1 * dx)));
  const double dt = ax.T / steps;
  const double nu = 0.5 * ax.sigma * ax.sigma;
  Workers workers(2);
  HjbStepper hjb(FpkScheme::weno5, n1, n1, x.step, x.step, nu, ax.A, ay.A);
  FpkStepper fpk(FpkScheme::weno5, n1, n1, x.step, x.step, nu);
  hjb.set_workers(&workers);
  fpk.set_workers(&workers);
  std::vector<double> psi(n), c0(n), c1(n), M(n, 1.0), G(2 * static_cast<size_t>(n), 0.0);
  std::vector<double> p(2 * static_cast<size_t>(n));
  std::vector<double> alpha(2 * static_cast<size_t>(n) * (steps + 1));
  auto sq = [](double v) { return v * v; };
  auto cost = [&](double t, std::vector<double>& c) {
    for (int i = 0; i < n1; ++i)
      for (int j = 0; j < n1; ++j)
        c[i * n1 + j] = 0.5 * ax.q * (sq(x.at(i) - ax.mean(t)) + sq(x.at(j) - ay.mean(t)));
  };
  for (int i = 0; i < n1; ++i)
    for (int j = 0; j < n1; ++j)
      psi[i * n1 + j] = 0.5 * ax.qT * (sq(x.at(i) - ax.mean(ax.T)) + sq(x.at(j) - ay.mean(ax.T)));
  PlaneLqErrors e;
  for (int k = steps; k >= 0; --k) {
    const double t = k * dt;
    cost(t, c0);
    if (k < steps) {
      cost(t + dt, c1);
      hjb.step(psi.data(), {c1.data(), M.data(), G.data()}, {c0.data(), M.data(), G.data()}, dt);
    }
    hjb.gradient(psi.data(), {c0.data(), M.data(), G.data()}, p.data());
    const double Pt = ax.P(t), reach = 3.0 * std::sqrt(std::max(ax.variance(t), 1e-12));
    for (int i = 0; i < n1; ++i)
      for (int j = 0; j < n1; ++j) {
        const int c = i * n1 + j;
        alpha[(static_cast<size_t>(k) * 2) * n + c] = -p[c];
        alpha[(static_cast<size_t>(k) * 2 + 1) * n + c] = -p[n + c];
        const double dxm = x.at(i) - ax.mean(t), dym = x.at(j) - ay.mean(t);
        if (std::hypot(dxm, dym) < reach)
          e.control =
              std::max({e.control, std::abs(-p[c] + Pt * dxm), std::abs(-p[n + c] + Pt * dym)});
      }
  }
  const double sv = 3.0 * std::sqrt(ax.variance(0.0));
  for (int i = 0; i < n1; ++i)
    for (int j = 0; j < n1; ++j) {
      const double dxm = x.at(i) - ax.mean(0.0), dym = x.at(j) - ay.mean(0.0);
      if (std::hypot(dxm, dym) < sv)
        e.value = std::max(e.value,
                           std::abs(psi[i * n1 + j] -
                                    (0.5 * ax.P(0.0) * (dxm * dxm + dym * dym) + 2.0 * ax.c(0.0))));
    }
  Scenario s = paper_defaults();
  s.geometry.dims = 2;
  s.initial.mean_x = ax.mean0;
  s.initial.mean_y = ay.mean0;
  s.initial.std = ax.std0;
  Grid g;
  g.dims = 2;
  g.space = {x, x};
  std::vector<double> m = initial_density(s, g), b0(2 * static_cast<size_t>(n)), b1(b0.size());
  for (int k = 0; k < steps; ++k) {
    for (int d = 0; d < 2; ++d)
      for (int c = 0; c < n; ++c) {
        const double A = d == 0 ? ax.A : ay.A;
        b0[d * n + c] = A + alpha[(static_cast<size_t>(k) * 2 + d) * n + c];
        b1[d * n + c] = A + alpha[(static_cast<size_t>(k + 1) * 2 + d) * n + c];
      }
    fpk.step(m.data(), b0.data(), b1.data(), dt);
  }
  double s0 = 0.0, s1[2] = {0.0, 0.0}, s2[2] = {0.0, 0.0};
  for (int i = 0; i < n1; ++i)
    for (int j = 0; j < n1; ++j) {
      const double w = m[i * n1 + j];
      s0 += w;
      s1[0] += w * x.at(i);
      s1[1] += w * x.at(j);
      s2[0] += w * x.at(i) * x.at(i);
      s2[1] += w * x.at(j) * x.at(j);
    }
  const double want_mean[2] = {ax.mean(ax.T), ay.mean(ax.T)};
  for (int d = 0; d < 2; ++d) {
    const double mean = s1[d] / s0, var = s2[d] / s0 - mean * mean - x.step * x.step / 12.0;
    e.mean = std::max(e.mean, std::abs(mean - want_mean[d]));
    e.variance = std::max(e.variance, std::abs(var - ax.variance(ax.T)));
  }
  std::printf("plane LQ dx %.4f: value %.3e control %.3e mean %.3e variance %.3e\n", dx, e.value,
              e.control, e.mean, e.variance);
  return e;
}

}  // namespace

TEST(MfgPlaneSlow, LinearQuadraticGamePerAxisConvergesAsOnTheLine) {
  const PlaneLqErrors a = solve_plane_lq(0.2), b = solve_plane_lq(0.1), c = solve_plane_lq(0.05);
  auto order = [](double coarse, double fine) { return std::log2(coarse / fine); };
  std::printf("plane orders value %.2f %.2f control %.2f %.2f mean %.2f %.2f variance %.2f %.2f\n",
              order(a.value, b.value), order(b.value, c.value), order(a.control, b.control),
              order(b.control, c.control), order(a.mean, b.mean), order(b.mean, c.mean),
              order(a.variance, b.variance), order(b.variance, c.variance));
  // The line's bounds (mfg_analytic_test.cpp): value 2, control 3, mean and variance above 4.
  EXPECT_GT(order(a.value, b.value), 1.8);
  EXPECT_GT(order(b.value, c.value), 1.8);
  EXPECT_GT(order(a.control, b.control), 2.7);
  EXPECT_GT(order(b.control, c.control), 2.7);
  for (double o : {order(a.mean, b.mean), order(b.mean, c.mean), order(a.variance, b.variance),
                   order(b.variance, c.variance)})
    EXPECT_GT(o, 4.0);
  EXPECT_LT(c.value, 4e-6);
  EXPECT_LT(c.variance, 2e-6);
}

}  // namespace mfswarm
