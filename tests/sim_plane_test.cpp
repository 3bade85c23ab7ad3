// The plane (geometry.dims = 2) with a policy: the sampler against a brute-force trilinear
// evaluation, `table` and `local` control, the mean-field collision prediction against the
// agents, and the stored (float32, time-subsampled) table against the full-resolution one (the
// last two are Slow: seconds here, tens of seconds under the sanitizers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "mfswarm/policy/sampler.hpp"
#include "mfswarm/policy/storage.hpp"
#include "mfswarm/sim/simulate.hpp"
#include "mfswarm/sim/local_control.hpp"
#include "mfswarm/sim/step.hpp"
#include "sim_fixtures.hpp"
#include "sim_stored.hpp"

namespace mfswarm {
namespace {

// The paper's square, 300 m x 300 m, users on the 60 m disc at (150, 150), the initial Gaussian
// at (210, 150) with std sqrt(30) m per axis, wind (-3, 0) m/s; `table` control.
Scenario paper_plane(int n, double horizon, int replications) {
  Scenario s = test::small_line(n, horizon, replications);
  s.geometry.dims = 2;
  s.sim.control = ControlMode::table;
  s.sim.collision_engine = CollisionEngine::grid;
  return s;
}

// Brute-force trilinear interpolation on a table's nodes: the bracketing interval of each axis by
// a linear scan, the weights from the definition, the sum over the 8 corners.
struct Brute {
  const PolicyTable& t;
  static void bracket(const UniformAxis& a, double x, int& i, double& w) {
    const double c = std::clamp(x, a.front(), a.back());
    i = 0;
    while (i + 2 < a.size && a.at(i + 1) <= c) ++i;
    w = (c - a.at(i)) / (a.at(i + 1) - a.at(i));
  }
  // field f with `comps` components, component d, at (time, x, y); `timed` false: no time axis.
  double eval(const std::vector<double>& f, int comps, int d, double time, double x, double y,
              bool timed = true) const {
    int it, ix, iy;
    double wt, wx, wy;
    bracket(t.time, time, it, wt);
    bracket(t.space[0], x, ix, wx);
    bracket(t.space[1], y, iy, wy);
    const int nx = t.space[0].size, ny = t.space[1].size;
    double sum = 0.0;
    for (int a = 0; a < (timed ? 2 : 1); ++a)
      for (int b = 0; b < 2; ++b)
        for (int c = 0; c < 2; ++c) {
          const double w =
              (timed ? (a ? wt : 1 - wt) : 1.0) * (b ? wx : 1 - wx) * (c ? wy : 1 - wy);
          const long cell = (timed ? static_cast<long>(it + a) * nx * ny : 0) +
                            static_cast<long>(ix + b) * ny + (iy + c);
          sum += w * f[cell * comps + d];
        }
    return sum;
  }
};

TEST(SimPlane, SamplerEqualsBruteForceTrilinearInterpolation) {
  // Random values at every node, so that no field is trilinear and every corner weight matters;
  // queries inside, on the nodes and outside (clamped) the table.
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PolicyTable t = test::make_table(2, UniformAxis::nodes(0.0, 3.0, 7),
                                   UniformAxis::cells(0, 300, 13), UniformAxis::cells(20, 200, 9),
                                   {[&](int, double, double, double) { return u(gen); },
                                    [&](int, double, double, double) { return u(gen); },
                                    [&](int, double, double, double) { return u(gen); },
                                    [&](double, double, double) { return u(gen); },
                                    [&](double, double) { return 2e6 * (1.5 + u(gen)); }});
  const PolicySampler sampler(t);
  const Brute brute{t};
  std::uniform_real_distribution<double> ut(-0.5, 3.5), ux(-20, 320), uy(0, 220);
  int clamped = 0;
  for (int q = 0; q < 4000; ++q) {
    double time = ut(gen), z[2] = {ux(gen), uy(gen)};
    if (q % 10 == 0) {  // exactly on a node
      time = t.time.at(q % 7);
      z[0] = t.space[0].at(q % 13);
      z[1] = t.space[1].at(q % 9);
    }
    const PolicySample s = sampler.sample(time, z);
    double v[2];
    const bool c = sampler.velocity(time, z, v);
    EXPECT_EQ(c, s.clamped);
    const bool outside = time < t.time.front() || time > t.time.back() ||
                         z[0] < t.space[0].front() || z[0] > t.space[0].back() ||
                         z[1] < t.space[1].front() || z[1] > t.space[1].back();
    EXPECT_EQ(s.clamped, outside) << time << " " << z[0] << " " << z[1];
    clamped += outside;
    for (int d = 0; d < 2; ++d) {
      ASSERT_NEAR(s.velocity[d], brute.eval(t.velocity, 2, d, time, z[0], z[1]), 1e-13);
      ASSERT_NEAR(v[d], s.velocity[d], 1e-15);
      ASSERT_NEAR(s.grad_psi[d], brute.eval(t.grad_psi, 2, d, time, z[0], z[1]), 1e-13);
      ASSERT_NEAR(s.flock_q[d], brute.eval(t.flock_q, 2, d, time, z[0], z[1]), 1e-13);
    }
    ASSERT_NEAR(s.flock_s, brute.eval(t.flock_s, 1, 0, time, z[0], z[1]), 1e-13);
    ASSERT_NEAR(s.expected_rate, brute.eval(t.expected_rate, 1, 0, time, z[0], z[1], false),
                1e-13 * 4e6);
  }
  EXPECT_GT(clamped, 500);  // the clamping branch was exercised
}

TEST(SimPlane, LocalControlWithTheMeanRateEqualsTheTable) {
  // Proposition 1 per component with R = R-bar: (2 w_f Q - grad psi) / (a_m w_e ru / R + 2 w_f S)
  // reproduces v* wherever the stored terms are trilinear and S, R-bar constant.
  const double rbar = 3e6, s_const = 0.25;
  auto q = [](int d, double t, double x, double y) {
    return d ? 0.1 - 0.01 * y : 0.2 + 1e-3 * x * (1 + t);
  };
  auto g = [](int d, double t, double x, double y) { return d ? 1e-3 * x * y : -0.1 + 0.02 * t; };
  PolicyTable proto;
  const double m = proto.a_m * proto.w_e * proto.rate_unit / rbar + s_const;
  auto v = [&](int d, double t, double x, double y) { return (q(d, t, x, y) - g(d, t, x, y)) / m; };
  const PolicyTable t =
      test::make_table(2, UniformAxis::nodes(0, 2, 5), UniformAxis::cells(0, 300, 20),
                       UniformAxis::cells(0, 300, 15),
                       {v, g, q, [&](double, double, double) { return s_const; },
                        [&](double, double) { return rbar; }});
  const PolicySampler sampler(t);
  const FlightModel flight(AirframeSpec{}, proto.a_m);  // kinetic
  const auto kinetic = make_hamiltonian(flight);
  std::mt19937_64 gen(9);
  std::uniform_real_distribution<double> ut(0, 2), uz(10, 290);
  for (int k = 0; k < 500; ++k) {
    const double time = ut(gen), z[2] = {uz(gen), uz(gen)};
    const PolicySample s = sampler.sample(time, z);
    double w[2];
    local_control(*kinetic, t, s, rbar, w);
    EXPECT_NEAR(w[0], v(0, time, z[0], z[1]), 1e-12);
    EXPECT_NEAR(w[1], v(1, time, z[0], z[1]), 1e-12);
  }
}

// A spreading policy in the plane with a closed form: v = a (z - mu(t)), mu(t) = mu_0 + A t. Under
// Brownian wind each UAV stays Gaussian about mu(t) with per-axis variance
// s^2(t) = (s0^2 + eta^2 / (2a)) e^{2at} - eta^2 / (2a), and the mean-field collision fraction of
// an isotropic Gaussian is P(|z - z'| < d_s) = 1 - exp(-d_s^2 / (4 s^2)). v is trilinear in
// (t, x, y), so a coarse table interpolates it exactly.
struct Spreading {
  double a = 0.03;  // [1/s]
  Scenario s;
  double s2(double t) const {
    const double q = s.wind.eta * s.wind.eta / (2 * a);
    return (s.initial.std * s.initial.std + q) * std::exp(2 * a * t) - q;
  }
  double collision(double t) const {
    const double d = s.geometry.safety_distance;
    return -std::expm1(-d * d / (4 * s2(t)));
  }
  PolicyTable table() const {
    const double mx = s.initial.mean_x, my = s.initial.mean_y, ax = s.wind.mean_x,
                 ay = s.wind.mean_y, aa = a;
    auto v = [=](int d, double t, double x, double y) {
      return d == 0 ? aa * (x - mx - ax * t) : aa * (y - my - ay * t);
    };
    PolicyTable t =
        test::make_table(2, UniformAxis::nodes(0, s.horizon, 11), UniformAxis::cells(0, 300, 30),
                         UniformAxis::cells(0, 300, 30), {v, {}, {}, {}, {}});
    for (int k = 0; k < t.time.size; ++k) t.collision_fraction[k] = collision(t.time.at(k));
    return t;
  }
};

TEST(SimPlaneSlow, TableControlSpreadsTheSwarmAsTheMeanFieldPredicts) {
  // N = 100, 50 replications, seed fixed. E c(t) = (N - 1)/N c_MF(t) for i.i.d. positions; the
  // run stores c_MF beside the simulated c. Tolerance: pointwise 95% CIs, at most 15% of the
  // samples outside (5% expected), none beyond 3 CIs.
  Spreading sp{0.03, paper_plane(100, 20.0, 50)};
  const PolicyTable t = sp.table();
  SimOptions o;
  o.threads = 2;
  const RunResult r = simulate(sp.s, &t, o);
  const Series& c = *r.find_series("collision_fraction");
  ASSERT_EQ(r.collision_fraction_mf.size(), c.mean.size());
  const double finite_n = 0.99;
  int outside = 0, checked = 0;
  for (int k = 0; k < r.time.size; k += 5) {
    const double want = sp.collision(r.time.at(k));
    EXPECT_NEAR(r.collision_fraction_mf[k], want,
                5e-3 * want);  // linear in time between 2 s levels
    const double gap = std::abs(c.mean[k] - finite_n * r.collision_fraction_mf[k]);
    outside += gap > c.ci95[k];
    ++checked;
    EXPECT_LE(gap, 3.0 * c.ci95[k]) << "t = " << r.time.at(k);
  }
  EXPECT_LE(outside, 0.15 * checked) << outside << " of " << checked;
  // The swarm did spread: c falls by more than a half (0.051 -> 0.017 at a = 0.03/s over 20 s).
  EXPECT_LT(c.mean.back(), 0.5 * c.mean.front());
  // ... and it drifted with the wind to x = 210 - 3 * 20.
  const Series& mx = *r.find_series("mean_x");
  EXPECT_NEAR(mx.mean.back(), 150.0, 3.0 * mx.ci95.back() + 1e-9);
  for (const Counter& k : r.counters) {
    if (k.name != "out_of_table") continue;
    for (auto n : k.per_replication) EXPECT_EQ(n, 0);
  }
}

// A policy whose velocity varies in time at a fixed place (the swarm drifts through it): a
// repelling bump that travels with the wind, v = c (z - mu(t)) exp(-|z - mu(t)|^2 / (2 L^2)).
PolicyTable travelling_bump(const Scenario& s, double dx, double dt) {
  const double mx = s.initial.mean_x, my = s.initial.mean_y, ax = s.wind.mean_x;
  auto v = [=](int d, double t, double x, double y) {
    const double ex = x - mx - ax * t, ey = y - my, L = 8.0, c = 0.4;
    return c * (d == 0 ? ex : ey) * std::exp(-(ex * ex + ey * ey) / (2 * L * L));
  };
  const int nt = static_cast<int>(std::lround(s.horizon / dt)) + 1;
  const int nx = static_cast<int>(std::lround(140 / dx)),
            ny = static_cast<int>(std::lround(80 / dx));
  return test::make_table(2, UniformAxis::nodes(0, s.horizon, nt), UniformAxis::cells(100, 240, nx),
                          UniformAxis::cells(110, 190, ny), {v, {}, {}, {}, {}});
}

TEST(SimPlaneSlow, StoredTableFliesLikeTheFullResolutionOne) {
  // The plane's storage: float32 and every 16th level (0.8 s of the solver's 0.05 s: what the
  // paper plane at dx = 1 m is stored with). Interpolation error measured against the
  // full-resolution table at random (t, z); the time-averaged collision fraction flying the stored
  // table within the 95% CI of the one flying the full table (same seed, N = 100, 50 replications).
  Scenario s = paper_plane(100, 16.0, 50);
  s.geometry.x_min = 100;
  s.geometry.x_max = 240;
  s.geometry.y_min = 110;
  s.geometry.y_max = 190;
  const PolicyTable full = travelling_bump(s, 2.0, 0.05);
  const PolicyStorage storage{true, 16};
  const PolicyTable stored = as_stored(full, storage);
  ASSERT_EQ(stored.time.size, 21);
  EXPECT_EQ(stored.time.step, 0.8);

  const PolicySampler a(full), b(stored);
  std::mt19937_64 gen(21);
  std::uniform_real_distribution<double> ut(0, 16), ux(150, 215), uy(130, 170);
  double max_err = 0.0, max_v = 0.0, sum2 = 0.0;
  const int q = 20000;
  for (int k = 0; k < q; ++k) {
    const double t = ut(gen), z[2] = {ux(gen), uy(gen)};
    double va[2], vb[2];
    a.velocity(t, z, va);
    b.velocity(t, z, vb);
    const double e = std::hypot(va[0] - vb[0], va[1] - vb[1]);
    max_err = std::max(max_err, e);
    max_v = std::max(max_v, std::hypot(va[0], va[1]));
    sum2 += e * e;
  }
  std::printf("stored vs full velocity: max error %.3g m/s, rms %.3g m/s, max |v| %.3g m/s\n",
              max_err, std::sqrt(sum2 / q), max_v);
  // Linear interpolation over 0.8 s of a field that moves 3 m/s across an 8 m bump: ~1/16 of
  // |v| at worst; float32 adds ~1e-7.
  EXPECT_LT(max_err, 0.1 * max_v);
  EXPECT_GT(max_err, 1e-4 * max_v);  // the subsampling is real, not a copy

  const auto [rf, rs] = test::fly_full_and_stored(s, full, stored);
  const Series& c0 = *rf.find_series("collision_fraction");
  EXPECT_LT(c0.mean.back(), 0.7 * c0.mean.front());  // the bump spreads the swarm
  const Series& c1 = *rs.find_series("collision_fraction");
  for (int k = 0; k < rf.time.size; ++k)
    EXPECT_NEAR(c1.mean[k], c0.mean[k], std::max(c0.ci95[k], 1e-12)) << "t = " << rf.time.at(k);
}

}  // namespace
}  // namespace mfswarm
