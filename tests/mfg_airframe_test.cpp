// The game with an airframe's non-quadratic running cost (airframe/hamiltonian.hpp): the
// discrete duality of the FPK and the linearised HJB on the line and in the plane, mass and
// positivity of a solve, and the HJB's convergence to a one-UAV problem solved by Pontryagin's
// principle (convex loiter and the relaxed, hovering curve).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "airframe_fixtures.hpp"
#include "mfswarm/airframe/hamiltonian.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/mfg/grid.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "mfswarm/mfg/transport.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::zeng;

// The transport of the linearised upwind HJB at frozen coefficients, per axis a:
//   w + dt (sum_a (cp_a D_a+ w + cm_a D_a- w) + nu Lap w),
// D+- one-sided differences with mirror ghosts (0 at the walls). Line: cp = b+, cm = b- (Godunov);
// plane: cp = (b + alpha)/2, cm = (b - alpha)/2 (Lax–Friedrichs).
std::vector<double> transport(const std::vector<double>& w, int nx, int ny, double h, double nu,
                              double dt, const std::vector<double>& cp,
                              const std::vector<double>& cm) {
  const int n = nx * ny;
  std::vector<double> out(n);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const int c = i * ny + j;
      double acc = 0.0;
      for (int a = 0; a < (ny > 1 ? 2 : 1); ++a) {
        const bool x = a == 0;
        const int k = x ? i : j, len = x ? nx : ny, stride = x ? ny : 1;
        const double up = k + 1 < len ? w[c + stride] : w[c];
        const double down = k > 0 ? w[c - stride] : w[c];
        acc += cp[a * n + c] * (up - w[c]) / h + cm[a * n + c] * (w[c] - down) / h +
               nu * (up - 2.0 * w[c] + down) / (h * h);
      }
      out[c] = w[c] + dt * acc;
    }
  return out;
}

void expect_duality(int nx, int ny) {
  const int n = nx * ny, dims = ny > 1 ? 2 : 1;
  const double h = 1.0, nu = 0.01, dt = 0.005, ax = -2.0, ay = dims == 2 ? 0.7 : 0.0;
  const FlightModel f(zeng(30.0), 1.0);
  const auto ham = make_hamiltonian(f);
  std::vector<double> psi(n), c(n, 1.0), q(n), G(dims * n), k(n), m(n), w(n);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const int cell = i * ny + j;
      psi[cell] =
          3.0 * std::sin(0.13 * i) + 0.01 * i * i + (dims == 2 ? 2.0 * std::cos(0.17 * j) : 0.0);
      q[cell] = 0.3 + 0.1 * std::sin(0.3 * i + j);
      k[cell] = 0.2 + 0.05 * std::cos(0.2 * i);
      G[cell] = 0.5 * std::sin(0.21 * i);
      if (dims == 2) G[n + cell] = 0.4 * std::cos(0.19 * j);
      m[cell] = 1.0 + std::sin(0.2 * i) * std::cos(0.3 * j);
      w[cell] = std::cos(0.11 * i + 0.07 * j);
    }
  HjbStepper hjb(FpkScheme::upwind, nx, ny, h, h, nu, ax, ay);
  hjb.set_hamiltonian(ham.get());
  const HamiltonianLevel lev{c.data(), q.data(), G.data(), k.data()};
  // The selected gradient, the drift there and the flux's coefficients.
  std::vector<double> p(dims * n), b(dims * n), cp(dims * n), cm(dims * n);
  hjb.gradient(psi.data(), lev, p.data());
  for (int cell = 0; cell < n; ++cell) {
    double ux, uy;
    ham->velocity(k[cell], q[cell], G[cell] - p[cell], dims == 2 ? G[n + cell] - p[n + cell] : 0.0,
                  ux, uy);
    b[cell] = ax + ux;
    if (dims == 2) b[n + cell] = ay + uy;
  }
  const double alpha[2] = {std::abs(ax) + ham->speed_cap(), std::abs(ay) + ham->speed_cap()};
  for (int a = 0; a < dims; ++a)
    for (int cell = 0; cell < n; ++cell) {
      const double v = b[a * n + cell];
      cp[a * n + cell] = dims == 1 ? std::max(v, 0.0) : 0.5 * (v + alpha[a]);
      cm[a * n + cell] = dims == 1 ? std::min(v, 0.0) : 0.5 * (v - alpha[a]);
    }
  // 1. The HJB step's derivative along w is that transport (central differences in psi).
  const double eps = 1e-6;
  std::vector<double> hi(psi), lo(psi);
  for (int cell = 0; cell < n; ++cell) hi[cell] += eps * w[cell], lo[cell] -= eps * w[cell];
  ASSERT_EQ(hjb.step(hi.data(), lev, lev, dt), 1);
  ASSERT_EQ(hjb.step(lo.data(), lev, lev, dt), 1);
  const std::vector<double> tw = transport(w, nx, ny, h, nu, dt, cp, cm);
  for (int cell = 0; cell < n; ++cell)
    EXPECT_NEAR((hi[cell] - lo[cell]) / (2.0 * eps), tw[cell], 1e-6) << cell;
  // 2. The FPK's forward-Euler stage with the same drift is its exact transpose.
  FpkStepper fpk(FpkScheme::upwind, nx, ny, h, h, nu);
  if (dims == 2) fpk.set_rusanov(alpha[0], alpha[1]);
  std::vector<double> fm(n);
  fpk.euler(m.data(), b.data(), dt, fm.data());
  double lhs = 0.0, rhs = 0.0, scale = 0.0;
  for (int cell = 0; cell < n; ++cell) {
    lhs += fm[cell] * w[cell];
    rhs += m[cell] * tw[cell];
    scale += std::abs(m[cell] * tw[cell]);
  }
  EXPECT_NEAR(lhs, rhs, 1e-14 * scale);
}

