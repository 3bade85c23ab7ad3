#include "mfswarm/channel/orbit_rate.hpp"

#include <algorithm>
#include <cmath>

#include "mfswarm/core/units.hpp"

namespace mfswarm {
namespace {

constexpr int kIntervals = 1 << 15;  // table intervals over [0, top + r] [-]

template <class Rate>
double orbit_average(double d, double r, int nodes, const Rate& rate) {
  double sum = 0.0;
  for (int k = 0; k < nodes; ++k) {
    const double th = kPi * (k + 0.5) / nodes;
    sum += rate(std::sqrt(std::max(d * d + r * r + 2.0 * d * r * std::cos(th), 0.0)));
  }
  return sum / nodes;
}

}  // namespace

double orbit_expected_rate(const ChannelParams& c, double d2d, double radius, int nodes) {
  return orbit_average(d2d, radius, nodes, [&](double d) { return expected_rate(c, d); });
}

// E[R] linear between nodes errs by about (step / (h - h_user))^2 / 8 relative: 1e-9 for a 300 m
// domain at 300 m, 1e-6 for a 2 km one at 12 m.
OrbitRate::OrbitRate(const ChannelParams& c, double radius, double top) : radius_(radius) {
  const double reach = std::max(top, 1.0) + radius;
  const double h = reach / kIntervals;
  std::vector<double> rate(kIntervals + 2);
  for (int k = 0; k < kIntervals + 2; ++k) rate[k] = expected_rate(c, k * h);
  auto lookup = [&](double d) {
    const double t = d / h;
    const int k = std::min(static_cast<int>(t), kIntervals);
    return rate[k] + (t - k) * (rate[k + 1] - rate[k]);
  };
  step_ = std::max(top, 1.0) / kIntervals;
  table_.resize(kIntervals + 2);
  for (int k = 0; k < kIntervals + 2; ++k)
    table_[k] = orbit_average(k * step_, radius, kOrbitRateNodes, lookup);
}

double OrbitRate::at(double d2d) const {
  const double t = d2d / step_;
  const int last = static_cast<int>(table_.size()) - 2;
  const int k = std::min(static_cast<int>(t), last);
  return table_[k] + (t - k) * (table_[k + 1] - table_[k]);
}

}  // namespace mfswarm
