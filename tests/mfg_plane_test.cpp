// The solver in the plane: 2-D FFT convolutions against the direct sum, cell-integrated kernels,
// the collision functional of a drift-diffused Gaussian against its closed form, pure
// drift-diffusion (Gaussian with variance sigma0^2 + 2 nu t per axis, mass to round-off, m >= 0),
// the per-level control solve's residual, mirror symmetry of the paper plane, and 1 vs 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/mfg/collision.hpp"
#include "mfswarm/mfg/control.hpp"
#include "mfswarm/mfg/convolution.hpp"
#include "mfswarm/mfg/fixed_point.hpp"
#include "mfswarm/mfg/grid.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "mfswarm/mfg/transport.hpp"
#include "mfswarm/mfg/workers.hpp"

namespace mfswarm {
namespace {

// Cell averages of an isotropic Gaussian (mean (mx, my), std sd) on nx x ny cells from (x0, y0).
std::vector<double> gaussian_plane(int nx, int ny, double dx, double dy, double x0, double y0,
                                   double mx, double my, double sd) {
  auto axis = [sd](double lo, double h, double mu) {
    const double r = sd * std::sqrt(2.0);
    return 0.5 * (std::erf((lo + h - mu) / r) - std::erf((lo - mu) / r)) / h;
  };
  std::vector<double> m(static_cast<size_t>(nx) * ny);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      m[static_cast<size_t>(i) * ny + j] = axis(x0 + i * dx, dx, mx) * axis(y0 + j * dy, dy, my);
  return m;
}

Scenario small_plane() {
  Scenario s = paper_defaults();
  s.geometry.dims = 2;
  s.mfg.dx = 6.0;  // 50 x 50 cells
  s.mfg.dt = 0.1;
  s.horizon = 6.0;
  return s;
}

}  // namespace

TEST(MfgPlaneConvolution, FftMatchesDirectSum) {
  for (const auto& [nx, ny] : {std::pair{7, 5}, std::pair{12, 17}}) {
    FftConvolution conv(nx, ny);
    const auto wk = interaction_weights(nx, ny, 0.5, 0.7, 10.0, 0.5);
    const auto wg = gaussian_weights(nx, ny, 0.5, 0.7, 1.25);
    const int k = conv.add_kernel(wk), g = conv.add_kernel(wg);
    const int n = nx * ny;
    std::vector<double> in(n), a(n), b(n);
    for (int i = 0; i < n; ++i) in[i] = std::sin(0.3 * i) + 0.5 * std::cos(1.7 * i * i);
    for (const auto& [id, w] : {std::pair{k, &wk}, std::pair{g, &wg}}) {
      conv.apply(id, in.data(), a.data());
      direct_convolution(*w, in.data(), b.data(), nx, ny);
      double scale = 0.0;
      for (double x : b) scale = std::max(scale, std::abs(x));
      for (int i = 0; i < n; ++i) EXPECT_NEAR(a[i], b[i], 1e-13 * scale) << nx << " " << i;
    }
  }
}

TEST(MfgPlaneConvolution, InputsWithZeroRowsMatchTheDirectSum) {
  // forward() transforms only the rows that hold data, rounded to 8 rows: data at the first and
  // the last rows, in a band in the middle, in one row, in none, and in every row; sizes whose
  // padded rows keep or change FFTW's alignment (ly = 60 and 49, the fallback to all rows).
  for (const auto& [nx, ny] : {std::pair{30, 30}, std::pair{21, 25}}) {
    FftConvolution conv(nx, ny);
    const auto wk = interaction_weights(nx, ny, 0.5, 0.7, 10.0, 0.5);
    const int k = conv.add_kernel(wk);
    const int n = nx * ny;
    for (const auto& [lo, hi] : {std::pair{0, 3}, std::pair{nx - 2, nx}, std::pair{9, 19},
                                 std::pair{13, 14}, std::pair{5, 5}, std::pair{0, nx}}) {
      std::vector<double> in(n, 0.0), a(n), b(n);
      for (int i = lo; i < hi; ++i)
        for (int j = 0; j < ny; ++j) in[i * ny + j] = 1.0 + std::sin(0.3 * (i * ny + j));
      conv.apply(k, in.data(), a.data());
      direct_convolution(wk, in.data(), b.data(), nx, ny);
      double scale = 1e-300;
      for (double x : b) scale = std::max(scale, std::abs(x));
      for (int i = 0; i < n; ++i)
        ASSERT_NEAR(a[i], b[i], 1e-13 * scale) << nx << " rows " << lo << "-" << hi << " " << i;
    }
  }
}

TEST(MfgPlaneConvolution, CellIntegralsMatchClosedForms) {
  // The tensor quadrature of the plane against the Gaussian's closed form (a product of erfs).
  const int nx = 9, ny = 6;
  const auto closed = gaussian_weights(nx, ny, 0.5, 0.8, 1.25);
  const auto quad =
      quadrature_weights(nx, ny, 0.5, 0.8, [](double d) { return std::exp(-d * d / 3.125); });
  ASSERT_EQ(closed.size(), quad.size());
  for (size_t i = 0; i < quad.size(); ++i) EXPECT_NEAR(quad[i], closed[i], 1e-12);
  // 1/K = (0.1 + d^2)^(-1/2): its peak cell against a 4000 x 4000 midpoint sum, and the even
  // symmetry of the layout.
  const auto w = interaction_weights(nx, ny, 1.0, 1.0, 10.0, 0.5);
  double mid = 0.0;
  const int q = 4000;
  for (int a = 0; a < q; ++a)
    for (int b = 0; b < q; ++b) {
      const double x = -0.5 + (a + 0.5) / q, y = -0.5 + (b + 0.5) / q;
      mid += 1.0 / std::sqrt(0.1 + x * x + y * y);
    }
  mid /= static_cast<double>(q) * q;
  const int wy = 2 * ny - 1;
  EXPECT_NEAR(w[static_cast<size_t>(nx - 1) * wy + ny - 1], mid, 1e-6 * mid);
  EXPECT_EQ(w[static_cast<size_t>(nx - 1 + 3) * wy + ny - 1 - 2],
            w[static_cast<size_t>(nx - 1 - 3) * wy + ny - 1 + 2]);
}

namespace {

struct PlaneDrift {
  double var_error[2] = {0.0, 0.0};  // relative error of each axis' variance at T [-]
  double collision_error = 0.0;      // relative, against 1 - exp(-d_s^2 / (4 variance)) [-]
  double mass_error = 0.0, min_m = 0.0;
  std::vector<double> m;
};

// The paper plane's initial Gaussian and wind (-3, 0) with v = 0 for T = 40 s on 1 m cells, on a
// window that holds the density (the walls are 7 std or more away), with `threads` threads.
PlaneDrift drift_diffusion_plane(int threads, double dx, double half_width) {
  Scenario s = paper_defaults();
  s.geometry = {2, 300.0, 40.0, 260.0, 150.0 - half_width, 150.0 + half_width, 100, 2.5};
  s.mfg.dx = dx;
  const Grid g = make_grid(s);
  const int nx = g.space[0].size, ny = g.space[1].size, n = g.cells();
  std::vector<double> m = initial_density(s, g);
  std::vector<double> b(2 * static_cast<size_t>(n), 0.0);
  std::fill(b.begin(), b.begin() + n, s.wind.mean_x);
  const double nu = position_diffusion(s);
  FpkStepper fpk(s.mfg.scheme, nx, ny, g.dx(), g.space[1].step, nu);
  Workers workers(threads);
  fpk.set_workers(&workers);
  for (int k = 0; k < g.steps(); ++k) fpk.step(m.data(), b.data(), b.data(), g.dt());
  const double var = s.initial.std * s.initial.std + 2.0 * nu * s.horizon;
  double s0 = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, lo = 0.0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double w = m[static_cast<size_t>(i) * ny + j], x = g.space[0].at(i),
                   y = g.space[1].at(j);
      s0 += w;
      sx += w * x;
      sy += w * y;
      sxx += w * x * x;
      syy += w * y * y;
      lo = std::min(lo, w);
    }
  PlaneDrift out;
  const double h2 = g.dx() * g.dx() / 12.0;  // a cell's own variance
  out.var_error[0] = std::abs((sxx / s0 - sx * sx / (s0 * s0) - h2) / var - 1.0);
  out.var_error[1] = std::abs((syy / s0 - sy * sy / (s0 * s0) - h2) / var - 1.0);
  const double ds = s.geometry.safety_distance;
  const double cf = collision_fraction(m.data(), nx, ny, g.dx(), g.space[1].step, ds);
  out.collision_error = std::abs(cf / (1.0 - std::exp(-ds * ds / (4.0 * var))) - 1.0);
  out.mass_error = std::abs(s0 * g.cell_volume() - 1.0);
  out.min_m = lo;
  std::printf(
      "plane drift-diffusion dx %.2f: variance errors %.2e %.2e, collision error %.2e, mass "
      "%.1e\n",
      dx, out.var_error[0], out.var_error[1], out.collision_error, out.mass_error);
  out.m = std::move(m);
  return out;
}

}  // namespace

