// The multi-population game (users.types, docs/types.md): K identical types are the one
// population, each type keeps its mass and positivity, mirror-image hotspots give mirror-image type
// tables, and each type's R-bar_k averages over its own users (their mass-weighted sum is R-bar).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/channel/type_rate.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/mfg/fixed_point.hpp"
#include "mfswarm/mfg/grid.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::max_abs;

Scenario cheap_line() {
  Scenario s = paper_defaults();
  s.mfg.dx = 1.0;
  s.mfg.dt = 0.1;
  return s;
}

std::vector<double> line_rate(const Scenario& s, const Grid& g) {
  const UserAveragedRate rbar(s);
  std::vector<double> r(g.cells());
  for (int i = 0; i < g.cells(); ++i) {
    const double z[2] = {g.space[0].at(i), 0.0};
    r[i] = rbar(z);
  }
  return r;
}

// Two mirror-image hotspots about x = 150 m, a type each, the swarm starting at the centre without
// wind, a light airframe and weak flocking, so each type leans towards its own users.
Scenario mirror_types() {
  Scenario s = load_scenario_string(
      "users:\n"
      "  types: hotspot\n"
      "  hotspots:\n"
      "    - {center_x: 75, extent: 30, share: 0.5}\n"
      "    - {center_x: 225, extent: 30, share: 0.5}\n"
      "initial:\n  mean_x: 150\n"
      "wind:\n  mean_x: 0\n"
      "costs:\n  a_m: 0.01\n  w_f: 0.001\n"
      "time:\n  horizon: 20\n"
      "mfg:\n  dx: 1\n  dt: 0.1\n",
      "mirror");
  return s;
}

// K = 3 types that each hold every user (the same R-bar, mass 1/3) are the one-population game:
// the same control in every type, a third of the density each. Tolerance: the fixed point's 1e-6
// on the relative change of v, with a factor 10 for the different iteration paths.
TEST(MfgTypes, IdenticalTypesAreTheOnePopulationGame) {
  const Scenario s = cheap_line();
  const Grid g = make_grid(s);
  const std::vector<double> rate = line_rate(s, g);
  const PolicyTable one = solve_mfg_on_grid(s, g, rate);
  ASSERT_EQ(one.report.status, SolveStatus::converged);
  std::vector<TypeRate> three(3);
  for (TypeRate& t : three) {
    t.rate = rate;
    t.mass = 1.0 / 3.0;
  }
  const PolicyTable typed = solve_mfg_on_grid(s, g, three);
  ASSERT_EQ(typed.report.status, SolveStatus::converged);
  ASSERT_EQ(typed.types.size(), 3u);
  const double vmax = max_abs(one.velocity), mmax = max_abs(one.density);
  ASSERT_GT(vmax, 0.0);
  for (const PolicyType& t : typed.types) {
    double dv = 0.0, dm = 0.0;
    for (size_t i = 0; i < one.velocity.size(); ++i)
      dv = std::max(dv, std::abs(t.velocity[i] - one.velocity[i]));
    for (size_t i = 0; i < one.density.size(); ++i)
      dm = std::max(dm, std::abs(3.0 * t.density[i] - one.density[i]));
    EXPECT_LT(dv, 1e-5 * vmax) << t.name;
    EXPECT_LT(dm, 1e-5 * mmax) << t.name;
  }
  double dv = 0.0;  // the table's own velocity is the types' mass-weighted mean
  for (size_t i = 0; i < one.velocity.size(); ++i)
    dv = std::max(dv, std::abs(typed.velocity[i] - one.velocity[i]));
  EXPECT_LT(dv, 1e-5 * vmax);
}

