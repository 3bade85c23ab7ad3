// The Cucker–Dong repulsion of `cucker_smale`, flown in sub-steps (docs/model.md section 9,
// "Integrator"): a head-on pair stops at the analytic minimum distance of the two-body problem
// (with and without alignment), a crowded flock without noise never gains energy and keeps the
// Cucker–Dong bound, under the paper's noise and OU gusts every speed stays finite and within the
// energy the noise put in, a UAV kicked out of its close pair meets a third one it was not listed
// with, the flight matches a fine fixed-step reference to first order in sim.dt, and the counters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mfswarm/sim/simulate.hpp"
#include "mfswarm/sim/step.hpp"
#include "sim_flock_fixtures.hpp"

namespace mfswarm {
namespace {

using test::Flock;
using test::flock_scene;
using test::scatter_flock;

// The closest approach of a head-on pair on the line (beta = 1/2, gamma of the scene), from the
// scalar ODE of its relative motion: with r the separation and w = dr/dt < 0 while it closes,
// dw/dt = -K_a psi(r) w + 2 K_r r^(1 - 2 theta), so W = w^2 / 2 obeys
// dW/dr = K_a psi(r) sqrt(2 W) + 2 K_r r^(1 - 2 theta), integrated from r_0 down to W = 0 by RK4
// in r on 2^20 steps (the last one bisected). Without alignment it is the closed form
// r^(2 - 2 theta) = r_0^(2 - 2 theta) + (theta - 1) w_0^2 / (2 K_r).
double head_on_minimum(double r0, double w0, double k_a, double gamma, double k_r, double theta) {
  auto slope = [&](double r, double big_w) {
    const double psi = 1.0 / std::sqrt(1.0 / gamma + r * r);
    return k_a * psi * std::sqrt(2.0 * std::max(big_w, 0.0)) +
           2.0 * k_r * std::pow(r, 1.0 - 2.0 * theta);
  };
  // Steps uniform in log r from r_0 down to a floor far below the answer.
  const double floor = 1e-9;
  const int steps = 1 << 20;
  const double q = std::pow(floor / r0, 1.0 / steps);
  double r = r0, big_w = 0.5 * w0 * w0;
  for (int k = 0; k < steps; ++k) {
    const double r1 = r * q, h = r1 - r;  // h < 0
    auto rk4 = [&](double hh) {
      const double k1 = slope(r, big_w), k2 = slope(r + 0.5 * hh, big_w + 0.5 * hh * k1);
      const double k3 = slope(r + 0.5 * hh, big_w + 0.5 * hh * k2),
                   k4 = slope(r + hh, big_w + hh * k3);
      return big_w + hh / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    };
    if (rk4(h) > 0.0) {
      big_w = rk4(h);
      r = r1;
      continue;
    }
    double lo = 0.0, hi = h;  // W(r + lo) > 0 >= W(r + hi)
    for (int b = 0; b < 100; ++b) {
      const double mid = 0.5 * (lo + hi);
      (rk4(mid) > 0.0 ? lo : hi) = mid;
    }
    return r + 0.5 * (lo + hi);
  }
  return floor;
}

// Flies two UAVs head-on (separation r0, closing at w0) and returns the smallest separation the
// sub-steps reached.
double fly_head_on(Scenario s, double r0, double w0, int steps, double* final_speed = nullptr) {
  Flock f(s);
  f.st.x = {-0.5 * r0, 0.5 * r0};
  f.st.vx = {0.5 * w0, -0.5 * w0};
  double closest = r0;
  for (int k = 0; k < steps; ++k) {
    f.step();
    closest = std::min({closest, f.st.cs_closest, f.distance(0, 1)});
    EXPECT_LT(f.st.x[0], f.st.x[1]) << "step " << k;  // they never pass each other
  }
  if (final_speed) *final_speed = f.st.vx[1] - f.st.vx[0];
  EXPECT_EQ(f.st.cs_unresolved, 0);
  return closest;
}

TEST(SimCuckerSmaleRepulsion, HeadOnPairStopsAtTheAnalyticMinimum) {
  // At sim.dt = 5 ms the pair closes 1 cm per step, ten times the 1 mm it stops at (theta = 3/2):
  // one explicit step would jump the encounter. Without alignment the minimum is the closed form
  // (the Cucker–Dong bound K_r / E for theta = 3/2); with it the quadrature above. The tolerance
  // 5e-3 is the step's error: velocity Verlet at h omega <= kappa_omega = 0.03 errs in energy at
  // the turning point by about 1.5 kappa_omega^2 = 1.4e-3, and the alignment's kick is first order
  // in sim.dt (measured: 1.4e-3 and below without alignment, 1.1e-3 with it; 1.4e-2 at 10 ms).
  for (const double theta : {1.5, 2.0}) {
    for (const double k_a : {0.0, 1.0}) {
      Scenario s = flock_scene(2, 1, 0.005, k_a, 1e-3);
      s.sim.cs_repulsion_exponent = theta;
      s.mfg.gamma = 10.0;
      const double r0 = 0.5, w0 = 2.0;
      const double exact = head_on_minimum(r0, w0, k_a, 10.0, 1e-3, theta);
      if (k_a == 0.0) {
        const double closed =
            std::pow(std::pow(r0, 2.0 - 2.0 * theta) + (theta - 1.0) * w0 * w0 / 2e-3,
                     1.0 / (2.0 - 2.0 * theta));
        ASSERT_NEAR(exact / closed, 1.0, 1e-9) << theta;
      }
      double speed = 0.0;
      const double closest = fly_head_on(s, r0, w0, 200, &speed);  // 1 s: in and out again
      EXPECT_NEAR(closest / exact, 1.0, 5e-3) << "theta " << theta << ", K_a " << k_a;
      if (k_a == 0.0) {  // they part with the energy they met with, less the potential left at 1 s
        const double e0 =
            0.25 * w0 * w0 + 1e-3 * std::pow(r0, 2.0 - 2.0 * theta) / (2.0 * theta - 2.0);
        EXPECT_NEAR(0.25 * speed * speed / e0, 1.0, 2e-3) << theta;
      }
    }
  }
}

// The order of UAVs along the line (indices by position).
std::vector<int> line_order(const Flock& f) {
  std::vector<int> order(f.st.n);
  for (int i = 0; i < f.st.n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return f.st.x[a] < f.st.x[b]; });
  return order;
}

TEST(SimCuckerSmaleRepulsion, CrowdedFlockWithoutNoiseKeepsTheCuckerDongBound) {
  // 40 UAVs within about 1 m on the line at 1 m/s, sim.dt = 10 ms: a step moves a UAV 1 cm, as
  // far as the closest pairs are apart. The energy only falls (within the kick's and sub-steps'
  // errors), so no pair comes closer than K_r / E_0, and none passes another.
  Scenario s = flock_scene(40, 1, 0.01, 1.0, 1e-3);
  Flock f(s);
  scatter_flock(f, 1.0, 7);
  const double e0 = f.energy();
  const std::vector<int> order = line_order(f);
  double closest = INFINITY, rise = 0.0;
  for (int k = 0; k < 1000; ++k) {
    f.step();
    closest = std::min({closest, f.st.cs_closest, f.min_distance()});
    rise = std::max(rise, f.energy() / e0 - 1.0);
    ASSERT_EQ(line_order(f), order) << "step " << k;
  }
  EXPECT_LT(rise, 1e-3);
  EXPECT_GE(closest, f.cucker_dong_bound(e0 * (1.0 + 1e-3)));
  EXPECT_LT(f.energy(), 0.5 * e0);  // the alignment dissipates
  EXPECT_EQ(f.st.cs_unresolved, 0);

  // Without the repulsion the same flock's UAVs pass each other.
  s.sim.cs_repulsion = 0.0;
  Flock free(s);
  scatter_flock(free, 1.0, 7);
  for (int k = 0; k < 1000; ++k) free.step();
  EXPECT_NE(line_order(free), order);
}

// Flies a flock under noise phase by phase and returns the largest factor by which the
// deterministic part of a step (the kick and the close pairs' flow) raised the energy, and checks
// each step's speeds against sqrt(2 E) with E the energy the noise has put in so far.
double fly_noisy(Flock& f, int steps, double* work_out) {
  const double e0 = f.energy();
  double work = 0.0, worst = 0.0;  // the noise's work on the potential [m^2/s^2]
  for (int k = 0; k < steps; ++k) {
    const double before = f.energy();
    control_phase(f.p, f.users, f.st);
    const double flown = f.flown_energy();
    worst = std::max(worst, (flown - before) / std::max(before, 1e-300));
    wind_sde_phase(f.p, f.rng, f.st);
    work += f.energy() - flown;
    double mean = 0.0;
    for (double v : f.st.vx) mean += v / f.st.n;
    double fastest = 0.0;
    for (double v : f.st.vx) {
      EXPECT_TRUE(std::isfinite(v)) << "step " << k;
      fastest = std::max(fastest, std::abs(v - mean));
    }
    // |v_i - mean v|^2 / 2 <= E_k <= E_0 + the noise's work (up to the flow's error).
    EXPECT_LE(fastest, std::sqrt(2.0 * (e0 + work) * (1.0 + 1e-2))) << "step " << k;
  }
  *work_out = work;
  return worst;
}

TEST(SimCuckerSmaleRepulsion, NoiseKeepsSpeedsFiniteAndWithinTheEnergyItPutIn) {
  // The paper's position noise (eta = 0.1) and OU gusts (sigma_u = 0.1 m/s, 1 s) on 30 UAVs
  // crowded within about 1 m, K_a = 1, 10 s at sim.dt = 5 ms. The noise moves the UAVs, and a
  // pair it drives together gains the potential energy, which the repulsion turns into speed:
  // the noise's work W. The integrator adds none, so every speed from the mean stays below
  // sqrt(2 (E_0 + W)); W itself has no bound (docs/model.md, "Noise heats a repelling flock").
  for (const WindModel model : {WindModel::brownian, WindModel::ou}) {
    for (const double k_r : {1e-4, 1e-3}) {
      Scenario s = flock_scene(30, 1, 0.005, 1.0, k_r);
      s.wind.model = model;
      s.wind.eta = 0.1;
      s.wind.sigma_u = 0.1;
      s.wind.theta = 1.0;
      Flock f(s);
      scatter_flock(f, 1.0, 11);
      double work = 0.0;
      const double worst = fly_noisy(f, 2000, &work);
      // The alignment's loss outweighs the kick's and sub-steps' errors: measured, no step rose.
      EXPECT_LT(worst, 1e-3) << static_cast<int>(model) << " " << k_r;
      EXPECT_GT(work, 0.0);
      EXPECT_EQ(f.st.cs_unresolved, 0);
    }
  }
}

TEST(SimCuckerSmaleRepulsion, AUavKickedOutOfItsPairMeetsOneItWasNotListedWith) {
  // UAVs 0 and 1 at rest 20 um apart hold K_r / r = 50 m^2/s^2 and fly apart at 7 m/s each, so
  // UAV 1 reaches UAV 2, at rest 10 cm away, within the 20 ms step. On their straight paths (at
  // rest) UAV 2 is farther from UAV 1 than R + e_1 + e_2 = 1.5 R, so only listing UAV 1 again on
  // its new path finds it.
  Flock f(flock_scene(3, 1, 0.02, 0.0, 1e-3));
  f.st.x = {0.0, 2e-5, 0.1};
  f.st.vx = {0.0, 0.0, 0.0};
  ASSERT_LT(1.5 * f.p.cs_near_radius, 0.1);
  const double e0 = f.energy();
  f.step();
  EXPECT_LT(f.st.x[1], f.st.x[2]);  // UAV 1 did not pass through UAV 2
  EXPECT_GT(f.st.vx[2], 1.0);       // which it pushed on
  EXPECT_NEAR(f.energy() / e0, 1.0, 1e-2);
  for (int k = 0; k < 50; ++k) f.step();
  EXPECT_LT(f.st.x[0], f.st.x[1]);
  EXPECT_LT(f.st.x[1], f.st.x[2]);
  EXPECT_NEAR(f.energy() / e0, 1.0, 1e-2);
  EXPECT_EQ(f.st.cs_unresolved, 0);
}

// The full-information flock's ODE with repulsion, dz_i/dt = v_i, dv_i/dt = (K_a / N) sum_j
// psi_ij (v_j - v_i) + K_r sum_j (z_i - z_j) / r_ij^(2 theta) in the plane, by classical RK4 at a
// fixed step (the brute-force twin of the sub-stepped flight).
struct Rk4Flock {
  int n;
  double k_a, k_r, inv_gamma, beta, theta;
  std::vector<double> z;  // x_0, y_0, vx_0, vy_0, x_1, ...
  void rate(const std::vector<double>& u, std::vector<double>& du) const {
    for (int i = 0; i < n; ++i) {
      double ax = 0.0, ay = 0.0;
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        const double dx = u[4 * i] - u[4 * j], dy = u[4 * i + 1] - u[4 * j + 1];
        const double s = dx * dx + dy * dy;
        const double w = k_a / n * std::pow(inv_gamma + s, -beta), f = k_r * std::pow(s, -theta);
        ax += w * (u[4 * j + 2] - u[4 * i + 2]) + f * dx;
        ay += w * (u[4 * j + 3] - u[4 * i + 3]) + f * dy;
      }
      du[4 * i] = u[4 * i + 2];
      du[4 * i + 1] = u[4 * i + 3];
      du[4 * i + 2] = ax;
      du[4 * i + 3] = ay;
    }
  }
  void fly(double t, int steps) {
    const double h = t / steps;
    std::vector<double> k1(z.size()), k2(z.size()), k3(z.size()), k4(z.size()), u(z.size());
    for (int s = 0; s < steps; ++s) {
      rate(z, k1);
      for (std::size_t q = 0; q < z.size(); ++q) u[q] = z[q] + 0.5 * h * k1[q];
      rate(u, k2);
      for (std::size_t q = 0; q < z.size(); ++q) u[q] = z[q] + 0.5 * h * k2[q];
      rate(u, k3);
      for (std::size_t q = 0; q < z.size(); ++q) u[q] = z[q] + h * k3[q];
      rate(u, k4);
      for (std::size_t q = 0; q < z.size(); ++q)
        z[q] += h / 6.0 * (k1[q] + 2.0 * k2[q] + 2.0 * k3[q] + k4[q]);
    }
  }
};