TEST(MfgAirframe, FpkIsTheAdjointOfTheLinearisedHjbOnTheLine) { expect_duality(60, 1); }
TEST(MfgAirframe, FpkIsTheAdjointOfTheLinearisedHjbInThePlane) { expect_duality(24, 20); }

void expect_mass_and_positivity(Scenario s) {
  const PolicyTable t = solve_mfg(s, {});
  ASSERT_NE(t.report.status, SolveStatus::diverged) << t.report.failure;
  const int n = t.cells();
  const double cell = t.space[0].step * (t.dims == 2 ? t.space[1].step : 1.0);
  double worst = 0.0, least = 1.0;
  for (int k = 0; k < t.time.size; ++k) {
    double mass = 0.0;
    for (int i = 0; i < n; ++i) {
      const double m = t.density[static_cast<size_t>(k) * n + i];
      mass += m * cell;
      least = std::min(least, m);
    }
    worst = std::max(worst, std::abs(mass - 1.0));
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_GE(least, 0.0);
  double vmax = 0.0;
  for (double v : t.velocity) vmax = std::max(vmax, std::abs(v));
  EXPECT_LE(vmax, 30.0);  // the airframe's speed bound
}

TEST(MfgAirframe, RotarySolveKeepsMassAndPositivityOnTheLine) {
  for (const char* scheme : {"weno5", "upwind"})
    expect_mass_and_positivity(load_scenario_file(
        test::quick(), {"airframe.model=rotary_wing", std::string("mfg.scheme=") + scheme}));
}

TEST(MfgAirframe, RotarySolveKeepsMassAndPositivityInThePlane) {
  for (const char* scheme : {"weno5", "upwind"})
    expect_mass_and_positivity(load_scenario_file(
        (test::source_dir() / "configs" / "paper_plane.yaml").string(),
        {"airframe.model=rotary_wing", std::string("mfg.scheme=") + scheme, "mfg.dx=10",
         "time.horizon=4", "mfg.coarse_grids=0", "mfg.max_iterations=30"}));
}

TEST(MfgAirframe, RotaryPlaneSolveIsBitIdenticalOnOneAndTwoThreads) {
  const Scenario s = load_scenario_file(
      (test::source_dir() / "configs" / "paper_plane.yaml").string(),
      {"airframe.model=rotary_wing", "mfg.dx=10", "time.horizon=4", "mfg.coarse_grids=0"});
  SolveOptions one, two;
  two.threads = 2;
  const PolicyTable a = solve_mfg(s, one), b = solve_mfg(s, two);
  ASSERT_EQ(a.report.iterations, b.report.iterations);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.density, b.density);
  EXPECT_EQ(a.value, b.value);
}

// One UAV, no flocking (q = 0, G = 0), no noise, a flat running cost c0 + k dPi(|u|) and the
// terminal cost qT (x - x0)^2 / 2 with wind A. Pontryagin: the costate is constant, so the
// optimal control is a constant u, and from (t, x) with tau = T - t
//   V(t, x) = min over |u| <= V_cap of tau (c0 + k conv dPi(|u|)) + qT (x + (u + A) tau - x0)^2 /
//   2,
// conv dPi the convex envelope (the relaxed control where dPi dips: a hovering rotor).
struct OneUav {
  double c0 = 1.0, k = 0.05, qT = 0.004, x0 = 300.0, A = -1.0, T = 20.0;
};

