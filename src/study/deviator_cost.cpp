#include "mfswarm/study/deviator_cost.hpp"

#include <cmath>
#include <type_traits>

#include "mfswarm/core/units.hpp"
#include "mfswarm/mfg/grid.hpp"

namespace mfswarm::study {

DeviatorCost::DeviatorCost(const Scenario& s, const PolicyTable& table, int n) {
  const Costs& k = s.costs;
  const double power = dbm_to_watt(s.channel.tx_power_dbm) + k.a_e;  // [W]
  energy_ = table.w_e * power * k.rate_unit;
  kinetic_ = table.w_e * k.a_m * k.rate_unit;
  if (s.airframe.model != AirframeModel::kinetic) {
    flight_ = std::make_shared<FlightModel>(s.airframe, k.a_m);
    move_ = table.w_e * k.rate_unit;
  }
  w_f_ = k.w_f;
  plane_ = s.geometry.dims == 2;
  gust_ = gust_coupling(s);  // as the solver prices it
  w_c_ = k.congestion == Congestion::collision ? k.w_c : 0.0;
  inv_gamma_ = 1.0 / s.mfg.gamma;
  beta_ = s.mfg.beta;
  inv_two_width2_ = 0.5 / (k.collision_width * k.collision_width);
  inv_n_ = 1.0 / n;
}

double DeviatorCost::inverse_kernel(double r2) const {
  const double e = inv_gamma_ + r2;
  return beta_ == 0.5 ? 1.0 / std::sqrt(e) : beta_ == 1.0 ? 1.0 / e : std::pow(e, -beta_);
}

double DeviatorCost::own(const DeviatorPoint& p) const {
  if (flight_) {
    const PowerCurve& c = flight_->curve();
    return (energy_ + move_ * (c.at_rest() + c.delta(std::hypot(p.ax, p.ay)).p)) / p.rate;
  }
  return (energy_ + 0.5 * kinetic_ * (p.ax * p.ax + p.ay * p.ay)) / p.rate;
}

double DeviatorCost::at(const DeviatorPoint& p, const SwarmState& sw, int self) const {
  double flock = 0.0, pairs = 0.0;
  for (int j = 0; j < sw.n; ++j) {
    if (j == self) continue;
    const double dx = sw.x[j] - p.x, dy = plane_ ? sw.y[j] - p.y : 0.0;
    const double r2 = dx * dx + dy * dy;
    const double ux = sw.vx[j] - p.ax, uy = plane_ ? sw.vy[j] - p.ay : 0.0;
    flock += (w_f_ * (ux * ux + uy * uy) + gust_) * inverse_kernel(r2);
    if (w_c_ != 0.0) pairs += std::exp(-r2 * inv_two_width2_);
  }
  return own(p) + inv_n_ * (flock + w_c_ * pairs);
}

// The pairs j in [j0, j1) of both copies: straight-line code per pair (the kernel's branch and the
// line's zero y hoisted into the template), summed in kLanes interleaved partial sums so that the
// compiler can vectorise the loop (one running sum cannot be reordered); the sums do not depend
// on threads.
template <bool Plane, bool HalfBeta, bool Collision>
void DeviatorCost::pass(const DeviatorPoint p[2], const SwarmState& sw, int j0, int j1,
                        double flock[2], double pairs[2]) const {
  constexpr int kLanes = 4;
  const double* x = sw.x.data();
  const double* y = sw.y.data();
  const double* vx = sw.vx.data();
  const double* vy = sw.vy.data();
  for (int c = 0; c < 2; ++c) {
    const double px = p[c].x, py = p[c].y, ax = p[c].ax, ay = p[c].ay;
    double f[kLanes] = {}, q[kLanes] = {};
    auto pair = [&](int j, int lane) {
      const double dx = x[j] - px, dy = Plane ? y[j] - py : 0.0;
      const double r2 = dx * dx + dy * dy;
      const double ux = vx[j] - ax, uy = Plane ? vy[j] - ay : 0.0;
      const double e = inv_gamma_ + r2;
      const double ik = HalfBeta ? 1.0 / std::sqrt(e) : std::pow(e, -beta_);
      f[lane] += (w_f_ * (ux * ux + uy * uy) + gust_) * ik;
      if (Collision) q[lane] += std::exp(-r2 * inv_two_width2_);
    };
    int j = j0;
    for (; j + kLanes <= j1; j += kLanes)
      for (int l = 0; l < kLanes; ++l) pair(j + l, l);
    for (; j < j1; ++j) pair(j, 0);
    flock[c] += (f[0] + f[1]) + (f[2] + f[3]);
    pairs[c] += (q[0] + q[1]) + (q[2] + q[3]);
  }
}

void DeviatorCost::both(const DeviatorPoint p[2], const SwarmState& sw, int self,
                        double out[2]) const {
  double flock[2] = {0.0, 0.0}, pairs[2] = {0.0, 0.0};
  auto run = [&](auto plane, auto half, auto collision) {
    pass<decltype(plane)::value, decltype(half)::value, decltype(collision)::value>(p, sw, 0, self,
                                                                                    flock, pairs);
    pass<decltype(plane)::value, decltype(half)::value, decltype(collision)::value>(
        p, sw, self + 1, sw.n, flock, pairs);
  };
  using T = std::true_type;
  using F = std::false_type;
  const bool half = beta_ == 0.5, collision = w_c_ != 0.0;
  if (plane_) {
    if (half)
      collision ? run(T{}, T{}, T{}) : run(T{}, T{}, F{});
    else
      collision ? run(T{}, F{}, T{}) : run(T{}, F{}, F{});
  } else {
    if (half)
      collision ? run(F{}, T{}, T{}) : run(F{}, T{}, F{});
    else
      collision ? run(F{}, F{}, T{}) : run(F{}, F{}, F{});
  }
  for (int c = 0; c < 2; ++c) out[c] = own(p[c]) + inv_n_ * (flock[c] + w_c_ * pairs[c]);
}

}  // namespace mfswarm::study