// At dx = 1 m. The collision fraction of the FPK's density at T against the Gaussian's closed form
// to 0.05% (before the functional was sharpened it read 0.55% low, by the cells' dx^2 / 6 per
// axis). (Threads: the whole solve's 1 vs 2 threads test below covers the FPK's lines.)
TEST(MfgPlaneFpk, DriftDiffusionStaysGaussian) {
  const PlaneDrift d = drift_diffusion_plane(2, 1.0, 50.0);
  EXPECT_LT(d.var_error[0], 2e-3);  // std within 0.1%
  EXPECT_LT(d.var_error[1], 2e-3);
  EXPECT_LT(d.collision_error, 5e-4);
  EXPECT_LT(d.mass_error, 1e-12);
  EXPECT_GE(d.min_m, 0.0);
}

TEST(MfgPlaneSlow, DriftDiffusionCollisionFractionWithinHalfAPercent) {
  const PlaneDrift d = drift_diffusion_plane(2, 0.5, 40.0);
  EXPECT_LT(d.collision_error, 1e-4);  // the bound was 0.5% at T = 40 s
  EXPECT_LT(d.var_error[0], 2e-3);
  EXPECT_LT(d.mass_error, 1e-12);
  EXPECT_GE(d.min_m, 0.0);
}

TEST(MfgPlaneControl, DeflatedCgSolvesEachComponent) {
  // One level of the control equation (M - 2 w_f K_m) v = -p per component, checked with the
  // direct convolution.
  const int nx = 14, ny = 11, n = nx * ny;
  const double dx = 1.0, dy = 1.5, w_f = 1.0;
  FftConvolution conv(nx, ny);
  const auto wk = interaction_weights(nx, ny, dx, dy, 10.0, 0.5);
  const int k = conv.add_kernel(wk);
  ControlSolver solver(conv, k, w_f);
  const auto m = gaussian_plane(nx, ny, dx, dy, 0.0, 0.0, 6.0, 8.0, 2.5);
  std::vector<double> s2(n), a(n), p(2 * static_cast<size_t>(n)), v(p.size(), 0.0), q2(p.size());
  direct_convolution(wk, m.data(), s2.data(), nx, ny);
  for (int i = 0; i < n; ++i) {
    s2[i] *= 2.0 * w_f;
    a[i] = 0.3 + 0.01 * (i % 7);
    p[i] = 0.2 * std::sin(0.4 * i);
    p[n + i] = -0.1 + 0.05 * std::cos(0.9 * i);
  }
  std::vector<double> mv(n), kmv(n);
  for (int d = 0; d < 2; ++d) {
    const ControlLevel lev{m.data(), a.data(), s2.data(), p.data() + d * n};
    const ControlResult r = solver.solve(lev, v.data() + d * n, q2.data() + d * n, 1e-12, 500);
    EXPECT_TRUE(r.converged) << d;
    EXPECT_LT(r.residual, 1e-12);
    const double* vd = v.data() + d * n;
    for (int i = 0; i < n; ++i) mv[i] = m[i] * vd[i];
    direct_convolution(wk, mv.data(), kmv.data(), nx, ny);
    double num = 0.0, den = 0.0;
    for (int i = 0; i < n; ++i) {
      const double rho = -p[d * n + i] - (a[i] + s2[i]) * vd[i] + 2.0 * w_f * kmv[i];
      num += m[i] * rho * rho;
      den += m[i] * p[d * n + i] * p[d * n + i];
    }
    EXPECT_LT(std::sqrt(num / den), 1e-10) << d;
  }
}

