// Channel: the expected rate averaged over the ground users (segment on the line, disc in the
// plane), against fine trapezoid sums and a seeded Monte Carlo average.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/core/rng.hpp"
#include "mfswarm/core/units.hpp"

namespace mfswarm {
namespace {

// (1/e) int E[R](|x - u|) du over the user segment by the trapezoid rule with m intervals.
// The trapezoid error is O((e/m)^2 f''), about 1e-12 relative for m = 20000 on the paper's line.
double trapezoid_line(const Scenario& s, double x, int m) {
  const ChannelParams c = ChannelParams::from(s);
  const double a = s.users.center_x - 0.5 * s.users.extent, e = s.users.extent;
  double sum = 0.0;
  for (int k = 0; k <= m; ++k) {
    const double u = a + e * k / m;
    const double f = expected_rate(c, std::abs(x - u));
    sum += (k == 0 || k == m) ? 0.5 * f : f;
  }
  return sum / m;
}

}  // namespace

// The paper's line with 16 Gauss–Legendre nodes: relative 1e-11 against the trapezoid sum.
TEST(UserAveragedRate, LineMatchesFineTrapezoid) {
  const Scenario s = paper_defaults();
  const UserAveragedRate rbar(s);
  EXPECT_EQ(rbar.nodes(), 16);
  for (double x : {0.0, 75.0, 140.0, 150.0, 210.0, 300.0}) {
    const double want = trapezoid_line(s, x, 20000);
    EXPECT_NEAR(rbar.at(x), want, 1e-11 * want) << "x=" << x;
    EXPECT_EQ(rbar(&x), rbar.at(x));
  }
}

// Where the P_LOS kink at d1 lies inside the user segment (h = 100 m: d1 = 155.16 m; users on
// [0, 600], UAV at 0), the rule loses its spectral rate. Its error is still below 1e-4 relative
// at 16 nodes and shrinks with more nodes.
TEST(UserAveragedRate, KinkAtD1CostsAccuracyButConverges) {
  Scenario s = paper_defaults();
  s.geometry.altitude = 100.0;
  s.users.center_x = 300.0;
  s.users.extent = 600.0;
  s.geometry.x_max = 600.0;
  const double x = 0.0;
  const double want = trapezoid_line(s, x, 200000);
  s.channel.user_nodes = 16;
  const double err16 = std::abs(UserAveragedRate(s).at(x) - want) / want;
  s.channel.user_nodes = 64;
  const double err64 = std::abs(UserAveragedRate(s).at(x) - want) / want;
  EXPECT_LT(err16, 1e-4);
  EXPECT_LT(err64, err16);
  EXPECT_LT(err64, 1e-5);
}

// A point user set (extent 0) gives the plain expected rate; the average is symmetric about the
// user centre.
TEST(UserAveragedRate, PointUsersAndSymmetry) {
  Scenario s = paper_defaults();
  const UserAveragedRate rbar(s);
  for (double d : {5.0, 40.0, 120.0}) EXPECT_NEAR(rbar.at(150.0 + d), rbar.at(150.0 - d), 1e-9);
  s.users.extent = 0.0;
  const UserAveragedRate point(s);
  const ChannelParams c = ChannelParams::from(s);
  EXPECT_NEAR(point.at(190.0), expected_rate(c, 40.0), 1e-9 * expected_rate(c, 40.0));
}

// Plane: users uniform on the disc of radius 30 m about (150, 150). Seeded Monte Carlo with
// n = 100000 users (uniform in the disc by r = rho sqrt(u1), theta = 2 pi u2): the quadrature
// value lies within the 99% interval 2.576 s / sqrt(n).
TEST(UserAveragedRate, DiscMatchesMonteCarlo) {
  Scenario s = paper_defaults();
  s.geometry.dims = 2;
  const UserAveragedRate rbar(s);
  EXPECT_EQ(rbar.nodes(), 16 * 16);
  const ChannelParams c = ChannelParams::from(s);
  const Rng rng(5, 0);
  const double rho = 0.5 * s.users.extent;
  for (const auto& z : {std::array<double, 2>{150.0, 150.0}, std::array<double, 2>{20.0, 260.0}}) {
    const int n = 100000;
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < n; ++i) {
      const auto u = rng.uniform2(static_cast<std::uint32_t>(i), 0, Purpose::test);
      const double r = rho * std::sqrt(u[0]), th = 2.0 * kPi * u[1];
      const double f = expected_rate(
          c, std::hypot(z[0] - 150.0 - r * std::cos(th), z[1] - 150.0 - r * std::sin(th)));
      sum += f;
      sum2 += f * f;
    }
    const double mean = sum / n;
    const double se = std::sqrt((sum2 / n - mean * mean) / (n - 1.0));
    EXPECT_NEAR(rbar(z.data()), mean, 2.576 * se) << z[0] << "," << z[1];
    // The interval is far tighter than the spread of R-bar over the disc's neighbourhood.
    EXPECT_LT(2.576 * se, 1e-4 * mean);
  }
  // A point user set in the plane: the plain expected rate at the distance to the centre.
  s.users.extent = 0.0;
  const UserAveragedRate point(s);
  const double er = expected_rate(c, std::hypot(30.0, 40.0));
  EXPECT_NEAR(point.at(180.0, 190.0), er, 1e-12 * er);
}

// Plane: the polar rule against a fine midpoint sum in (r^2, theta), uniform in area (400 x 200
// points: second order in r^2, spectral in the periodic theta; error about 1e-8 relative), and the
// symmetry it relies on: R-bar depends on the distance to the disc's centre alone.
TEST(UserAveragedRate, DiscMatchesFinePolarSumAndIsRotationallySymmetric) {
  Scenario s = paper_defaults();
  s.geometry.dims = 2;
  const UserAveragedRate rbar(s);
  const ChannelParams c = ChannelParams::from(s);
  const double rho = 0.5 * s.users.extent;
  for (double q : {0.0, 12.0, 60.0, 150.0}) {
    const int mr = 400, mt = 200;
    double sum = 0.0;
    for (int a = 0; a < mr; ++a) {
      const double r = rho * std::sqrt((a + 0.5) / mr);
      for (int b = 0; b < mt; ++b) {
        const double th = 2.0 * kPi * (b + 0.5) / mt;
        sum += expected_rate(c, std::hypot(q - r * std::cos(th), r * std::sin(th)));
      }
    }
    const double want = sum / (static_cast<double>(mr) * mt);
    EXPECT_NEAR(rbar.hotspot_at_distance(0, q), want, 1e-7 * want) << q;
    // The same distance in four directions gives the same value; at() is hotspot 0 at the distance.
    EXPECT_EQ(rbar.at(150.0 + q, 150.0), rbar.hotspot_at_distance(0, q));
    EXPECT_NEAR(rbar.at(150.0, 150.0 - q), rbar.hotspot_at_distance(0, q), 1e-12 * want);
    EXPECT_NEAR(rbar.at(150.0 + q / std::sqrt(2.0), 150.0 + q / std::sqrt(2.0)),
                rbar.hotspot_at_distance(0, q), 1e-12 * want);
  }
}

}  // namespace mfswarm
