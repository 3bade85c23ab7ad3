// `cucker_smale` control (docs/model.md section 9): without noise, wind or repulsion the velocity
// spread decays as the theory says (two agents: the invariant u + K_a asinh(sqrt(gamma) r) and the
// rate K_a psi(0); N agents: the Laplacian bound at the flock's diameter); with repulsion no pair
// comes closer than the Cucker–Dong energy bound; edges turn the velocity; 1 and 2 threads give the
// same bits. The sub-stepped repulsion has its own tests (sim_cucker_smale_repulsion_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "mfswarm/sim/simulate.hpp"
#include "mfswarm/sim/step.hpp"
#include "sim_fixtures.hpp"
#include "sim_flock_fixtures.hpp"

namespace mfswarm {
namespace {

using test::Flock;
using test::flock_scene;
using test::scatter_flock;

TEST(SimCuckerSmale, TwoAgentsKeepTheirInvariantAndStopWhereTheoryPutsThem) {
  // Line, beta = 1/2, gamma = 1: with u = v_1 - v_2 and r = x_1 - x_2, u' = -K_a psi(r) r', so
  // u + K_a asinh(r) is constant and the pair stops at r_inf = sinh(u_0 / K_a + asinh(r_0)).
  const double k = 1.0, dt = 1e-3;
  Flock f(flock_scene(2, 1, dt, k, 0.0));
  f.p.cs_beta = 0.5;
  f.p.cs_inv_gamma = 1.0;
  f.st.x = {0.0, 5.0};
  f.st.vx = {1.0, -1.0};
  const double r0 = -5.0, u0 = 2.0;
  const double invariant = u0 + k * std::asinh(r0);
  const double r_inf = std::sinh(invariant / k);  // -0.317 m
  double worst = 0.0;
  for (int step = 0; step < 20000; ++step) {  // 20 s
    f.step();
    const double u = f.st.vx[0] - f.st.vx[1], r = f.st.x[0] - f.st.x[1];
    worst = std::max(worst, std::abs(u + k * std::asinh(r) - invariant));
  }
  EXPECT_LT(worst, 1e-3);  // first order in dt: 3.9e-4
  EXPECT_NEAR(f.st.x[0] - f.st.x[1], r_inf, 1e-3);
  EXPECT_LT(std::abs(f.st.vx[0] - f.st.vx[1]), 1e-6);
  EXPECT_NEAR(f.st.vx[0] + f.st.vx[1], 0.0, 1e-14);  // the mean velocity is conserved
}

TEST(SimCuckerSmale, TwoAgentsWithAConstantKernelDecayAtRateKPsi) {
  // gamma = 1e-8: psi = (1e8 + r^2)^-1/2 = 1e-4 (1 - 5e-9 r^2 ..), constant to 1e-6 for r < 10 m.
  // (K_a / N) sum_j with N = 2 gives u' = -K_a psi u: u(t) = u_0 exp(-K_a psi t) in the limit, and
  // each explicit step multiplies u by exactly 1 - dt K_a psi.
  const double k = 1e4, dt = 1e-3, psi = 1e-4;
  Flock f(flock_scene(2, 1, dt, k, 0.0));
  f.p.cs_beta = 0.5;
  f.p.cs_inv_gamma = 1e8;
  f.st.x = {0.0, 1.0};
  f.st.vx = {0.5, -0.5};
  for (int step = 0; step < 5000; ++step) f.step();  // t = 5 s after 4999 velocity steps
  const double u = f.st.vx[0] - f.st.vx[1];
  const double steps = 4999.0, t = steps * dt;
  EXPECT_NEAR(u / std::pow(1.0 - dt * k * psi, steps), 1.0, 1e-6);
  EXPECT_NEAR(u / std::exp(-k * psi * t), 1.0, 3e-3);                // the ODE's rate, to O(dt)
  EXPECT_GT(std::abs(u / std::exp(-2.0 * k * psi * t) - 1.0), 1.0);  // not twice the rate
}

TEST(SimCuckerSmale, SpreadDecaysAtLeastAtTheLaplacianRateOfTheDiameter) {
  // Every weight is >= psi(D), D the flock's diameter, so the explicit step (dt K_a psi(0) <= 1)
  // shrinks sum_i |v_i - mean|^2 by at least (1 - dt K_a psi(D))^2; beta = 0.3 < 1/2 (SLEEF's
  // exp-log path), 40 UAVs in the plane.
  const double k = 2.0, dt = 0.01, beta = 0.3, gamma = 1.0;
  Flock f(flock_scene(40, 2, dt, k, 0.0));
  f.p.cs_beta = beta;
  f.p.cs_inv_gamma = 1.0 / gamma;
  scatter_flock(f, 5.0, 3);
  const double v0 = f.spread();
  f.step();               // step 0 keeps the drawn velocities
  double rate_sum = 0.0;  // sum of dt psi(D_k)
  for (int step = 1; step < 1000; ++step) {
    const double d = f.diameter();
    const double psi = std::pow(1.0 / gamma + d * d, -beta);
    const double before = f.spread();
    f.step();
    const double shrink = 1.0 - dt * k * psi;
    ASSERT_LE(f.spread(), shrink * shrink * before * (1.0 + 1e-12)) << "step " << step;
    rate_sum += dt * psi;
  }
  EXPECT_LE(f.spread(), v0 * std::exp(-2.0 * k * rate_sum));
  EXPECT_LT(f.spread(), 1e-3 * v0);  // it flocks
}

TEST(SimCuckerSmale, HeadOnPairStopsAtTheCuckerDongBound) {
  // No alignment, K_r = 1, theta = 3/2: E = 1/2 sum |v - mean|^2 + K_r / r is conserved by the ODE,
  // so the closest approach is exactly the bound K_r / E (1 m s^-1 each way from 10 m: 0.909 m).
  Flock f(flock_scene(2, 1, 1e-4, 0.0, 1.0));
  f.st.x = {-5.0, 5.0};
  f.st.vx = {1.0, -1.0};
  const double bound = f.cucker_dong_bound(f.energy());
  ASSERT_NEAR(bound, 1.0 / 1.1, 1e-12);
  double closest = INFINITY;
  for (int step = 0; step < 100000; ++step) {  // 10 s: in and out again
    f.step();
    closest = std::min(closest, f.distance(0, 1));
  }
  // The explicit step's energy error dips 9e-7 (relative) below it at dt = 1e-4.
  EXPECT_GE(closest, bound * (1.0 - 1e-5));
  EXPECT_LE(closest, bound * (1.0 + 1e-5));
  EXPECT_GT(f.st.vx[1] - f.st.vx[0], 1.9);  // they separate again at their initial speed
}

TEST(SimCuckerSmale, NoPairComesCloserThanTheCuckerDongBound) {
  // 30 UAVs in the plane with alignment and repulsion (theta = 2, the exp-log path): the energy
  // only falls, so every pair's potential stays below E_0 at every step.
  Scenario s = flock_scene(30, 2, 2e-3, 1.0, 2.0);
  s.sim.cs_repulsion_exponent = 2.0;
  Flock f(s);
  scatter_flock(f, 3.0, 5);
  const double e0 = f.energy();
  const double bound = f.cucker_dong_bound(e0);
  ASSERT_GT(bound, 0.05);  // 0.098 m
  double closest = INFINITY, e = e0;
  for (int step = 0; step < 5000; ++step) {
    f.step();
    closest = std::min(closest, f.min_distance());
    e = std::max(e, f.energy());
  }
  e = f.energy();
  EXPECT_GE(closest, bound);  // 0.19 m
  EXPECT_LT(e, 0.9 * e0);

  // Without the repulsion the same flock does come closer than that bound.
  s.sim.cs_repulsion = 0.0;
  Flock free(s);
  scatter_flock(free, 3.0, 5);
  double free_closest = INFINITY;
  for (int step = 0; step < 5000; ++step) {
    free.step();
    free_closest = std::min(free_closest, free.min_distance());
  }
  EXPECT_LT(free_closest, bound);  // 0.039 m
}

TEST(SimCuckerSmale, EdgesTurnTheVelocity) {
  // A UAV 0.05 m from x_min flying at -1 m/s for 0.1 s ends 0.05 m inside, flying at +1 m/s; with
  // repulsion on (the flown displacement and the step's end velocity) as without.
  for (const double k_r : {0.0, 1e-3}) {
    Scenario s = flock_scene(2, 1, 0.1, 0.0, k_r);
    s.geometry.x_min = 0.0;
    Flock edge(s);
    edge.st.x = {0.05, 50.0};
    edge.st.vx = {-1.0, 0.0};
    edge.step();
    EXPECT_NEAR(edge.st.x[0], 0.05, 1e-15) << k_r;
    EXPECT_EQ(edge.st.vx[0], 1.0) << k_r;
    EXPECT_EQ(edge.st.reflections, 1) << k_r;
  }
}

TEST(SimCuckerSmale, OneAndTwoThreadsGiveTheSameBits) {
  // The plane's phase on a pool of 2 against none (5 tasks of rows), then whole runs on the line.
  Scenario s = flock_scene(600, 2, 0.01, 1.0, 0.5);
  s.mfg.beta = 0.3;
  Flock a(s), b(s);
  scatter_flock(a, 10.0, 9);
  scatter_flock(b, 10.0, 9);
  SlabPool pool(2);
  for (int step = 0; step < 5; ++step) {
    a.step();
    b.step(&pool);
  }
  EXPECT_TRUE(std::equal(a.st.vx.begin(), a.st.vx.end(), b.st.vx.begin()));
  EXPECT_TRUE(std::equal(a.st.vy.begin(), a.st.vy.end(), b.st.vy.begin()));
  EXPECT_TRUE(std::equal(a.st.x.begin(), a.st.x.end(), b.st.x.begin()));

  // The paper's crowded line with repulsion (its close pairs fly in sub-steps) and noise.
  Scenario line = test::small_line(300, 0.5, 1);
  line.sim.control = ControlMode::cucker_smale;
  line.sim.cs_repulsion = 1e-4;
  line.sim.dt = 0.01;
  SimOptions o1, o2;
  o1.threads = 1;
  o2.threads = 2;
  const RunResult one = simulate(line, nullptr, o1);
  const RunResult two = simulate(line, nullptr, o2);
  EXPECT_EQ(test::hash_run(one), test::hash_run(two));
  EXPECT_EQ(one.messages_per_uav_step, 299.0);
  EXPECT_GT(one.find_series("mean_speed")->mean[0], 0.0);
  const Counter* substeps = nullptr;
  for (const Counter& c : one.counters) substeps = c.name == "cs_substeps" ? &c : substeps;
  ASSERT_NE(substeps, nullptr);
  EXPECT_GT(substeps->per_replication[0], 100);
}

// The mesh (sim.cs_method = mesh) against the exact sums, one velocity step on the paper's crowded
// line flock (std 5.5 m, velocities of std 1 m/s): every UAV's change is within the stated bound
// dt K_a / N (h^2 / 2) beta gamma^(beta + 1) sum_j |v_j - v_i|, for the paper's kernel and for
// beta = 0.3, gamma = 10 and 1.
TEST(SimCuckerSmale, MeshAlignmentIsWithinItsStatedBound) {
  for (const auto& [beta, gamma] : {std::pair{0.5, 10.0}, std::pair{0.3, 10.0}, {0.5, 1.0}}) {
    Scenario s = flock_scene(3000, 1, 0.05, 1.0, 0.0);
    s.mfg.beta = beta;
    s.mfg.gamma = gamma;
    s.sim.cs_method = CsMethod::exact;
    Flock exact(s);
    s.sim.cs_method = CsMethod::mesh;
    Flock mesh(s);
    ASSERT_TRUE(mesh.p.cs_mesh);
    ASSERT_FALSE(exact.p.cs_mesh);
    scatter_flock(exact, 5.5, 11);
    scatter_flock(mesh, 5.5, 11);
    const std::vector<double> v0 = exact.st.vx;
    exact.st.step = mesh.st.step = 1;  // step 0 keeps the drawn velocities
    control_phase(exact.p, exact.users, exact.st);
    control_phase(mesh.p, mesh.users, mesh.st);
    const double h = mesh.p.cs_mesh_step;
    const double per_pair = 0.5 * h * h * beta * std::pow(gamma, beta + 1.0);
    EXPECT_NEAR(per_pair / std::pow(gamma, beta), kCsMeshTolerance, 1e-12);
    double worst = 0.0, largest = 0.0;  // error / bound, and the largest change
    for (int i = 0; i < 3000; ++i) {
      double spread = 0.0;
      for (int j = 0; j < 3000; ++j) spread += std::abs(v0[j] - v0[i]);
      const double bound = mesh.p.cs_align_gain * per_pair * spread;
      const double err = std::abs(mesh.st.vx[i] - exact.st.vx[i]);
      ASSERT_LE(err, bound) << "UAV " << i << ", beta " << beta << ", gamma " << gamma;
      worst = std::max(worst, err / bound);
      largest = std::max(largest, std::abs(exact.st.vx[i] - v0[i]));
    }
    // The mesh is an approximation, and the test sees it; the bound is about 100 times the
    // worst error measured (0.7-1.3%).
    EXPECT_GT(worst, 1e-3);
    // Against the step itself the error is small: 1.2-2.4e-6 of the largest change measured.
    double err_max = 0.0;
    for (int i = 0; i < 3000; ++i)
      err_max = std::max(err_max, std::abs(mesh.st.vx[i] - exact.st.vx[i]));
    EXPECT_LT(err_max, 1e-5 * largest) << "beta " << beta << ", gamma " << gamma;
  }
}

TEST(SimCuckerSmale, MeshFlockDecaysAndThreadsGiveTheSameBits) {
  // No noise: the mesh's flock contracts its velocity spread as the exact one does (to 1e-3 of it
  // after 200 steps), and a pool of 2 gives the same bits.
  Scenario s = flock_scene(1000, 1, 0.05, 1.0, 0.0);
  s.mfg.gamma = 1.0;
  s.sim.cs_method = CsMethod::exact;
  Flock exact(s);
  s.sim.cs_method = CsMethod::mesh;
  Flock one(s), two(s);
  for (Flock* f : {&exact, &one, &two}) scatter_flock(*f, 5.5, 5);
  const double v0 = exact.spread();
  SlabPool pool(2);
  for (int step = 0; step < 200; ++step) {
    exact.step();
    one.step();
    two.step(&pool);
  }
  EXPECT_LT(exact.spread(), 0.5 * v0);
  EXPECT_NEAR(one.spread(), exact.spread(), 1e-3 * exact.spread());
  EXPECT_TRUE(std::equal(one.st.vx.begin(), one.st.vx.end(), two.st.vx.begin()));
  EXPECT_TRUE(std::equal(one.st.x.begin(), one.st.x.end(), two.st.x.begin()));
}

TEST(SimCuckerSmale, AboveTenThousandUavsTheLineFliesOnTheMesh) {
  Scenario s = test::small_line(20000, 1.0, 1);
  s.sim.control = ControlMode::cucker_smale;
  s.horizon = 0.5;
  const StepParams p = StepParams::make(s, nullptr, ChannelParams::from(s));
  EXPECT_TRUE(p.cs_mesh);
  const RunResult r = simulate(s, nullptr, {});
  EXPECT_EQ(r.messages_per_uav_step, 19999.0);
  EXPECT_TRUE(std::isfinite(r.find_series("mean_speed")->mean.back()));
}

}  // namespace
}  // namespace mfswarm
