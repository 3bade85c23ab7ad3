// The energy-per-bit floor (docs/model.md section 13): R_best against a brute-force scan of UAV
// and user positions on fine grids, in every channel model, and the saving ceiling's CI.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/channel/energy_floor.hpp"

namespace mfswarm {
namespace {

// The largest E[R] of a UAV over a grid of its positions (step `du` over the domain, both axes in
// the plane) against a grid of user positions (step `du_user` over each hotspot's support) [bit/s].
double brute_force_best(const Scenario& s, double du, double du_user) {
  const ChannelParams c = ChannelParams::from(s);
  const Geometry& g = s.geometry;
  const bool plane = g.dims == 2;
  const int nx = static_cast<int>(std::lround((g.x_max - g.x_min) / du));
  const int ny = plane ? static_cast<int>(std::lround((g.y_max - g.y_min) / du)) : 0;
  double best = 0.0;
  for (const Hotspot& h : user_hotspots(s.users)) {
    const double r = hotspot_radius(h);
    const int nu = std::max(1, static_cast<int>(std::lround(2.0 * r / du_user)));
    for (int a = 0; a <= nu; ++a)
      for (int b = 0; b <= (plane ? nu : 0); ++b) {
        const double ux = h.center_x - r + 2.0 * r * a / nu;
        const double uy = plane ? h.center_y - r + 2.0 * r * b / nu : 0.0;
        if (plane && std::hypot(ux - h.center_x, uy - h.center_y) > r * (1.0 + 1e-12)) continue;
        for (int i = 0; i <= nx; ++i)
          for (int j = 0; j <= ny; ++j) {
            const double x = g.x_min + du * i, y = plane ? g.y_min + du * j : 0.0;
            best = std::max(best, expected_rate(c, std::hypot(x - ux, y - uy)));
          }
      }
  }
  return best;
}

void expect_matches_brute_force(const Scenario& s, double du, double du_user, const char* what) {
  const EnergyFloor f = energy_floor(s);
  const double brute = brute_force_best(s, du, du_user);
  EXPECT_GE(f.rate_best, brute * (1.0 - 1e-13)) << what;  // a bound over the grid
  EXPECT_NEAR(f.rate_best, brute, 1e-9 * brute) << what;  // and reached on it
  EXPECT_NEAR(f.energy_floor, f.power_w / f.rate_best, 1e-22) << what;
  EXPECT_NEAR(f.power_w, ChannelParams::from(s).tx_power_w + s.costs.a_e, 1e-15) << what;
}

}  // namespace

// The paper's line: directly above a user, 3.423 Mbit/s and 5.830e-8 J/bit.
TEST(EnergyFloor, PaperLineMatchesBruteForce) {
  const Scenario s = paper_defaults();
  expect_matches_brute_force(s, 0.5, 0.5, "paper");
  const EnergyFloor f = energy_floor(s);
  EXPECT_NEAR(f.best_d2d, 0.0, 1e-6);
  EXPECT_NEAR(f.rate_best, expected_rate(ChannelParams::from(s), 0.0), 1e-6);
  EXPECT_NEAR(f.rate_best, 3.423e6, 1e3);
  EXPECT_NEAR(f.energy_floor, 5.8297e-8, 1e-12);
}

// Every channel model, low and high, 3GPP and paper shadowing, with and without fading, a_e > 0.
TEST(EnergyFloor, EveryModelMatchesBruteForce) {
  for (ChannelScenario m :
       {ChannelScenario::umi_av, ChannelScenario::uma_av, ChannelScenario::rma_av})
    for (double h : {30.0, 50.0, 300.0})
      for (ShadowingModel sh : {ShadowingModel::paper, ShadowingModel::tgpp})
        for (FadingModel fa : {FadingModel::rayleigh, FadingModel::none}) {
          Scenario s = paper_defaults();
          s.channel.scenario = m;
          s.geometry.altitude = h;
          s.channel.shadowing = sh;
          s.channel.fading = fa;
          s.costs.a_e = 0.5;
          expect_matches_brute_force(s, 1.0, 2.0, "model/height/shadowing/fading");
        }
}

// Two hotspots in the plane, and a wide Gaussian at low altitude on a 2 km line.
TEST(EnergyFloor, LayoutsMatchBruteForce) {
  Scenario plane = paper_defaults();
  plane.geometry.dims = 2;
  plane.geometry.y_min = 0.0;
  plane.geometry.y_max = 300.0;
  plane.users.hotspots = {{90, 150, HotspotShape::uniform, 60, 0.5},
                          {230, 150, HotspotShape::gaussian, 10, 0.5}};
  expect_matches_brute_force(plane, 5.0, 10.0, "two hotspots");
  Scenario wide = paper_defaults();
  wide.channel.scenario = ChannelScenario::rma_av;
  wide.geometry.altitude = 30.0;
  wide.geometry.x_max = 2000.0;
  wide.users.hotspots = {{1000, 0, HotspotShape::gaussian, 200, 1.0}};
  expect_matches_brute_force(wide, 2.0, 8.0, "wide gaussian");
}

// The floor lies below the user-averaged R-bar's best: a UAV above its own user does better.
TEST(EnergyFloor, BoundsTheUserAveragedRate) {
  const Scenario s = paper_defaults();
  const UserAveragedRate rbar(s);
  const EnergyFloor f = energy_floor(s);
  for (double x = 0.0; x <= 300.0; x += 1.0) EXPECT_LT(rbar.at(x), f.rate_best) << x;
}

// The ceiling and its delta-method CI against the CI bounds mapped through 1 - F / E.
TEST(EnergyFloor, SavingCeiling) {
  const double floor = 5.829e-8, base = 5.938e-8, ci = 0.01e-8;
  const SavingCeiling c = saving_ceiling(floor, base, ci);
  EXPECT_NEAR(c.value, 1.0 - floor / base, 1e-15);
  EXPECT_NEAR(c.value, 0.0184, 1e-4);
  const double lo = 1.0 - floor / (base - ci), hi = 1.0 - floor / (base + ci);
  EXPECT_NEAR(c.ci95, 0.5 * (hi - lo), 1e-3 * c.ci95);
  EXPECT_TRUE(std::isnan(saving_ceiling(floor, 0.0, ci).value));
  EXPECT_TRUE(std::isnan(saving_ceiling(floor, NAN, ci).value));
}

}  // namespace mfswarm
