// Channel: R-bar over user layouts of several hotspots and over user maps. The one-hotspot list
// is the shorthand bit for bit; several hotspots are the share-weighted sum of each alone; a
// Gaussian hotspot matches a seeded Monte Carlo average; a map that draws a segment or a disc
// matches that hotspot within the map's midpoint-rule error.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/core/rng.hpp"
#include "mfswarm/core/units.hpp"

namespace mfswarm {
namespace {

Scenario plane() {
  Scenario s = paper_defaults();
  s.geometry.dims = 2;
  return s;
}

Scenario with(Scenario s, std::vector<Hotspot> spots) {
  s.users.hotspots = std::move(spots);
  return s;
}

// A map of `cells` x `cells` (plane) or `cells` (line) over the domain whose weight is each
// cell's area inside the disc (segment) of radius r about (cx, cy), from 8 x 8 sub-samples.
UserMap disc_map(const Scenario& s, int cells, double cx, double cy, double r) {
  const Geometry& g = s.geometry;
  const bool plane = g.dims == 2;
  UserMap m;
  m.file = "disc.csv";
  m.rows = cells;
  m.cols = plane ? cells : 1;
  const double hx = (g.x_max - g.x_min) / cells, hy = (g.y_max - g.y_min) / cells;
  double sum = 0.0;
  for (int j = 0; j < (plane ? cells : 1); ++j)
    for (int i = 0; i < cells; ++i) {
      int in = 0;
      for (int a = 0; a < 8; ++a)
        for (int b = 0; b < (plane ? 8 : 1); ++b) {
          const double x = g.x_min + (i + (a + 0.5) / 8) * hx;
          const double y = g.y_min + (j + (b + 0.5) / 8) * hy;
          in += plane ? std::hypot(x - cx, y - cy) <= r : std::abs(x - cx) <= r;
        }
      m.weight.push_back(in);
      sum += in;
    }
  for (double& w : m.weight) w /= sum;
  return m;
}

}  // namespace

// users.hotspots with one uniform hotspot of share 1 is the shorthand, bit for bit.
TEST(UserLayout, OneHotspotListIsTheShorthandBitForBit) {
  for (Scenario s : {paper_defaults(), plane()}) {
    const UserAveragedRate shorthand(s);
    const Scenario listed =
        with(s, {{s.users.center_x, s.users.center_y, HotspotShape::uniform, s.users.extent, 1.0}});
    const UserAveragedRate list(listed);
    for (double x : {0.0, 61.5, 150.0, 233.3, 300.0})
      for (double y : {0.0, 150.0, 271.0}) EXPECT_EQ(list.at(x, y), shorthand.at(x, y)) << x;
  }
}

// Two hotspots: R-bar is the share-weighted sum of each hotspot's own R-bar (rounding only).
TEST(UserLayout, TwoHotspotsAreTheShareWeightedSum) {
  for (Scenario s : {paper_defaults(), plane()}) {
    s.geometry.altitude = 50.0;
    const Hotspot a{80.0, 100.0, HotspotShape::uniform, 40.0, 0.3};
    const Hotspot b{220.0, 200.0, HotspotShape::gaussian, 12.0, 0.7};
    const UserAveragedRate both(with(s, {a, b}));
    const UserAveragedRate ra(with(s, {{a.center_x, a.center_y, a.shape, a.size, 1.0}}));
    const UserAveragedRate rb(with(s, {{b.center_x, b.center_y, b.shape, b.size, 1.0}}));
    EXPECT_EQ(both.hotspots(), 2);
    for (double x : {0.0, 80.0, 150.0, 220.0, 300.0})
      for (double y : {0.0, 100.0, 200.0}) {
        const double want = 0.3 * ra.at(x, y) + 0.7 * rb.at(x, y);
        EXPECT_NEAR(both.at(x, y), want, 1e-14 * want) << x << "," << y;
      }
  }
}

// A Gaussian hotspot (std 15 m, truncated at 4 std) against a seeded Monte Carlo average over
// n = 200000 users drawn by rejection: within the 99% interval 2.576 se. At 50 m the rate falls
// steeply with distance, so the test sees the law, not only its mean.
TEST(UserLayout, GaussianHotspotMatchesMonteCarlo) {
  for (Scenario s : {paper_defaults(), plane()}) {
    s.geometry.altitude = 50.0;
    const bool is_plane = s.geometry.dims == 2;
    const Hotspot h{150.0, 150.0, HotspotShape::gaussian, 15.0, 1.0};
    const UserAveragedRate rbar(with(s, {h}));
    const ChannelParams c = ChannelParams::from(s);
    const Rng rng(11, 0);
    for (const auto& z :
         {std::array<double, 2>{150.0, 150.0}, std::array<double, 2>{190.0, 120.0}}) {
      const int n = 200000;
      double sum = 0.0, sum2 = 0.0;
      int taken = 0;
      for (std::uint32_t i = 0; taken < n; ++i) {
        const auto g = rng.normal2(i, 0, Purpose::test);
        if (g[0] * g[0] + (is_plane ? g[1] * g[1] : 0.0) > 16.0) continue;
        const double ux = h.center_x + h.size * g[0], uy = h.center_y + h.size * g[1];
        const double d = is_plane ? std::hypot(z[0] - ux, z[1] - uy) : std::abs(z[0] - ux);
        const double f = expected_rate(c, d);
        sum += f;
        sum2 += f * f;
        ++taken;
      }
      const double mean = sum / n, se = std::sqrt((sum2 / n - mean * mean) / (n - 1.0));
      EXPECT_NEAR(rbar.at(z[0], z[1]), mean, 2.576 * se) << z[0] << "," << z[1];
    }
  }
}

// A map that draws the paper's segment (line) or disc (plane): one term per cell at its centre
// is the midpoint rule, so the error is second order in the cell size plus the boundary cells'
// sub-sampled areas. Asserted: below 2e-5 relative on 1 m cells (line) and 2 m cells (plane),
// and smaller on finer cells than on coarser ones.
TEST(UserLayout, MapOfADiscMatchesTheDiscHotspot) {
  for (Scenario s : {paper_defaults(), plane()}) {
    s.geometry.altitude = 50.0;  // a rate that varies: the test has something to resolve
    const bool is_plane = s.geometry.dims == 2;
    const UserAveragedRate disc(s);
    Scenario coarse = s, fine = s;
    coarse.users.map = disc_map(s, is_plane ? 50 : 100, 150.0, 150.0, 30.0);
    fine.users.map = disc_map(s, is_plane ? 150 : 300, 150.0, 150.0, 30.0);
    const UserAveragedRate rc(coarse), rf(fine);
    EXPECT_FALSE(rc.hotspots());
    for (double x : {0.0, 120.0, 150.0, 200.0, 300.0}) {
      const double y = is_plane ? 140.0 : 0.0;
      const double want = disc.at(x, y);
      const double ec = std::abs(rc.at(x, y) - want) / want;
      const double ef = std::abs(rf.at(x, y) - want) / want;
      EXPECT_LT(ef, 2e-5) << "x = " << x << (is_plane ? " plane" : " line");
      EXPECT_LT(ef, ec + 1e-9) << "x = " << x;
    }
  }
}

// A kilometre-wide Gaussian at low altitude (RMa-AV at 30 m, std 250 m on a 2 km line: the
// configs/rma_wide.yaml layout): E[R] changes on the scale of the 30 m height, far below the
// support, so the rule is split into panels of at most 30 m. Against a fine midpoint sum (40000
// intervals of 5 cm): within 1e-6 relative, and R-bar is unimodal about the centre.
TEST(UserLayout, WideGaussianAtLowAltitudeMatchesAFineSum) {
  Scenario s = paper_defaults();
  s.channel.scenario = ChannelScenario::rma_av;
  s.geometry.altitude = 30.0;
  s.geometry.x_max = 2000.0;
  s.users.hotspots = {{1000.0, 0.0, HotspotShape::gaussian, 250.0, 1.0}};
  const UserAveragedRate rbar(s);
  const ChannelParams c = ChannelParams::from(s);
  double last = 0.0;
  for (double x : {0.0, 400.0, 700.0, 900.0, 960.0, 1000.0}) {
    const int m = 40000;
    double sum = 0.0, norm = 0.0;
    for (int k = 0; k < m; ++k) {
      const double u = 2000.0 * (k + 0.5) / m, t = (u - 1000.0) / 250.0;
      const double w = std::exp(-0.5 * t * t);
      sum += w * expected_rate(c, std::abs(x - u));
      norm += w;
    }
    const double want = sum / norm;
    EXPECT_NEAR(rbar.at(x), want, 1e-6 * want) << "x = " << x;
    EXPECT_GT(rbar.at(x), last) << "x = " << x;  // rises towards the centre
    last = rbar.at(x);
  }
}

// A support far wider than the height would need more nodes than the solve can afford: refused
// with the key, before anything is allocated (a 2 km Gaussian in the plane at 10.5 m).
TEST(UserLayout, TooManyNodesIsAnInputError) {
  Scenario s = paper_defaults();
  s.geometry.dims = 2;
  s.channel.scenario = ChannelScenario::rma_av;
  s.geometry.altitude = 10.5;
  s.geometry.x_max = s.geometry.y_max = 2000.0;
  s.users.hotspots = {{1000.0, 1000.0, HotspotShape::gaussian, 250.0, 1.0}};
  try {
    const UserAveragedRate rbar(s);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().front().key, "users.hotspots");
    EXPECT_NE(e.problems().front().message.find("466944 quadrature nodes"), std::string::npos)
        << e.problems().front().message;
  }
}

}  // namespace mfswarm