// The paper plane is symmetric about y = 150 m (users, initial density, wind along x): m is even
// and v_y odd in y - 150 at every level, to round-off.
TEST(MfgPlaneSolve, MirrorSymmetryAboutTheCentreLine) {
  const Scenario s = small_plane();
  const PolicyTable t = solve_mfg(s);
  ASSERT_EQ(t.report.status, SolveStatus::converged);
  const int nx = t.space[0].size, ny = t.space[1].size, n = nx * ny;
  double mmax = 0.0, vmax = 0.0, dm = 0.0, dv = 0.0, vy = 0.0;
  for (int k = 0; k < t.time.size; ++k)
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        const size_t a = static_cast<size_t>(k) * n + i * ny + j;
        const size_t b = static_cast<size_t>(k) * n + i * ny + (ny - 1 - j);
        mmax = std::max(mmax, t.density[a]);
        vmax = std::max({vmax, std::abs(t.velocity[2 * a]), std::abs(t.velocity[2 * a + 1])});
        vy = std::max(vy, std::abs(t.velocity[2 * a + 1]));
        dm = std::max(dm, std::abs(t.density[a] - t.density[b]));
        dv = std::max({dv, std::abs(t.velocity[2 * a + 1] + t.velocity[2 * b + 1]),
                       std::abs(t.velocity[2 * a] - t.velocity[2 * b])});
      }
  std::printf("mirror: max m %.3e, asymmetry %.2e; max |v| %.3e (v_y %.3e), asymmetry %.2e\n", mmax,
              dm, vmax, vy, dv);
  EXPECT_LT(dm, 1e-12 * mmax);
  EXPECT_LT(dv, 1e-9 * vmax);
  EXPECT_GT(vy, 1e-3 * vmax);  // v_y is not trivially zero
}