double envelope(const PowerCurve& c, double v) {
  // dPi concave then convex (power_curve.hpp): its even envelope is flat below its least point.
  const double floor_v =
      c.least_speed() < c.cap() && c.delta(c.least_speed()).p < 0.0 ? c.least_speed() : 0.0;
  return c.delta(std::max(std::abs(v), floor_v)).p;
}

struct Optimum {
  double value = 0.0, control = 0.0;
};

Optimum pontryagin(const OneUav& o, const PowerCurve& c, double x, double tau) {
  auto cost = [&](double u) {
    const double e = x + (u + o.A) * tau - o.x0;
    return tau * (o.c0 + o.k * envelope(c, u)) + 0.5 * o.qT * e * e;
  };
  const double u = minimise_scan(cost, -c.cap(), c.cap(), 4001);
  return {cost(u), u};
}

struct Errors {
  double value = 0.0, control = 0.0;
};

// The largest errors of psi(0, x) and of the control over x in [200, 400] for cells of h on
// [0, 600] (the walls are beyond the characteristics' reach from there); the control only where
// it is not relaxed (|u| beyond the dithering speed).
Errors hjb_error(const OneUav& o, const FlightModel& f, double h) {
  const auto ham = make_hamiltonian(f);
  const int n = static_cast<int>(std::lround(600.0 / h));
  HjbStepper hjb(FpkScheme::weno5, n, h, 0.0, o.A);
  hjb.set_hamiltonian(ham.get());
  std::vector<double> psi(n), c(n, o.c0), q(n, 0.0), G(n, 0.0), k(n, o.k);
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) * h - o.x0;
    psi[i] = 0.5 * o.qT * x * x;
  }
  const HamiltonianLevel lev{c.data(), q.data(), G.data(), k.data()};
  const int steps = static_cast<int>(std::lround(o.T / 0.1));
  for (int s = 0; s < steps; ++s) hjb.step(psi.data(), lev, lev, o.T / steps);
  std::vector<double> p(n);
  hjb.gradient(psi.data(), lev, p.data());
  const double dither = f.relaxed() ? f.curve().least_speed() + 0.5 : 0.0;
  Errors e;
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) * h;
    if (x < 200.0 || x > 400.0) continue;
    const Optimum best = pontryagin(o, f.curve(), x, o.T);
    e.value = std::max(e.value, std::abs(psi[i] - best.value));
    double u, uy;
    ham->velocity(o.k, 0.0, -p[i], 0.0, u, uy);
    if (std::abs(best.control) > dither)
      e.control = std::max(e.control, std::abs(u - best.control));
  }
  return e;
}

TEST(MfgAirframe, HjbConvergesToPontryaginsOneUavValue) {
  const OneUav o;
  for (double radius : {30.0, 0.0}) {  // a convex loiter; hovering, whose optimum is relaxed
    const FlightModel f(zeng(radius), 1.0);
    const Errors r4 = hjb_error(o, f, 4.0), r2 = hjb_error(o, f, 2.0), r1 = hjb_error(o, f, 1.0);
    const double e4 = r4.value, e2 = r2.value, e1 = r1.value;
    // The control of the scan's resolution (1e-2 m/s over +-V_cap) once converged.
    EXPECT_LT(r1.control, r4.control + 1e-9) << radius;
    EXPECT_LT(r1.control, 2e-2) << radius;
    std::printf("one UAV, loiter %g m: control errors %.3g %.3g %.3g m/s\n", radius, r4.control,
                r2.control, r1.control);
    // V spans about tau c0 + qT 100^2 / 2 = 40 over the interval.
    // Measured: 3.0e-4, 1.8e-5, 9e-7 (fourth order) for the loiter; 1.6e-2, 4.0e-3, 1.0e-3
    // (second order, the relaxed value's kinks) hovering.
    const double order = radius > 0.0 ? 3.5 : 1.8;
    EXPECT_LT(e2, e4 / std::pow(2.0, order)) << radius;
    EXPECT_LT(e1, e2 / std::pow(2.0, order)) << radius;
    EXPECT_LT(e1, 2e-3) << radius << ": " << e4 << " " << e2 << " " << e1;
    std::printf("one UAV, loiter %g m: errors %.3g %.3g %.3g at h = 4, 2, 1 m\n", radius, e4, e2,
                e1);
  }
}

}  // namespace
}  // namespace mfswarm