// Each type's density keeps its mass pi_k at every level to round-off and stays >= 0; the total
// is the sum of the types'.
TEST(MfgTypes, EachTypeKeepsItsMassAndPositivity) {
  const Scenario s = mirror_types();
  const PolicyTable t = solve_mfg(s);
  ASSERT_EQ(t.report.status, SolveStatus::converged);
  ASSERT_EQ(t.types.size(), 2u);
  const int n = t.cells(), nt = t.time.size;
  const double dx = t.space[0].step;
  for (const PolicyType& pt : t.types) {
    EXPECT_EQ(pt.mass, 0.5);
    for (int k = 0; k < nt; ++k) {
      double mass = 0.0, lo = 0.0;
      for (int i = 0; i < n; ++i) {
        const double m = pt.density[static_cast<size_t>(k) * n + i];
        mass += m * dx;
        lo = std::min(lo, m);
      }
      EXPECT_NEAR(mass, pt.mass, 1e-12) << pt.name << " level " << k;
      EXPECT_GE(lo, 0.0) << pt.name << " level " << k;
    }
  }
  for (size_t i = 0; i < t.density.size(); ++i)
    ASSERT_EQ(t.density[i], t.types[0].density[i] + t.types[1].density[i]) << i;
}

// Mirror-image hotspots and a start on the mirror line: type 1's table is type 0's mirrored,
// v_1(t, x) = -v_0(t, 300 - x) and m_1(t, x) = m_0(t, 300 - x), to round-off; and each type flies
// towards its own users (type 0 to -x at the start).
TEST(MfgTypes, MirrorHotspotsGiveMirrorImageTypeTables) {
  const Scenario s = mirror_types();
  const PolicyTable t = solve_mfg(s);
  ASSERT_EQ(t.report.status, SolveStatus::converged);
  const int n = t.cells(), nt = t.time.size;
  const PolicyType &a = t.types[0], &b = t.types[1];
  const double vmax = max_abs(a.velocity), mmax = max_abs(a.density);
  double dv = 0.0, dm = 0.0;
  for (int k = 0; k < nt; ++k)
    for (int i = 0; i < n; ++i) {
      const size_t p = static_cast<size_t>(k) * n + i, q = static_cast<size_t>(k) * n + (n - 1 - i);
      dv = std::max(dv, std::abs(a.velocity[p] + b.velocity[q]));
      dm = std::max(dm, std::abs(a.density[p] - b.density[q]));
    }
  EXPECT_LT(dv, 1e-9 * vmax) << "velocity asymmetry " << dv << " of " << vmax;
  EXPECT_LT(dm, 1e-9 * mmax) << "density asymmetry " << dm << " of " << mmax;
  // Type 0's users are at 75 m: its swarm's mean velocity at t = 0 points to -x.
  double mv = 0.0;
  for (int i = 0; i < n; ++i) mv += a.density[i] * a.velocity[i];
  EXPECT_LT(mv, 0.0);
}

// R-bar_k averages over type k's users alone, so sum_k pi_k R-bar_k is the layout's R-bar: for
// hotspot types exactly the hotspots' own averages, for bins to the quadratures' accuracy.
TEST(MfgTypes, TypeRatesSumToTheLayoutsRate) {
  for (const char* types : {"hotspot", "bins"}) {
    Scenario s = mirror_types();
    s.users.types = std::string(types) == "bins" ? UserTypes::bins : UserTypes::hotspot;
    s.users.type_count = 3;
    const TypeRates tr(s);
    const UserAveragedRate rbar(s);
    for (double x : {0.5, 60.0, 75.0, 150.0, 231.0, 299.5}) {
      double sum = 0.0;
      for (int k = 0; k < tr.count(); ++k) sum += tr.mass(k) * tr.at(k, x);
      const double z[2] = {x, 0.0};
      EXPECT_NEAR(sum, rbar(z), 1e-6 * rbar(z)) << types << " at x = " << x;
    }
  }
}

// The typed solve gives the same bits on one thread and on two.
TEST(MfgTypes, TypedSolveIsTheSameOnOneAndTwoThreads) {
  const Scenario s = mirror_types();
  SolveOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const PolicyTable a = solve_mfg(s, one), b = solve_mfg(s, two);
  ASSERT_EQ(a.types.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(a.types[k].velocity, b.types[k].velocity) << k;
    EXPECT_EQ(a.types[k].density, b.types[k].density) << k;
  }
  EXPECT_EQ(a.velocity, b.velocity);
}

}  // namespace
}  // namespace mfswarm