TEST(SimCuckerSmaleRepulsion, FlightMatchesAFineFixedStepReference) {
  // Six UAVs on a 10 cm circle flying at 1 m/s towards points near its centre, K_a = 1,
  // K_r = 1e-3, for 0.1 s: they meet, to 3.3 mm, and part, in sub-steps. The reference is RK4 at
  // 0.4 us (h omega < 1e-3 at the closest approach). The flight's error is first order in sim.dt
  // (the kicks of the far pairs and of the alignment), so it halves with sim.dt (measured:
  // 6.2e-4, 3.1e-4, 1.5e-4 m). Flown on to 0.5 s the six-body scattering amplifies it, and the
  // sub-steps' own error, independent of sim.dt, shows as a floor of 0.4-3 mm.
  const double t = 0.1;
  Scenario s = flock_scene(6, 2, 0.005, 1.0, 1e-3);
  Flock start(s);
  for (int i = 0; i < 6; ++i) {
    const double a = 2.0 * M_PI * i / 6.0 + 0.1 * i * i;
    start.st.x[i] = 0.1 * std::cos(a);
    start.st.y[i] = 0.1 * std::sin(a);
    const double aim = a + M_PI + 0.05 * (i - 2.5);  // towards the centre, a little off
    start.st.vx[i] = std::cos(aim);
    start.st.vy[i] = std::sin(aim);
  }
  Rk4Flock ref{6, 1.0, 1e-3, 1.0 / s.mfg.gamma, s.mfg.beta, s.sim.cs_repulsion_exponent, {}};
  for (int i = 0; i < 6; ++i)
    ref.z.insert(ref.z.end(), {start.st.x[i], start.st.y[i], start.st.vx[i], start.st.vy[i]});
  ref.fly(t, 250000);
  std::vector<double> error;
  for (const double dt : {0.005, 0.0025, 0.00125}) {
    Scenario sd = s;
    sd.sim.dt = dt;
    Flock f(sd);
    f.st.x = start.st.x;
    f.st.y = start.st.y;
    f.st.vx = start.st.vx;
    f.st.vy = start.st.vy;
    double closest = INFINITY;
    for (int k = 0; k < static_cast<int>(std::lround(t / dt)); ++k) {
      f.step();
      closest = std::min({closest, f.st.cs_closest, f.min_distance()});
    }
    double worst = 0.0;
    for (int i = 0; i < 6; ++i)
      worst = std::max(worst, std::hypot(f.st.x[i] - ref.z[4 * i], f.st.y[i] - ref.z[4 * i + 1]));
    error.push_back(worst);
    EXPECT_GT(f.st.cs_substeps, 30);
    EXPECT_LT(closest, 5e-3);
  }
  EXPECT_LT(error[0], 1e-3);
  EXPECT_LT(error[1], 0.6 * error[0]);
  EXPECT_LT(error[2], 0.6 * error[1]);
}

