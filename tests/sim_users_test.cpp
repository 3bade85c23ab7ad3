// Agents: the users drawn from a layout follow it. Each hotspot holds its share of the users, a
// Gaussian hotspot has its (truncated) std, a map's cells their weights, all within binomial or
// sampling CIs; the one-hotspot list draws the shorthand's users bit for bit.
#include <gtest/gtest.h>

#include <cmath>

#include "mfswarm/core/rng.hpp"
#include "mfswarm/sim/swarm_state.hpp"

namespace mfswarm {
namespace {

UserLinks draw(const Scenario& s, int n, int pairing_seed = 3) {
  Scenario t = s;
  t.geometry.num_uavs = n;
  SwarmState st;
  st.resize(n, t.geometry.dims);
  const Rng rng(static_cast<std::uint32_t>(pairing_seed), 0);
  init_swarm(t, rng, st);
  UserLinks users;
  init_users(t, rng, st, users);
  return users;
}

// 4 standard errors of a binomial share p over n draws.
double band(double p, int n) { return 4.0 * std::sqrt(p * (1 - p) / n); }

}  // namespace

TEST(SimUsers, OneHotspotListDrawsTheShorthandsUsers) {
  for (int dims : {1, 2}) {
    Scenario s = paper_defaults();
    s.geometry.dims = dims;
    const UserLinks a = draw(s, 500);
    s.users.hotspots = {
        {s.users.center_x, s.users.center_y, HotspotShape::uniform, s.users.extent, 1.0}};
    const UserLinks b = draw(s, 500);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
  }
}

// Plane, N = 40000: a uniform disc (share 0.3) and a Gaussian (share 0.7, std 10 m). Shares within
// 4 binomial standard errors; the Gaussian's per-axis std within 2% (truncation at 4 std takes
// 0.1% of its variance; the sample std's relative standard error is 0.4%); nobody outside the
// supports.
TEST(SimUsers, HotspotsHoldTheirSharesAndShapes) {
  Scenario s = paper_defaults();
  s.geometry.dims = 2;
  s.users.hotspots = {{70.0, 80.0, HotspotShape::uniform, 40.0, 0.3},
                      {210.0, 200.0, HotspotShape::gaussian, 10.0, 0.7}};
  const int n = 40000;
  const UserLinks u = draw(s, n);
  int in_a = 0, in_b = 0;
  double sx = 0, sxx = 0;
  for (int i = 0; i < n; ++i) {
    const double da = std::hypot(u.x[i] - 70.0, u.y[i] - 80.0);
    const double db = std::hypot(u.x[i] - 210.0, u.y[i] - 200.0);
    if (da <= 20.0) {
      ++in_a;
    } else {
      ASSERT_LE(db, 40.0 + 1e-9) << i;
      ++in_b;
      sx += u.x[i] - 210.0;
      sxx += (u.x[i] - 210.0) * (u.x[i] - 210.0);
    }
  }
  EXPECT_NEAR(in_a / double(n), 0.3, band(0.3, n));
  EXPECT_EQ(in_a + in_b, n);
  const double m = sx / in_b, sd = std::sqrt(sxx / in_b - m * m);
  EXPECT_NEAR(sd, 10.0, 0.2);
}

// Line map of 4 cells over [0, 300] with weights 1:0:2:1: each cell's count within 4 binomial
// standard errors, none in the empty cell, users uniform inside their cell (mean at the centre).
TEST(SimUsers, MapCellsHoldTheirWeights) {
  Scenario s = paper_defaults();
  s.users.map = {"m.csv", 4, 1, {0.25, 0.0, 0.5, 0.25}};
  const int n = 40000;
  const UserLinks u = draw(s, n);
  int count[4] = {0, 0, 0, 0};
  double sum[4] = {0, 0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const int c = std::min(3, static_cast<int>(u.x[i] / 75.0));
    ++count[c];
    sum[c] += u.x[i];
  }
  EXPECT_EQ(count[1], 0);
  for (int c : {0, 2, 3}) {
    const double p = s.users.map.weight[c];
    EXPECT_NEAR(count[c] / double(n), p, band(p, n)) << c;
    // Uniform on a 75 m cell: std 21.65 m; 4 standard errors of the mean.
    EXPECT_NEAR(sum[c] / count[c], 75.0 * (c + 0.5), 4.0 * 21.65 / std::sqrt(count[c])) << c;
  }
}

}  // namespace mfswarm
