// The exact test of the ε-Nash estimator: the linear-quadratic game with the swarm's mean in the
// cost, whose finite-N best response is known in closed form (docs/model.md section 9).
//
//   dX_i = alpha_i dt + sigma dW_i,  X_i(0) ~ N(0, P0),
//   J_i = E int_0^T [ alpha_i^2 / 2 + q/2 (X_i - xbar)^2 ] dt,  xbar = (1/N) sum_j X_j (i
//   included).
//
// The mean-field equilibrium is alpha = -eta(t) x with the Riccati eta = sqrt(q) tanh(sqrt(q)
// (T - t)), and the mean stays 0. With the N - 1 others flying it, X_i - xbar = (1 - 1/N) X_i -
// (1/N) sum_{j != i} X_j, the two parts independent for any control of X_i's own state, so
// E (X_i - xbar)^2 = (1 - 1/N)^2 E X_i^2 + a term the deviator cannot change: its best response
// is the Riccati control of q_N = q (1 - 1/N)^2, and ε(N) = J(eta) - J(eta_N) with
// J(k) = int (k^2/2 + q_N/2) P_k dt, P_k' = -2 k P_k + sigma^2, P_k(0) = P0. The weight moves by
// O(1/N) and the table is optimal at weight q, so ε(N) = O(N^-2).
//
// The test flies the game with the estimator's replication driver and statistics
// (study::run_replications, column_estimate: common random numbers, the deviator and its
// conforming twin on the same noise beside the same others) and its power-law fit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mfswarm/core/rng.hpp"
#include "mfswarm/study/nash.hpp"

namespace mfswarm {
namespace {

struct LqNash {
  double q = 4.0, T = 2.0, sigma = 0.5, p0 = 1.0;
  double eta(double qq, double t) const {
    const double k = std::sqrt(qq);
    return k * std::tanh(k * (T - t));
  }
  double q_n(int n) const { return q * (1.0 - 1.0 / n) * (1.0 - 1.0 / n); }
  // J(k) - (the others' term) for the feedback gain eta(gain_q, t), cost weight q_n, by RK4.
  double cost(double gain_q, double qn) const {
    const int steps = 20000;
    const double h = T / steps;
    double P = p0, J = 0.0;
    auto dP = [&](double t, double p) { return -2.0 * eta(gain_q, t) * p + sigma * sigma; };
    auto dJ = [&](double t, double p) {
      const double k = eta(gain_q, t);
      return 0.5 * (k * k + qn) * p;
    };
    for (int i = 0; i < steps; ++i) {
      const double t = i * h;
      const double k1 = dP(t, P), j1 = dJ(t, P);
      const double k2 = dP(t + h / 2, P + h / 2 * k1), j2 = dJ(t + h / 2, P + h / 2 * k1);
      const double k3 = dP(t + h / 2, P + h / 2 * k2), j3 = dJ(t + h / 2, P + h / 2 * k2);
      const double k4 = dP(t + h, P + h * k3), j4 = dJ(t + h, P + h * k3);
      P += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      J += h / 6 * (j1 + 2 * j2 + 2 * j3 + j4);
    }
    return J;
  }
  double epsilon(int n) const { return cost(q, q_n(n)) - cost(q_n(n), q_n(n)); }

  // The same gap for the Euler-Maruyama game the Monte Carlo flies (`steps` steps, left sums):
  // P_{k+1} = (1 - k dt)^2 P_k + sigma^2 dt exactly, so its estimate has no discretisation bias.
  double epsilon_euler(int n, int steps) const {
    const double dt = T / steps, qn = q_n(n);
    double pc = p0, pd = p0, gap = 0.0;
    for (int k = 0; k < steps; ++k) {
      const double t = k * dt, kc = eta(q, t), kd = eta(qn, t);
      gap += 0.5 * ((kc * kc + qn) * pc - (kd * kd + qn) * pd) * dt;
      pc = (1.0 - kc * dt) * (1.0 - kc * dt) * pc + sigma * sigma * dt;
      pd = (1.0 - kd * dt) * (1.0 - kd * dt) * pd + sigma * sigma * dt;
    }
    return gap;
  }