TEST(SimCuckerSmaleRepulsion, CoincidentUavsAreUnresolvedAndCloseOnesAreNot) {
  // Two UAVs at one point have no direction to repel along: their first step is unresolved, and
  // they part without a non-finite value. A pair 0.1 m apart at K_r = 1, sim.dt = 50 ms (where one
  // explicit step would have dt omega = 1.6) is flown in sub-steps, none unresolved.
  Flock same(flock_scene(2, 1, 0.05, 0.0, 1e-3));
  same.st.x = {1.0, 1.0};
  same.st.vx = {0.1, -0.1};
  same.step();
  EXPECT_EQ(same.st.cs_unresolved, 2);
  for (int k = 0; k < 20; ++k) same.step();
  EXPECT_TRUE(std::isfinite(same.st.vx[0]) && std::isfinite(same.st.vx[1]));
  EXPECT_EQ(same.st.cs_unresolved, 2);

  Flock close(flock_scene(2, 1, 0.05, 0.0, 1.0));
  close.st.x = {0.0, 0.1};
  close.step();
  close.step();
  EXPECT_EQ(close.st.cs_unresolved, 0);
  EXPECT_GT(close.st.cs_substeps, 10);
  EXPECT_LT(close.st.vx[0], 0.0);  // pushed apart
  EXPECT_GT(close.st.vx[1], 0.0);
}

}  // namespace
}  // namespace mfswarm
