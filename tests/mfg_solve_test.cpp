// The fixed-point solver on the paper's case: convergence, the table's consistency, the two
// baseline selections, and the findings of docs/model.md section 12 for the literal model and the
// collision-aware couplings. Cheap grids (dx = 1 m, dt = 0.1 s) keep the suite fast; the paper's
// grid runs in MfgSolveSlow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/core/units.hpp"
#include "mfswarm/mfg/fixed_point.hpp"
#include "mfswarm/mfg/grid.hpp"
#include "mfswarm/mfg/solve.hpp"

namespace mfswarm {
namespace {

Scenario cheap() {
  Scenario s = paper_defaults();
  s.mfg.dx = 1.0;
  s.mfg.dt = 0.1;
  return s;
}

// Per-level m-weighted statistics of a table.
struct LevelStats {
  std::vector<double> mean_v, sd_v, energy_per_bit, mass, min_m;
};

LevelStats stats(const PolicyTable& t, const Scenario& s) {
  const int n = t.space[0].size, nt = t.time.size;
  const double dx = t.space[0].step;
  const double power = dbm_to_watt(s.channel.tx_power_dbm) + s.costs.a_e;
  LevelStats out;
  for (int k = 0; k < nt; ++k) {
    const double* m = &t.density[static_cast<size_t>(k) * n];
    const double* v = &t.velocity[static_cast<size_t>(k) * n];
    double s0 = 0, s1 = 0, s2 = 0, e = 0, lo = 0;
    for (int i = 0; i < n; ++i) {
      s0 += m[i] * dx;
      s1 += m[i] * v[i] * dx;
      s2 += m[i] * v[i] * v[i] * dx;
      // Energy per bit of the mean field: (1/2 a_m v^2 + P_u + a_e) / Rbar [J/bit].
      e += m[i] * dx * (0.5 * s.costs.a_m * v[i] * v[i] + power) / t.expected_rate[i];
      lo = std::min(lo, m[i]);
    }
    out.mass.push_back(s0);
    out.mean_v.push_back(s1 / s0);
    out.sd_v.push_back(std::sqrt(std::max(0.0, s2 / s0 - s1 * s1 / (s0 * s0))));
    out.energy_per_bit.push_back(e / s0);
    out.min_m.push_back(lo);
  }
  return out;
}

double time_average(const std::vector<double>& f) {
  double s = 0.0;
  for (double x : f) s += x;
  return s / static_cast<double>(f.size());
}

// Collision fraction at time t [s] (nearest level).
double cf_at(const PolicyTable& t, double time) {
  return t.collision_fraction[static_cast<size_t>(std::lround(time / t.time.step))];
}

}  // namespace

TEST(MfgSolve, LiteralModelDriftsWithTheWind) {
  const Scenario s = cheap();
  int calls = 0;
  SolveOptions o;
  o.progress = [&](int it, double, double) { calls = it; };
  const PolicyTable t = solve_mfg(s, o);
  ASSERT_EQ(t.report.status, SolveStatus::converged);
  EXPECT_EQ(calls, t.report.iterations);
  EXPECT_LE(t.report.residual_velocity.back(), s.mfg.tolerance);
  EXPECT_LE(t.report.residual_density.back(), s.mfg.tolerance);
  // docs/model.md section 12: v ~ 0 (|v| <~ 1e-3 m/s) is the equilibrium.
  const int n = t.space[0].size;
  double vmax = 0.0;
  for (size_t i = 0; i < t.velocity.size(); ++i)
    if (t.density[i] > 1e-6) vmax = std::max(vmax, std::abs(t.velocity[i]));
  EXPECT_LT(vmax, 2e-3);
  EXPECT_GT(vmax, 1e-5);  // energy still moves the flock a little toward the users
  // The collision fraction is that of pure drift-diffusion: erf(d_s / (2 sqrt(30 + eta^2 t))).
  for (int k = 0; k < t.time.size; k += 40) {
    const double var = 30.0 + s.wind.eta * s.wind.eta * t.time.at(k);
    EXPECT_NEAR(t.collision_fraction[k],
                std::erf(s.geometry.safety_distance / (2 * std::sqrt(var))), 1.5e-3)
        << t.time.at(k);
  }
  EXPECT_GT(t.collision_fraction.back(), 0.25);
  (void)n;
}

TEST(MfgSolve, TableIsCompleteAndSatisfiesPropositionOne) {
  const Scenario s = cheap();
  const PolicyTable t = solve_mfg(s);
  EXPECT_TRUE(check(t).empty());
  EXPECT_EQ(t.dims, 1);
  EXPECT_EQ(t.space[0].size, 300);
  EXPECT_EQ(t.time.size, 401);
  EXPECT_LT(t.report.control_residual, 1e-11);
  const LevelStats st = stats(t, s);
  for (size_t k = 0; k < st.mass.size(); ++k) {
    EXPECT_NEAR(st.mass[k], 1.0, 1e-12);  // mass to round-off
    EXPECT_GE(st.min_m[k], 0.0);          // positivity
  }
  // v = (2 w_f Q - psi_x) / (a_m w_e rate_unit / Rbar + 2 w_f S) at every stored point.
  const int n = t.space[0].size;
  double worst = 0.0, scale = 0.0;
  for (size_t i = 0; i < t.velocity.size(); ++i) {
    const double r = t.expected_rate[i % n];
    const double v =
        (t.flock_q[i] - t.grad_psi[i]) / (t.a_m * t.w_e * t.rate_unit / r + t.flock_s[i]);
    worst = std::max(worst, std::abs(v - t.velocity[i]));
    scale = std::max(scale, std::abs(t.velocity[i]));
  }
  EXPECT_LT(worst, 1e-9 * scale);
  for (const char* phase : {"hjb", "fpk", "control", "convolution", "rate"})
    EXPECT_GT(t.report.profile.seconds(phase), 0.0) << phase;
  EXPECT_FALSE(t.report.initial_guess.empty());
  EXPECT_GT(t.report.seconds, 0.0);
  // psi(T) = 0 and the value grows backward in time (a positive running cost).
  for (int i = 0; i < n; ++i) EXPECT_EQ(t.value[static_cast<size_t>(t.time.size - 1) * n + i], 0.0);
  EXPECT_GT(t.value[n / 2], 0.0);
}

TEST(MfgSolve, ConvergesForEveryGamma) {
  for (double gamma : {0.1, 1.0, 10.0}) {
    Scenario s = cheap();
    s.mfg.gamma = gamma;
    const PolicyTable t = solve_mfg(s);
    EXPECT_EQ(t.report.status, SolveStatus::converged) << gamma;
    EXPECT_LT(t.report.iterations, 30) << gamma;
  }
}

TEST(MfgSolve, PicardAndAndersonAgree) {
  Scenario s = cheap();
  const PolicyTable a = solve_mfg(s);
  s.mfg.iteration = Iteration::picard;
  const PolicyTable p = solve_mfg(s);
  ASSERT_EQ(p.report.status, SolveStatus::converged);
  EXPECT_GT(p.report.iterations, a.report.iterations);  // the reason Anderson is the default
  double worst = 0.0, scale = 0.0;
  for (size_t i = 0; i < a.velocity.size(); ++i) {
    worst = std::max(worst, std::abs(a.velocity[i] - p.velocity[i]));
    scale = std::max(scale, std::abs(a.velocity[i]));
  }
  EXPECT_LT(worst, 1e-4 * scale);  // both are within their 1e-6 residual of one fixed point
}

TEST(MfgSolve, MinimumNormBaselineIsPureWindDrift) {
  Scenario s = cheap();
  s.costs.w_e = 0.0;
  s.costs.baseline = BaselineSelection::min_norm;
  const PolicyTable t = solve_mfg(s);
  ASSERT_EQ(t.report.status, SolveStatus::converged);
  for (double v : t.velocity) ASSERT_EQ(v, 0.0);
  for (double g : t.grad_psi) ASSERT_EQ(g, 0.0);
}

TEST(MfgSolve, FlockBaselineIsTheRigidLimitOfSmallEnergyWeight) {
  Scenario s = cheap();
  s.costs.w_e = 0.0;
  s.costs.baseline = BaselineSelection::flock;
  const PolicyTable flock = solve_mfg(s);
  ASSERT_EQ(flock.report.status, SolveStatus::converged);
  const LevelStats f = stats(flock, s);
  // Rigid: every UAV has the common velocity (spread below 1e-5 of it).
  const double common = *std::max_element(f.mean_v.begin(), f.mean_v.end());
  EXPECT_GT(common, 1e-5);
  for (double sd : f.sd_v) EXPECT_LT(sd, 1e-5 * common);
  // w_e -> 0+: with explicit small weights the common velocity is already the flock's (energy
  // sets it, <a v> = -<psi_x> is scale-free), and the spread about it vanishes like O(w_e).
  std::vector<double> spread;
  for (double we : {1e-1, 1e-2}) {
    Scenario e = cheap();
    e.costs.w_e = we;
    const LevelStats st = stats(solve_mfg(e), e);
    double d = 0.0;
    for (size_t k = 0; k < st.mean_v.size(); ++k)
      d = std::max(d, std::abs(st.mean_v[k] - f.mean_v[k]));
    EXPECT_LT(d, 1e-3 * common) << we;
    spread.push_back(*std::max_element(st.sd_v.begin(), st.sd_v.end()));
  }
  EXPECT_GT(spread[1], 1e-3 * spread[0]);  // not rigid yet
  EXPECT_LT(spread[1], 0.2 * spread[0]) << spread[0] << " " << spread[1];
}

TEST(MfgSolve, GustSpreadsSoonerAndCostlierForHigherGamma) {
  std::vector<double> cf10, cf_end, energy;
  for (double gamma : {0.1, 1.0, 10.0}) {
    Scenario s = cheap();
    s.costs.congestion = Congestion::gust;
    s.mfg.gamma = gamma;
    const PolicyTable t = solve_mfg(s);
    ASSERT_EQ(t.report.status, SolveStatus::converged) << gamma;
    cf10.push_back(cf_at(t, 10.0));
    cf_end.push_back(t.collision_fraction.back());
    energy.push_back(time_average(stats(t, s).energy_per_bit));
    EXPECT_LT(t.collision_fraction.back(), t.collision_fraction.front()) << gamma;
  }
  EXPECT_GT(cf10[0], cf10[1]);
  EXPECT_GT(cf10[1], cf10[2]);
  EXPECT_LT(cf_end[2], cf_end[0] - 0.005);
  EXPECT_LT(energy[0], energy[1]);
  EXPECT_LT(energy[1], energy[2]);
}

TEST(MfgSolve, CollisionCouplingFallsFurtherForHigherWeight) {
  std::vector<double> cf_end;
  for (double wc : {0.0, 0.3, 1.0}) {
    Scenario s = cheap();
    s.costs.congestion = wc > 0.0 ? Congestion::collision : Congestion::none;
    s.costs.w_c = wc;
    const PolicyTable t = solve_mfg(s);
    EXPECT_EQ(t.report.status, SolveStatus::converged) << wc;
    cf_end.push_back(t.collision_fraction.back());
  }
  EXPECT_LT(cf_end[1], cf_end[0] - 0.01);
  EXPECT_LT(cf_end[2], cf_end[1] - 0.01);
}

TEST(MfgSolve, StatusesAndInputChecks) {
  Scenario s = cheap();
  s.mfg.max_iterations = 1;
  PolicyTable t = solve_mfg(s);
  EXPECT_EQ(t.report.status, SolveStatus::not_converged);
  EXPECT_EQ(t.report.residual_velocity.size(), 1u);
  EXPECT_TRUE(check(t).empty());
  // A non-finite rate makes the iteration diverge; the solver reports it and does not throw.
  s.mfg.max_iterations = 5;
  const Grid g = make_grid(s);
  std::vector<double> rate(g.cells(), 3e6);
  rate[100] = std::numeric_limits<double>::quiet_NaN();
  t = solve_mfg_on_grid(s, g, rate);
  EXPECT_EQ(t.report.status, SolveStatus::diverged);
  EXPECT_NE(t.report.failure.find("not finite"), std::string::npos) << t.report.failure;
  s.costs.w_e = 0.0;
  s.costs.w_f = 0.0;
  EXPECT_THROW(solve_mfg(s), InputError);  // nothing prices the control
}

// A NaN or inf in any stored field, whatever put it there, turns the outcome into `diverged` and
// names the field; a finite table keeps its status.
TEST(MfgSolve, NonFiniteValueInAnyFieldIsDiverged) {
  Scenario s = cheap();
  s.mfg.max_iterations = 1;
  const PolicyTable good = solve_mfg(s);
  ASSERT_EQ(good.report.status, SolveStatus::not_converged);
  PolicyTable same = good;
  mark_non_finite_diverged(same);
  EXPECT_EQ(same.report.status, SolveStatus::not_converged);
  EXPECT_TRUE(same.report.failure.empty());
  using Field = std::vector<double> PolicyTable::*;
  const std::pair<Field, const char*> fields[] = {
      {&PolicyTable::velocity, "velocity"},
      {&PolicyTable::grad_psi, "grad_psi"},
      {&PolicyTable::flock_q, "flock_q"},
      {&PolicyTable::flock_s, "flock_s"},
      {&PolicyTable::density, "density"},
      {&PolicyTable::value, "value"},
      {&PolicyTable::expected_rate, "expected_rate"},
      {&PolicyTable::collision_fraction, "collision_fraction"}};
  for (const auto& [field, name] : fields) {
    for (double bad :
         {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity()}) {
      PolicyTable t = good;
      std::vector<double>& f = t.*field;
      f[f.size() / 2] = bad;
      mark_non_finite_diverged(t);
      EXPECT_EQ(t.report.status, SolveStatus::diverged) << name;
      EXPECT_NE(t.report.failure.find(name), std::string::npos) << t.report.failure;
    }
  }
}

TEST(MfgSolve, OuWindUsesItsLongTimeDiffusion) {
  Scenario s = cheap();
  s.wind.model = WindModel::ou;
  s.wind.theta = 2.0;
  s.wind.sigma_u = 0.3;
  EXPECT_DOUBLE_EQ(position_diffusion(s), 0.5 * 0.15 * 0.15);
  s.wind.sigma_u = s.wind.eta * s.wind.theta;  // sigma_u / theta = eta: the brownian limit
  EXPECT_NEAR(position_diffusion(s), 0.5 * s.wind.eta * s.wind.eta, 1e-15);
}

}  // namespace mfswarm