  // One replication of N agents by Euler-Maruyama: agent 0 conforming and deviating on the same
  // noise, the others conforming; row = J conforming, J deviating, their difference.
  void replication(int n, int r, int steps, std::vector<double>& x, double* row) const {
    const Rng rng(7, static_cast<std::uint32_t>(r));
    const double dt = T / steps, sq = std::sqrt(dt);
    double dev = 0.0;
    for (int j = 0; j < n; ++j) x[j] = std::sqrt(p0) * rng.normal2(j, 0, Purpose::test)[0];
    dev = x[0];
    double jc = 0.0, jd = 0.0;
    for (int k = 0; k < steps; ++k) {
      const double t = k * dt;
      const double e = eta(q, t), en = eta(q_n(n), t);
      double others = 0.0;
      for (int j = 1; j < n; ++j) others += x[j];
      const double bc = (x[0] + others) / n, bd = (dev + others) / n;
      const double ac = -e * x[0], ad = -en * dev;
      jc += (0.5 * ac * ac + 0.5 * q * (x[0] - bc) * (x[0] - bc)) * dt;
      jd += (0.5 * ad * ad + 0.5 * q * (dev - bd) * (dev - bd)) * dt;
      for (int j = 0; j < n; ++j) {
        const double w = sigma * sq * rng.normal2(j, k + 1, Purpose::test)[0];
        if (j == 0) dev += ad * dt + w;
        x[j] += -e * x[j] * dt + w;
      }
    }
    row[0] = jc;
    row[1] = jd;
    row[2] = jc - jd;
  }

  std::vector<double> fly(int n, int reps, int steps, int threads) const {
    std::vector<double> rows(static_cast<size_t>(reps) * study::kNashRowWidth, NAN);
    std::vector<std::vector<double>> x(threads, std::vector<double>(n));
    EXPECT_TRUE(study::run_replications(
        0, reps, threads, nullptr,
        [&](int w, int r, double* row) { replication(n, r, steps, x[w], row); }, rows));
    return rows;
  }
};

}  // namespace

TEST(NashLq, ClosedFormGapIsOfOrderNToTheMinusTwo) {
  const LqNash g;
  std::vector<double> n, eps;
  for (int size : {8, 16, 32, 64, 128}) {
    n.push_back(size);
    eps.push_back(g.epsilon(size));
    EXPECT_GT(eps.back(), 0.0);
  }
  const study::PowerFit f = study::fit_power_law(n, eps, {});
  EXPECT_EQ(f.points, 5);
  EXPECT_NEAR(f.slope, -2.0, 0.05);
  // The best response is optimal: any other Riccati gain costs more at weight q_N.
  for (double other : {0.5 * g.q, 0.9 * g.q_n(4), 1.1 * g.q_n(4)})
    EXPECT_GT(g.cost(other, g.q_n(4)), g.cost(g.q_n(4), g.q_n(4)));
}

TEST(NashLq, EstimatorRecoversTheGapAndItsOrder) {
  const LqNash g;
  const int steps = 400;
  std::vector<double> n, gain, ci;
  for (int size : {2, 3, 4, 6}) {
    const std::vector<double> rows = g.fly(size, 20000, steps, 2);
    const study::Estimate e = study::column_estimate(rows, 2);
    // Unbiased for the game it flies: within its CI of that game's closed form, ...
    const double exact = g.epsilon_euler(size, steps);
    EXPECT_NEAR(e.mean, exact, 2.5 * e.ci95) << "N = " << size << ", CI " << e.ci95;
    // ... which is the continuous game's to Euler's O(dt): at dt = 0.005 s it is 1.5% (N = 2) to
    // 5.8% (N = 6) above, since it errs by O(dt) J and the gap falls with N while J does not.
    EXPECT_NEAR(exact, g.epsilon(size), 0.08 * g.epsilon(size));
    EXPECT_LT(e.ci95, 0.5 * exact) << "N = " << size;  // resolved from zero
    n.push_back(size);
    gain.push_back(e.mean);
    ci.push_back(e.ci95);
  }
  // The order, from the estimates alone, against the closed form's local slope over the same N.
  std::vector<double> exact;
  for (double size : n) exact.push_back(g.epsilon_euler(static_cast<int>(size), steps));
  const study::PowerFit closed = study::fit_power_law(n, exact, {});
  const study::PowerFit f = study::fit_power_law(n, gain, ci);
  EXPECT_EQ(f.points, 4);
  EXPECT_NEAR(f.slope, closed.slope, 2.0 * f.slope_ci95);
  EXPECT_LT(f.slope_ci95, 0.5);
}

TEST(NashLq, ReplicationDriverIsIndependentOfThreads) {
  const LqNash g;
  EXPECT_EQ(g.fly(5, 40, 50, 1), g.fly(5, 40, 50, 2));
}

}  // namespace mfswarm
