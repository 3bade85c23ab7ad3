// The drift baseline's ceiling (study/drift_ceiling.hpp) and its map over a sweep
// (study/ceiling_map.hpp): a hovering swarm above a point-like hotspot has no ceiling left, the
// quadrature equals a brute-force sum over every sample with twice the nodes, the OU wind
// spreads the swarm as its closed form says, and the map keeps cells outside a channel model.
#include <gtest/gtest.h>

#include <cmath>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/study/ceiling_map.hpp"
#include "mfswarm/study/drift_ceiling.hpp"

namespace mfswarm::study {
namespace {

Scenario low_wide() {  // UMa-AV at 25 m, 20 MHz per UAV: E[R] falls steeply with distance
  return apply_overrides(paper_defaults(),
                         {"channel.scenario=uma_av", "geometry.altitude=25",
                          "channel.bandwidth_mode=per_uav", "channel.bandwidth_per_uav_hz=2e7"});
}

}  // namespace

TEST(DriftCeiling, HoveringAboveAPointHotspotLeavesNoCeiling) {
  // No wind, no noise, a 1 mm hotspot right under a 1 mm swarm: every UAV expects R_best.
  const Scenario s =
      apply_overrides(low_wide(), {"wind.mean_x=0", "wind.eta=0", "initial.mean_x=150",
                                   "initial.std=0.001", "users.extent=0.001"});
  const DriftCeiling d = drift_ceiling(s);
  EXPECT_NEAR(d.rate_drift / d.floor.rate_best, 1.0, 1e-9);
  EXPECT_NEAR(d.saving_ceiling, 0.0, 1e-9);
  EXPECT_EQ(d.mass_outside, 0.0);
}

TEST(DriftCeiling, EqualsABruteForceSumOverEverySample) {
  // The shipped rule (24 nodes, 200 times, linear between them) against 48 nodes at every one of
  // the 800 samples, on the line and, shortened, in the plane.
  for (const Scenario& s : {low_wide(), apply_overrides(low_wide(), {"geometry.dims=2", "mfg.dx=2",
                                                                     "time.horizon=10"})}) {
    const DriftCeiling fast = drift_ceiling(s);
    const int samples = static_cast<int>(std::lround(s.horizon / s.sim.dt));
    const DriftCeiling brute = drift_ceiling(s, 48, samples);
    // Linear in t between 200 times errs by ~1e-6 here; ceilings are reported to 1e-4.
    const double tol = 5e-6;
    EXPECT_NEAR(fast.energy_drift / brute.energy_drift, 1.0, tol) << s.geometry.dims;
    EXPECT_NEAR(fast.rate_drift / brute.rate_drift, 1.0, tol) << s.geometry.dims;
    EXPECT_NEAR(fast.saving_ceiling, brute.saving_ceiling, tol) << s.geometry.dims;
    EXPECT_GT(fast.saving_ceiling, 0.05);  // the swarm starts 60 m from the users
  }
}

TEST(DriftCeiling, TheStartEqualsTheUserAverageOverTheInitialGaussian) {
  // <R-bar>_0 against a midpoint sum of R-bar over the initial N(210, 30) on 0.01 m cells.
  const Scenario s = low_wide();
  const UserAveragedRate rbar(s);
  double sum = 0.0;
  const double mu = s.initial.mean_x, sd = s.initial.std, h = 0.01;
  for (double x = mu - 10 * sd + h / 2; x < mu + 10 * sd; x += h)
    sum += rbar.at(x) * std::exp(-0.5 * (x - mu) * (x - mu) / (sd * sd)) * h /
           (sd * std::sqrt(2.0 * M_PI));
  EXPECT_NEAR(drift_ceiling(s).rate_start / sum, 1.0, 1e-8);  // the sum's own error ~4e-9
}

TEST(DriftCeiling, OuWindSpreadsAsItsClosedFormSays) {
  // Over t >> 1/theta the OU position variance grows like (sigma_u / theta)^2 t, as the brownian
  // eta^2 t with eta = sigma_u / theta, less sigma_u^2 / theta^3: the brownian drift with that
  // variance taken off gives the same <R-bar>_T. Started where R-bar is curved, so the spread
  // matters.
  const Scenario ou = apply_overrides(
      low_wide(), {"wind.model=ou", "wind.theta=2", "wind.sigma_u=2", "wind.mean_x=0",
                   "initial.mean_x=150", "time.horizon=40", "sim.dt=0.05"});
  // (sigma_u / theta)^2 = 1 m^2/s; offset sigma_u^2 / theta^3 = 0.5 m^2.
  const Scenario bm =
      apply_overrides(low_wide(), {"wind.model=brownian", "wind.eta=1", "wind.mean_x=0",
                                   "initial.mean_x=150", "time.horizon=40", "sim.dt=0.05"});
  const DriftCeiling a = drift_ceiling(ou, 24, 800), b = drift_ceiling(bm, 24, 800);
  EXPECT_LT(a.rate_drift, a.rate_start);  // spreading away from the users costs rate
  // The OU swarm is the brownian one 0.5 m^2 narrower at late times: its rate slightly higher.
  EXPECT_GT(a.rate_drift, b.rate_drift);
  EXPECT_NEAR(a.rate_drift / b.rate_drift, 1.0, 2e-3);
  const Scenario narrower = apply_overrides(
      bm, {"initial.std=" + std::to_string(std::sqrt(ou.initial.std * ou.initial.std - 0.5))});
  // Brownian from a start 0.5 m^2 narrower has the OU variance at every t >> 1/theta.
  const DriftCeiling c = drift_ceiling(narrower, 24, 800);
  EXPECT_NEAR(a.rate_drift / c.rate_drift, 1.0, 5e-4);
}

TEST(CeilingMap, KeepsCellsOutsideTheirChannelModelAndRefusesBadValues) {
  SweepSpec spec;
  spec.grid = {{"channel.scenario", {"umi_av", "rma_av"}}, {"geometry.altitude", {"12", "50"}}};
  spec.variants = {{"disc", {}, {}, {}}};
  const std::vector<CeilingCell> cells = ceiling_map(spec, paper_defaults());
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_NE(cells[0].problem.find("UMi-AV model's range"), std::string::npos) << cells[0].problem;
  EXPECT_EQ(cells[0].ceiling.energy_drift, 0.0);
  for (int i : {1, 2, 3}) {
    EXPECT_EQ(cells[i].problem, "") << i;
    EXPECT_GT(cells[i].ceiling.saving_ceiling, 0.0) << i;
    EXPECT_LT(cells[i].ceiling.saving_ceiling, 1.0) << i;
  }
  EXPECT_EQ(cells[2].point.name, "002_disc_channel.scenario=rma_av,geometry.altitude=12");
  // A value that is wrong, not out of range, is still an error.
  spec.grid[0].values = {"umi"};
  EXPECT_THROW(ceiling_map(spec, paper_defaults()), InputError);
  spec.grid[0].values = {"umi_av"};
  spec.grid[1].values = {"-5"};
  EXPECT_THROW(ceiling_map(spec, paper_defaults()), InputError);
}

TEST(CeilingMap, ADensityLeavingTheDomainIsReported) {
  SweepSpec spec;
  spec.key = "time.horizon";
  spec.values = {"40", "80"};  // 210 - 3 * 80 = -30: beyond x_min = 0
  spec.variants = {{"disc", {}, {}, {}}};
  const std::vector<CeilingCell> cells = ceiling_map(spec, paper_defaults());
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[0].problem, "");
  EXPECT_LT(cells[0].ceiling.mass_outside, 1e-9);
  EXPECT_NE(cells[1].problem.find("leaves the domain"), std::string::npos) << cells[1].problem;
}

}  // namespace mfswarm::study
