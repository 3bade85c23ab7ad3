// R_best and the energy-per-bit floor (docs/model.md section 13): the expected rate of one link
// over the horizontal distances a UAV can have to its own user, scanned and then refined.
#include "mfswarm/channel/energy_floor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mfswarm/airframe/flight_model.hpp"
#include "mfswarm/channel/channel.hpp"
#include "mfswarm/channel/orbit_rate.hpp"

namespace mfswarm {
namespace {

constexpr int kMaxIntervals = 4096;  // scan nodes - 1 [-]
constexpr double kPerHeight = 32.0;  // nodes per (h - h_user) of d2D: E[R] varies on that scale
constexpr int kGoldenSteps = 60;     // golden-section steps: the bracket shrinks by 0.618^60

struct Best {
  double rate = 0.0, d2d = 0.0;
};

// The largest rate(d2D) over [0, top]: a scan, then golden sections between the neighbours of
// the best node (a local refinement of the scan).
template <class Rate>
Best best_rate(const Rate& rate, double top, double dh) {
  const int intervals =
      top > 0.0 ? std::clamp(static_cast<int>(std::ceil(top * kPerHeight / dh)), 1, kMaxIntervals)
                : 0;
  const double step = intervals > 0 ? top / intervals : 0.0;
  Best f;
  f.rate = -std::numeric_limits<double>::infinity();
  int best = 0;
  for (int k = 0; k <= intervals; ++k) {
    const double r = rate(k * step);
    if (r > f.rate) f.rate = r, best = k;
  }
  f.d2d = best * step;
  if (intervals > 0) {
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = std::max(0.0, (best - 1) * step), b = std::min(top, (best + 1) * step);
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = rate(x1), f2 = rate(x2);
    for (int i = 0; i < kGoldenSteps; ++i) {
      if (f1 >= f2) {
        b = x2, x2 = x1, f2 = f1;
        x1 = b - g * (b - a), f1 = rate(x1);
      } else {
        a = x1, x1 = x2, f1 = f2;
        x2 = a + g * (b - a), f2 = rate(x2);
      }
    }
    for (const double x : {x1, x2, a, b}) {
      const double r = rate(x);
      if (r > f.rate) f.rate = r, f.d2d = x;
    }
  }
  return f;
}

}  // namespace

EnergyFloor energy_floor(const Scenario& s) {
  const ChannelParams c = ChannelParams::from(s);
  // Every user lies inside the domain, so a UAV can be directly above its own (d2D = 0) and as
  // far as the farthest link of the layout.
  const double top = std::max(max_d2d(s), 0.0);
  const double dh = std::max(c.altitude - c.user_height, 1e-3);
  const Best b = best_rate([&](double d) { return expected_rate(c, d); }, top, dh);
  EnergyFloor f;
  f.rate_best = b.rate;
  f.best_d2d = b.d2d;
  const double radio = c.tx_power_w + s.costs.a_e;
  if (s.airframe.model == AirframeModel::kinetic) {
    f.power_w = radio;
    f.energy_floor = f.power_w / f.rate_best;
    f.hover_floor = f.energy_floor;
    return f;
  }
  const FlightModel fm(s.airframe, s.costs.a_m);
  f.power_w = radio + fm.least_power();
  f.energy_floor = f.power_w / f.rate_best;
  f.hover_floor = (radio + fm.hover_power()) / f.rate_best;
  if (fm.loiter().active()) {
    const OrbitRate orbit(c, fm.loiter().radius, top);
    f.loiter_rate_best = best_rate([&](double d) { return orbit.at(d); }, top, dh).rate;
    f.loiter_floor = (radio + fm.loiter().power) / f.loiter_rate_best;
  }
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