TEST(MfgPlaneSolve, OneAndTwoThreadsAreBitIdentical) {
  Scenario s = small_plane();
  s.costs.congestion = Congestion::collision;  // every kernel and term
  s.mfg.max_iterations = 4;
  SolveOptions one, two;
  two.threads = 2;
  const PolicyTable a = solve_mfg(s, one), b = solve_mfg(s, two);
  EXPECT_TRUE(a.velocity == b.velocity);
  EXPECT_TRUE(a.density == b.density);
  EXPECT_TRUE(a.value == b.value);
  EXPECT_TRUE(a.grad_psi == b.grad_psi);
  EXPECT_TRUE(a.flock_q == b.flock_q);
  EXPECT_TRUE(a.flock_s == b.flock_s);
  EXPECT_TRUE(a.collision_fraction == b.collision_fraction);
  EXPECT_EQ(a.report.residual_velocity, b.report.residual_velocity);
  EXPECT_TRUE(check(a).empty());
}

// mfg.table_every keeps every k-th level of the same solution.
TEST(MfgPlaneSolve, TableStrideKeepsEveryKthLevel) {
  Scenario s = small_plane();
  const PolicyTable full = solve_mfg(s);
  s.mfg.table_every = 3;
  const PolicyTable sub = solve_mfg(s);
  ASSERT_EQ(sub.time.size, (full.time.size - 1) / 3 + 1);
  EXPECT_DOUBLE_EQ(sub.time.back(), full.time.back());
  const size_t n = static_cast<size_t>(full.cells());
  for (int k = 0; k < sub.time.size; ++k)
    for (size_t i = 0; i < n; ++i) {
      ASSERT_EQ(sub.density[k * n + i], full.density[3 * k * n + i]);
      ASSERT_EQ(sub.velocity[2 * (k * n + i)], full.velocity[2 * (3 * k * n + i)]);
    }
  EXPECT_TRUE(check(sub).empty());
}

// mfg.plain_mixing sets the step of the levels between Anderson's coarse levels: another path
// (other residuals) to the same fixed point.
TEST(MfgPlaneSolve, PlainMixingChangesThePathNotTheFixedPoint) {
  Scenario s = small_plane();
  s.costs.congestion = Congestion::gust;
  s.mfg.anderson_mixing = 0.5;
  SolveOptions o;
  o.anderson_stride = 4;
  const PolicyTable a = solve_mfg(s, o);
  s.mfg.plain_mixing = 0.8;
  const PolicyTable b = solve_mfg(s, o);
  ASSERT_EQ(a.report.status, SolveStatus::converged);
  ASSERT_EQ(b.report.status, SolveStatus::converged);
  ASSERT_GT(a.report.residual_velocity.size(), 1u);
  EXPECT_NE(a.report.residual_velocity[1], b.report.residual_velocity[1]);
  double dv = 0.0, vmax = 0.0;
  for (size_t i = 0; i < a.velocity.size(); ++i) {
    dv = std::max(dv, std::abs(a.velocity[i] - b.velocity[i]));
    vmax = std::max(vmax, std::abs(a.velocity[i]));
  }
  EXPECT_LT(dv, 1e-4 * vmax);
  std::printf("plain mixing 0.5 / 0.8: %d / %d iterations, max |dv| %.2e of %.2e m/s\n",
              a.report.iterations, b.report.iterations, dv, vmax);
}

}  // namespace mfswarm
