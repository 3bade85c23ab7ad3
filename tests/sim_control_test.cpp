// Control modes: `table` interpolation is exact on bilinear (line) and trilinear (plane) fields;
// `local` equals `table` when the UAV's own rate equals R-bar; `none` needs no table; UAVs outside
// the table's domain are counted.
#include <gtest/gtest.h>

#include <random>

#include "mfswarm/policy/sampler.hpp"
#include "mfswarm/sim/local_control.hpp"
#include "mfswarm/sim/step.hpp"
#include "sim_fixtures.hpp"

namespace mfswarm {
namespace {

struct Controlled {
  Scenario s;
  PolicyTable table;
  StepParams p;
  SwarmState st;
  UserLinks users;
  Controlled(Scenario sc, PolicyTable t)
      : s(sc), table(std::move(t)), p(StepParams::make(s, &table, ChannelParams{})) {
    st.resize(p.n, p.dims);
    users.x.assign(p.n, 0.0);
    users.y.assign(p.n, 0.0);
  }
};

// Random positions inside the table's node range and random times inside its time range.
void scatter(Controlled& c, std::mt19937_64& gen) {
  const PolicyTable& t = c.table;
  std::uniform_real_distribution<double> ux(t.space[0].front(), t.space[0].back());
  std::uniform_real_distribution<double> uy(t.space[1].front(), t.space[1].back());
  for (int i = 0; i < c.st.n; ++i) {
    c.st.x[i] = ux(gen);
    c.st.y[i] = c.p.dims == 2 ? uy(gen) : 0.0;
  }
}

TEST(SimControl, TableInterpolationIsExactOnBilinearFields) {
  std::mt19937_64 gen(11);
  // Line: v(t, x) = 0.3 - 0.02 t + 0.01 x + 0.001 t x.
  auto v1 = [](int, double t, double x, double) {
    return 0.3 - 0.02 * t + 0.01 * x + 1e-3 * t * x;
  };
  Scenario s = test::small_line(200, 2.0, 1);
  s.sim.control = ControlMode::table;
  Controlled c(s, test::make_table(1, UniformAxis::nodes(0, 2, 5), UniformAxis::cells(0, 300, 60),
                                   {}, {v1, {}, {}, {}, {}}));
  for (int k : {0, 7, 13, 40}) {
    scatter(c, gen);
    c.st.step = k;
    control_phase(c.p, c.users, c.st);
    const double t = k * s.sim.dt;
    for (int i = 0; i < c.st.n; ++i) ASSERT_NEAR(c.st.vx[i], v1(0, t, c.st.x[i], 0), 1e-12);
  }
  EXPECT_EQ(c.st.out_of_table, 0);

  // Plane: each component trilinear in (t, x, y).
  auto v2 = [](int d, double t, double x, double y) {
    return d == 0 ? 0.1 + 0.01 * x - 0.02 * y + 1e-4 * x * y * (1 + t)
                  : -0.2 + 0.03 * t + 1e-3 * x - 2e-4 * t * y;
  };
  Scenario q = s;
  q.geometry.dims = 2;
  Controlled c2(q, test::make_table(2, UniformAxis::nodes(0, 2, 3), UniformAxis::cells(0, 300, 30),
                                    UniformAxis::cells(0, 300, 20), {v2, {}, {}, {}, {}}));
  for (int k : {0, 11, 40}) {
    scatter(c2, gen);
    c2.st.step = k;
    control_phase(c2.p, c2.users, c2.st);
    const double t = k * s.sim.dt;
    for (int i = 0; i < c2.st.n; ++i) {
      ASSERT_NEAR(c2.st.vx[i], v2(0, t, c2.st.x[i], c2.st.y[i]), 1e-12);
      ASSERT_NEAR(c2.st.vy[i], v2(1, t, c2.st.x[i], c2.st.y[i]), 1e-12);
    }
  }
}

TEST(SimControl, LocalEqualsTableWhenTheOwnRateIsRbar) {
  // Proposition 1: v = (2 w_f Q - grad psi) / (a_m w_e rate_unit / R + 2 w_f S). With S and R-bar
  // constant and Q, grad psi bilinear, the table's v* is bilinear too, so `local` fed with
  // R = R-bar must equal `table` everywhere, not only at nodes.
  const double rbar = 2.5e6, s_const = 0.4;
  auto q = [](int, double t, double x, double) { return 0.2 + 0.01 * x - 0.05 * t; };
  auto g = [](int, double t, double x, double) { return -0.1 + 0.002 * x * (1 + t); };
  PolicyTable proto;
  const double m = proto.a_m * proto.w_e * proto.rate_unit / rbar + s_const;
  auto v = [&](int d, double t, double x, double y) { return (q(d, t, x, y) - g(d, t, x, y)) / m; };
  const test::TableFields f{v, g, q, [&](double, double, double) { return s_const; },
                            [&](double, double) { return rbar; }};
  Scenario s = test::small_line(150, 2.0, 1);
  s.sim.control = ControlMode::table;
  Controlled tab(
      s, test::make_table(1, UniformAxis::nodes(0, 2, 5), UniformAxis::cells(0, 300, 60), {}, f));
  s.sim.control = ControlMode::local;
  s.sim.local_rate = LocalRate::instantaneous;
  Controlled loc(s, tab.table);
  std::mt19937_64 gen(3);
  scatter(tab, gen);
  loc.st.x = tab.st.x;
  for (double& r : loc.st.rate) r = rbar;
  tab.st.step = loc.st.step = 9;
  control_phase(tab.p, tab.users, tab.st);
  control_phase(loc.p, loc.users, loc.st);
  for (int i = 0; i < tab.st.n; ++i) ASSERT_NEAR(loc.st.vx[i], tab.st.vx[i], 1e-12);
  // A better own link (higher R) lowers M, so the UAV moves faster in the same direction.
  for (double& r : loc.st.rate) r = 4.0 * rbar;
  control_phase(loc.p, loc.users, loc.st);
  for (int i = 0; i < tab.st.n; ++i) {
    if (std::abs(tab.st.vx[i]) < 1e-9) continue;
    ASSERT_GT(std::abs(loc.st.vx[i]), std::abs(tab.st.vx[i]));
    ASSERT_GT(loc.st.vx[i] * tab.st.vx[i], 0.0);
  }
}

TEST(SimControl, LocalWithExpectedRateUsesTheOwnLinksMeanRate) {
  // local_rate = expected: R is E[R] of the UAV's own link at its d2d, tabulated on 2048
  // intervals; linear interpolation of the smooth E[R] errs far below 1e-6 relative.
  auto q = [](int, double, double x, double) { return 0.2 + 0.01 * x; };
  const test::TableFields f{{}, {}, q, [](double, double, double) { return 0.3; }, {}};
  Scenario s = test::small_line(40, 2.0, 1);
  s.sim.control = ControlMode::local;
  s.sim.local_rate = LocalRate::expected;
  PolicyTable t =
      test::make_table(1, UniformAxis::nodes(0, 2, 3), UniformAxis::cells(0, 300, 30), {}, f);
  const ChannelParams c = ChannelParams::from(s);
  const StepParams p = StepParams::make(s, &t, c);
  SwarmState st;
  st.resize(40, 1);
  UserLinks users{std::vector<double>(40, 150.0), std::vector<double>(40, 0.0), {}};
  for (int i = 0; i < 40; ++i) st.x[i] = 10.0 + 7.0 * i;
  control_phase(p, users, st);
  const PolicySampler sampler(t);
  for (int i = 0; i < 40; ++i) {
    const double z[2] = {st.x[i], 0.0};
    double v[2];
    local_control(*p.hamiltonian, t, sampler.sample(0.0, z),
                  expected_rate(c, std::abs(st.x[i] - 150.0)), v);
    EXPECT_NEAR(st.vx[i], v[0], 1e-6 * std::abs(v[0])) << i;
  }
}

TEST(SimControl, NoneNeedsNoTableAndUavsOutsideTheTableAreCounted) {
  Scenario s = test::small_line(10, 1.0, 1);
  s.sim.control = ControlMode::none;
  StepParams p = StepParams::make(s, nullptr, ChannelParams{});
  SwarmState st;
  st.resize(10, 1);
  UserLinks users{std::vector<double>(10, 0.0), std::vector<double>(10, 0.0), {}};
  for (double& v : st.vx) v = 5.0;
  control_phase(p, users, st);
  for (double v : st.vx) EXPECT_EQ(v, 0.0);

  // A table covering only [100, 200] m: UAVs at 50 and 250 m are outside it, at 100 m inside.
  s.sim.control = ControlMode::table;
  Controlled c(
      s, test::make_table(1, UniformAxis::nodes(0, 1, 2), UniformAxis::cells(100, 200, 10), {},
                          {[](int, double, double, double) { return 1.0; }, {}, {}, {}, {}}));
  c.st.x = {50, 100, 150, 150, 150, 150, 150, 150, 199.99, 250};
  control_phase(c.p, c.users, c.st);
  EXPECT_EQ(c.st.out_of_table, 2);
  for (double v : c.st.vx) EXPECT_DOUBLE_EQ(v, 1.0);  // clamped to the edge value
  c.st.step = 1000;  // t = 50 s, beyond the table's 1 s: every UAV is outside
  control_phase(c.p, c.users, c.st);
  EXPECT_EQ(c.st.out_of_table, 2 + 10);
}

}  // namespace
}  // namespace mfswarm
