// R_best and the energy-per-bit floor (docs/model.md section 13): the expected rate of one link
// over the horizontal distances a UAV can have to its own user, scanned and then refined.
#include "mfswarm/channel/energy_floor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mfswarm/channel/channel.hpp"

namespace mfswarm {
namespace {

constexpr int kMaxIntervals = 4096;  // scan nodes - 1 [-]
constexpr double kPerHeight = 32.0;  // nodes per (h - h_user) of d2D: E[R] varies on that scale
constexpr int kGoldenSteps = 60;     // golden-section steps: the bracket shrinks by 0.618^60

}  // namespace

EnergyFloor energy_floor(const Scenario& s) {
  const ChannelParams c = ChannelParams::from(s);
  // Every user lies inside the domain, so a UAV can be directly above its own (d2D = 0) and as
  // far as the farthest link of the layout.
  const double top = std::max(max_d2d(s), 0.0);
  const double dh = std::max(c.altitude - c.user_height, 1e-3);
  const int intervals =
      top > 0.0 ? std::clamp(static_cast<int>(std::ceil(top * kPerHeight / dh)), 1, kMaxIntervals)
                : 0;
  const double step = intervals > 0 ? top / intervals : 0.0;
  EnergyFloor f;
  f.rate_best = -std::numeric_limits<double>::infinity();
  int best = 0;
  for (int k = 0; k <= intervals; ++k) {
    const double r = expected_rate(c, k * step);
    if (r > f.rate_best) f.rate_best = r, best = k;
  }
  f.best_d2d = best * step;
  // Golden section between the neighbours of the best node (a local refinement of the scan).
  if (intervals > 0) {
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = std::max(0.0, (best - 1) * step), b = std::min(top, (best + 1) * step);
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = expected_rate(c, x1), f2 = expected_rate(c, x2);
    for (int i = 0; i < kGoldenSteps; ++i) {
      if (f1 >= f2) {
        b = x2, x2 = x1, f2 = f1;
        x1 = b - g * (b - a), f1 = expected_rate(c, x1);
      } else {
        a = x1, x1 = x2, f1 = f2;
        x2 = a + g * (b - a), f2 = expected_rate(c, x2);
      }
    }
    for (const double x : {x1, x2, a, b}) {
      const double r = expected_rate(c, x);
      if (r > f.rate_best) f.rate_best = r, f.best_d2d = x;
    }
  }
  f.power_w = c.tx_power_w + s.costs.a_e;
  f.energy_floor = f.power_w / f.rate_best;
  return f;
}

SavingCeiling saving_ceiling(double energy_floor, double baseline, double baseline_ci95) {
  if (!(baseline > 0.0) || !std::isfinite(baseline)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  return {1.0 - energy_floor / baseline, energy_floor * baseline_ci95 / (baseline * baseline)};
}

}  // namespace mfswarm
