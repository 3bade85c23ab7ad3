// Solver operators: FFT convolution against its direct twin, the cell-integrated kernels, mass and
// positivity of the FPK, duality of the upwind pair, the control solve's residual.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/core/units.hpp"
#include "mfswarm/mfg/anderson.hpp"
#include "mfswarm/mfg/control.hpp"
#include "mfswarm/mfg/convolution.hpp"
#include "mfswarm/mfg/transport.hpp"

namespace mfswarm {
namespace {

std::vector<double> gaussian_cells(int n, double dx, double x0, double mu, double sd) {
  std::vector<double> m(n);
  for (int i = 0; i < n; ++i) {
    const double lo = x0 + i * dx, hi = lo + dx;
    m[i] = 0.5 *
           (std::erf((hi - mu) / (sd * std::sqrt(2.0))) -
            std::erf((lo - mu) / (sd * std::sqrt(2.0)))) /
           dx;
  }
  return m;
}

double mass(const std::vector<double>& m, double dx) {
  double s = 0.0;
  for (double v : m) s += v * dx;
  return s;
}

}  // namespace

TEST(MfgConvolution, FftMatchesDirectSum) {
  for (int n : {7, 64, 301}) {
    FftConvolution conv(n);
    const std::vector<double> w = interaction_weights(n, 0.5, 10.0, 0.5);
    const int id = conv.add_kernel(w);
    std::vector<double> in(n), a(n), b(n);
    for (int i = 0; i < n; ++i) in[i] = std::sin(0.3 * i) + 0.5 * std::cos(1.7 * i * i);
    conv.apply(id, in.data(), a.data());
    direct_convolution(w, in.data(), b.data(), n);
    double scale = 0.0;
    for (double x : b) scale = std::max(scale, std::abs(x));
    // Round-off of a length-L FFT: a few eps * log2 L relative to the largest output.
    for (int i = 0; i < n; ++i) EXPECT_NEAR(a[i], b[i], 1e-13 * scale) << n << " " << i;
  }
}

TEST(MfgConvolution, KernelStoredOnceServesManyInputs) {
  const int n = 50;
  FftConvolution conv(n);
  const std::vector<double> wk = interaction_weights(n, 1.0, 1.0, 0.5);
  const std::vector<double> wg = gaussian_weights(n, 1.0, 1.25);
  const int k = conv.add_kernel(wk), g = conv.add_kernel(wg);
  std::vector<double> in(n, 0.0), out(n), ref(n);
  in[10] = 1.0;
  in[40] = -2.0;
  conv.forward(in.data());
  conv.inverse(g, out.data());
  direct_convolution(wg, in.data(), ref.data(), n);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(out[i], ref[i], 1e-13);
  conv.inverse(k, out.data());
  direct_convolution(wk, in.data(), ref.data(), n);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(out[i], ref[i], 1e-13);
}

TEST(MfgConvolution, CellIntegralsMatchQuadrature) {
  // Closed forms (asinh, erf) against composite Gauss-Legendre of the point kernel.
  const int n = 40;
  for (double gamma : {0.1, 1.0, 10.0}) {
    const double eps = 1.0 / gamma;
    const auto a = interaction_weights(n, 0.5, gamma, 0.5);
    const auto q =
        quadrature_weights(n, 0.5, [eps](double d) { return 1.0 / std::sqrt(eps + d * d); });
    for (int i = 0; i < 2 * n - 1; ++i) EXPECT_NEAR(a[i], q[i], 1e-10 * a[n - 1]);
  }
  const auto g = gaussian_weights(n, 0.5, 1.25);
  const auto gq = quadrature_weights(n, 0.5, [](double d) { return std::exp(-d * d / 3.125); });
  for (int i = 0; i < 2 * n - 1; ++i) EXPECT_NEAR(g[i], gq[i], 1e-12);
  // The peak cell of gamma = 10 integrates 1/K over [-dx/2, dx/2]: 2 asinh(0.25 sqrt 10) / 1.
  EXPECT_NEAR(interaction_weights(n, 0.5, 10.0, 0.5)[n - 1],
              2.0 * std::asinh(0.25 * std::sqrt(10.0)), 1e-14);
}

TEST(MfgFpk, MassAndPositivityToRoundOff) {
  // A sharp block pushed into a wall by a strong, varying drift: every scheme keeps the mass to
  // round-off and m >= 0 (the block's edges make WENO and MUSCL reconstructions overshoot).
  const int n = 200;
  const double dx = 0.1;
  for (FpkScheme sch : {FpkScheme::upwind, FpkScheme::muscl, FpkScheme::weno5}) {
    std::vector<double> m(n, 0.0), b0(n), b1(n);
    for (int i = 80; i < 100; ++i) m[i] = 0.5;
    for (int i = 0; i < n; ++i) {
      b0[i] = -3.0 + std::sin(0.1 * i);
      b1[i] = -3.0 + std::cos(0.07 * i);
    }
    const double m_start = mass(m, dx);
    FpkStepper step(sch, n, dx, 0.005);
    double lowest = 0.0;
    for (int k = 0; k < 300; ++k) {
      step.step(m.data(), b0.data(), b1.data(), 0.02);
      for (double v : m) lowest = std::min(lowest, v);
    }
    // 300 steps x 3 stages, each exact up to a few eps of the mass.
    EXPECT_NEAR(mass(m, dx), m_start, 1e-13) << static_cast<int>(sch);
    EXPECT_GE(lowest, 0.0) << static_cast<int>(sch);
    EXPECT_GT(m[0], 0.1) << "the block reached the wall";
  }
}

TEST(MfgFpk, UpwindStepIsTheTransposeOfTheLinearisedHjb) {
  // <FPK(m), w> = <m, HJB_lin(w)>: with H = c + A p - (p - G)^2 / (2M) and c = 0, the upwind
  // HJB step at psi = w advances along b = A + (G - p)/M. Linearising at a field whose drift
  // has one sign per cell, the duality holds exactly for the step's drift.
  const int n = 60;
  const double dx = 0.5, dt = 0.05, nu = 0.005;
  std::vector<double> m(n), w(n), b(n), c(n, 0.0), M(n, 1.0), G(n), fm(n), hw(n);
  for (int i = 0; i < n; ++i) {
    m[i] = 1.0 + std::sin(0.2 * i);
    w[i] = 0.01 * std::cos(0.15 * i);        // small, so b is dominated by A + G
    b[i] = -3.0 + 4.0 * std::sin(0.11 * i);  // both signs
    G[i] = b[i] + 3.0;                       // A = -3: b = A + G when p = 0
  }
  FpkStepper fpk(FpkScheme::upwind, n, dx, nu);
  fpk.euler(m.data(), b.data(), dt, fm.data());
  // The linear HJB with the same frozen drift: H(p) = b p exactly when M is large; use the
  // transport form directly: w + dt (b+ D+ w + b- D- w + nu lap w).
  for (int i = 0; i < n; ++i) {
    const double wl = w[std::max(i - 1, 0)], wr = w[std::min(i + 1, n - 1)];
    const double dp = (wr - w[i]) / dx, dm = (w[i] - wl) / dx;
    hw[i] = w[i] + dt * (std::max(b[i], 0.0) * dp + std::min(b[i], 0.0) * dm +
                         nu * (wr - 2.0 * w[i] + wl) / (dx * dx));
  }
  double lhs = 0.0, rhs = 0.0;
  for (int i = 0; i < n; ++i) {
    lhs += fm[i] * w[i];
    rhs += m[i] * hw[i];
  }
  EXPECT_NEAR(lhs, rhs, 1e-14 * std::abs(lhs));
  // The HJB stepper's upwind step is that transport for a large M (p's own effect vanishes).
  const double big = 1e6;
  std::vector<double> Mbig(n, big), Gbig(n), psi(w), late_c(n, 0.0);
  for (int i = 0; i < n; ++i) Gbig[i] = (b[i] + 3.0) * big;
  HjbStepper hjb(FpkScheme::upwind, n, dx, nu, -3.0);
  const HamiltonianLevel lev{late_c.data(), Mbig.data(), Gbig.data()};
  hjb.step(psi.data(), lev, lev, dt);
  // H(p) = A p - (p - G)^2/(2M) = A p - G^2/(2M) + p G / M - p^2/(2M): the constant -G^2/(2M)
  // shifts psi by dt G^2/(2M) and the quadratic term is below 1e-11; (p - G)^2 loses about
  // eps G^2 / (2M) ~ 1e-9 to rounding.
  for (int i = 0; i < n; ++i) {
    const double shift = dt * (Gbig[i] * Gbig[i] / (2.0 * big));
    EXPECT_NEAR(psi[i] + shift, hw[i], 1e-8) << i;
  }
}

TEST(MfgControl, DeflatedCgSolvesTheLevelEquation) {
  // Paper-like level: gamma = 10, Gaussian swarm, a = 0.29 (Mbit/s), and a -> 0 (bit/s units).
  const int n = 200;
  const double dx = 0.5;
  FftConvolution conv(n);
  const int k = conv.add_kernel(interaction_weights(n, dx, 10.0, 0.5));
  const std::vector<double> m = gaussian_cells(n, dx, 0.0, 50.0, std::sqrt(30.0));
  std::vector<double> s2(n), p(n);
  conv.apply(k, m.data(), s2.data());
  for (int i = 0; i < n; ++i) {
    s2[i] *= 2.0;
    p[i] = 1e-3 * std::sin(0.05 * i) + 2e-4;
  }
  for (double a0 : {0.29, 0.29e-6}) {
    std::vector<double> a(n, a0), v(n, 0.0), q2(n);
    ControlSolver solver(conv, k, 1.0);
    const ControlLevel lev{m.data(), a.data(), s2.data(), p.data()};
    const ControlResult r = solver.solve(lev, v.data(), q2.data(), 1e-12, 200);
    EXPECT_TRUE(r.converged) << a0 << " residual " << r.residual;
    EXPECT_LT(r.iterations, 60) << a0;
    // Independent check of the equation, cell by cell: M v - 2 w_f Q = -p.
    std::vector<double> mv(n), q(n);
    for (int i = 0; i < n; ++i) mv[i] = m[i] * v[i];
    direct_convolution(interaction_weights(n, dx, 10.0, 0.5), mv.data(), q.data(), n);
    double worst = 0.0, scale = 0.0;
    for (int i = 0; i < n; ++i) {
      worst = std::max(worst, std::abs((a[i] + s2[i]) * v[i] - 2.0 * q[i] + p[i]));
      scale = std::max({scale, std::abs(p[i]), std::abs((a[i] + s2[i]) * v[i])});
    }
    EXPECT_LT(worst, 1e-9 * scale) << a0;
    // The exact identity <a v> = -<p>.
    double sav = 0.0, sp = 0.0;
    for (int i = 0; i < n; ++i) {
      sav += m[i] * a[i] * v[i];
      sp += m[i] * p[i];
    }
    EXPECT_NEAR(sav, -sp, 1e-9 * std::abs(sp));
  }
}

TEST(MfgControl, WeZeroGivesTheMinimumNormSolution) {
  // a = 0: singular up to constants. With p = 0 the solution is v = 0 (pure wind drift); with a
  // consistent p (<p> = 0) the solver returns the member with <v> = 0.
  const int n = 120;
  const double dx = 0.5;
  FftConvolution conv(n);
  const int k = conv.add_kernel(interaction_weights(n, dx, 1.0, 0.5));
  const std::vector<double> m = gaussian_cells(n, dx, 0.0, 30.0, 4.0);
  std::vector<double> s2(n), a(n, 0.0), p(n, 0.0), v(n, 0.7), q2(n);
  conv.apply(k, m.data(), s2.data());
  for (double& x : s2) x *= 2.0;
  ControlSolver solver(conv, k, 1.0);
  const ControlLevel lev{m.data(), a.data(), s2.data(), p.data()};
  ControlResult r = solver.solve(lev, v.data(), q2.data(), 1e-12, 100);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(v[i], 0.0, 1e-12);
  double smp = 0.0;
  for (int i = 0; i < n; ++i) p[i] = 1e-3 * (i * dx - 30.0) * (m[i] > 0.0);
  for (int i = 0; i < n; ++i) smp += m[i] * p[i];
  double sm = 0.0;
  for (int i = 0; i < n; ++i) sm += m[i];
  for (int i = 0; i < n; ++i) p[i] -= smp / sm;  // make <p> = sum m p = 0
  std::fill(v.begin(), v.end(), 0.3);
  r = solver.solve(lev, v.data(), q2.data(), 1e-10, 200);
  EXPECT_TRUE(r.converged) << r.residual;
  double smv = 0.0;
  for (int i = 0; i < n; ++i) smv += m[i] * v[i];
  EXPECT_NEAR(smv, 0.0, 1e-12);
}

TEST(MfgAnderson, AcceleratesALinearFixedPoint) {
  // x = B x + c with B symmetric, eigenvalues spread over [-0.3, 0.97]: Picard contracts by 0.97
  // per step (measured 457 steps to 1e-10); Anderson, a GMRES in disguise, needs far fewer
  // (measured 65 with window 10, 40 with window 20, i.e. about n = 40 as GMRES). The window is
  // shorter than the run, so the circular history and its running right-hand sides are used.
  const int n = 40;
  std::vector<double> lam(n), c(n);
  for (int i = 0; i < n; ++i) {
    lam[i] = -0.3 + 1.27 * i / (n - 1);  // in a sine basis: B = S diag(lam) S^T
    c[i] = std::cos(0.3 * i);
  }
  auto apply = [&](const std::vector<double>& x) {
    std::vector<double> y(n, 0.0), z(n, 0.0);
    const double norm = std::sqrt(2.0 / (n + 1));
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < n; ++i) z[k] += norm * std::sin(kPi * (i + 1) * (k + 1) / (n + 1)) * x[i];
    for (int k = 0; k < n; ++k) z[k] *= lam[k];
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k) y[i] += norm * std::sin(kPi * (i + 1) * (k + 1) / (n + 1)) * z[k];
    for (int i = 0; i < n; ++i) y[i] += c[i];
    return y;
  };
  auto run = [&](int window, double beta) {
    Anderson acc(n, window, beta);
    std::vector<double> x(n, 0.0);
    for (int it = 1; it <= 2000; ++it) {
      const std::vector<double> fx = apply(x);
      double r = 0.0;
      for (int i = 0; i < n; ++i) r = std::max(r, std::abs(fx[i] - x[i]));
      if (r < 1e-10) return it;
      acc.update(x, fx);
    }
    return 2001;
  };
  const int picard = run(0, 1.0), anderson = run(10, 1.0), wide = run(20, 1.0);
  EXPECT_GT(picard, 400);
  EXPECT_LT(anderson, 80);
  EXPECT_LE(wide, 45);
}

}  // namespace mfswarm
