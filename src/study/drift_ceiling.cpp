// The drift baseline's energy per bit and saving ceiling (drift_ceiling.hpp).
#include "mfswarm/study/drift_ceiling.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "mfswarm/airframe/flight_model.hpp"
#include "mfswarm/channel/channel.hpp"
#include "mfswarm/channel/special.hpp"
#include "mfswarm/core/units.hpp"

namespace mfswarm::study {
namespace {

// Share of N(mean, std^2) outside [lo, hi] [-].
double outside(double mean, double std, double lo, double hi) {
  const double r = 1.0 / (std * std::sqrt(2.0));
  return 0.5 * std::erfc((mean - lo) * r) + 0.5 * std::erfc((hi - mean) * r);
}

// R-bar in the plane from a table per hotspot: a hotspot's own average depends only on the
// distance q from its centre (UserAveragedRate::hotspot_at_distance), so it is tabulated once on
// kPlaneNodes + 1 distances up to the farthest the density reaches (linear between them: relative
// error ~ (step / h)^2 / 8 < 1e-7 here) instead of hundreds of link averages per evaluation.
class PlaneRate {
 public:
  PlaneRate(const UserAveragedRate& rbar, double reach) : rbar_(rbar) {
    for (int k = 0; k < rbar.hotspots(); ++k) {
      const Hotspot& h = rbar.hotspot(k);
      Table t{h.center_x, h.center_y, h.share, reach / kPlaneNodes, {}};
      for (int j = 0; j <= kPlaneNodes; ++j)
        t.rate.push_back(rbar.hotspot_at_distance(k, j * t.step));
      tables_.push_back(std::move(t));
    }
  }
  double at(double x, double y) const {
    double r = rbar_.has_map() ? rbar_.map_at(x, y) : 0.0;
    for (const Table& t : tables_) {
      const double u = std::hypot(x - t.cx, y - t.cy) / t.step;
      const int j = std::min(static_cast<int>(u), kPlaneNodes - 1);
      const double f = std::min(u - j, 1.0);
      r += t.share * ((1.0 - f) * t.rate[j] + f * t.rate[j + 1]);
    }
    return r;
  }

 private:
  static constexpr int kPlaneNodes = 4096;
  struct Table {
    double cx, cy, share, step;
    std::vector<double> rate;  // [bit/s]
  };
  const UserAveragedRate& rbar_;
  std::vector<Table> tables_;
};

}  // namespace

double wind_variance(const Wind& w, double t) {
  if (w.model == WindModel::brownian) return w.eta * w.eta * t;
  const double a = w.theta * t;
  const double tail = a < 1e-4 ? a * a / 2.0 - a * a * a / 6.0 : a + std::expm1(-a);
  return w.sigma_u * w.sigma_u / (w.theta * w.theta * w.theta) * tail;
}

DriftCeiling drift_ceiling(const Scenario& s, int nodes, int time_nodes) {
  DriftCeiling d;
  d.floor = energy_floor(s);
  const UserAveragedRate rbar(s);
  const QuadratureRule q = gauss_hermite_normal(nodes);
  const bool plane = s.geometry.dims == 2;
  const double horizon = s.horizon;
  const int samples = static_cast<int>(std::lround(horizon / s.sim.dt));  // t_k, k = 0..samples
  const int m = std::max(1, std::min(time_nodes, samples));
  std::unique_ptr<PlaneRate> plane_rate;
  if (plane) {  // the farthest a node gets from any hotspot centre, over every time
    const double top = std::sqrt(s.initial.std * s.initial.std + wind_variance(s.wind, horizon));
    const double spread = (q.x[q.n - 1] + 1.0) * top * std::sqrt(2.0);
    double reach = 0.0;
    for (int k = 0; k < rbar.hotspots(); ++k)
      for (const double t : {0.0, horizon}) {
        const Hotspot& h = rbar.hotspot(k);
        reach = std::max(reach, std::hypot(s.initial.mean_x + s.wind.mean_x * t - h.center_x,
                                           s.initial.mean_y + s.wind.mean_y * t - h.center_y));
      }
    plane_rate = std::make_unique<PlaneRate>(rbar, reach + spread);
  }
  std::vector<double> g(static_cast<std::size_t>(m) + 1);  // <R-bar> at t_j = j T / m [bit/s]
  for (int j = 0; j <= m; ++j) {
    const double t = horizon * j / m;
    const double std = std::sqrt(s.initial.std * s.initial.std + wind_variance(s.wind, t));
    const double mx = s.initial.mean_x + s.wind.mean_x * t;
    const double my = s.initial.mean_y + s.wind.mean_y * t;
    double sum = 0.0;
    for (int a = 0; a < q.n; ++a) {
      const double x = mx + std * q.x[a];
      if (!plane) {
        sum += q.w[a] * rbar.at(x);
        continue;
      }
      for (int b = 0; b < q.n; ++b) sum += q.w[a] * q.w[b] * plane_rate->at(x, my + std * q.x[b]);
    }
    g[static_cast<std::size_t>(j)] = sum;
    double out = outside(mx, std, s.geometry.x_min, s.geometry.x_max);
    if (plane)
      out = 1.0 - (1.0 - out) * (1.0 - outside(my, std, s.geometry.y_min, s.geometry.y_max));
    d.mass_outside = std::max(d.mass_outside, out);
  }
  // The samples' average of <R-bar>_t and of P / <R-bar>_t, <R-bar> linear between the nodes.
  // P is what a UAV flying no control pays: P_u + a_e, and a rotary airframe's holding power
  // (hovering, or its loiter; the loiter's rate is then the orbit average, in R-bar).
  const double power = dbm_to_watt(s.channel.tx_power_dbm) + s.costs.a_e +
                       FlightModel(s.airframe, s.costs.a_m).hold_power();
  double rate = 0.0, energy = 0.0;
  for (int k = 0; k <= samples; ++k) {
    const double u = static_cast<double>(k) * m / std::max(samples, 1);
    const int j = std::min(static_cast<int>(u), m - 1);
    const double f = u - j;
    const double r =
        (1.0 - f) * g[static_cast<std::size_t>(j)] + f * g[static_cast<std::size_t>(j) + 1];
    rate += r;
    energy += power / r;
  }
  d.rate_start = g.front();
  d.rate_drift = rate / (samples + 1);
  d.energy_drift = energy / (samples + 1);
  d.energy_drift_horizon = power / d.rate_drift;
  d.saving_ceiling = 1.0 - d.floor.energy_floor / d.energy_drift;
  return d;
}

}  // namespace mfswarm::study
