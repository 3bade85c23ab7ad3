// The expected rate averaged over the ground users' distribution.
//
// Line: users ~ U[c - e/2, c + e/2], R-bar(z) = sum_i w_i E[R](|z - u_i|), u_i the Gauss–Legendre
// nodes of the segment. The integrand is smooth in u (d3D = sqrt((z-u)^2 + dh^2) with dh > 0), up
// to the kink of P_LOS at d2D = d1 >= 18 m, which does not bind in the paper's scenario (there
// d2D <= 180 m < d1 = 295 m), so the rule converges spectrally.
// Plane: users uniform on the disc of radius rho = e/2 about c. In polar coordinates about c the
// density is 2 s ds dtheta / (2 pi) with r = rho s: Gauss–Legendre in s with weight s, and the
// midpoint (trapezoid) rule in theta, spectral for the smooth periodic integrand, with 2n angles.
// With the angle measured from the direction of the UAV (distance q = |z - c| from the centre),
// d2D^2 = q^2 + r^2 - 2 q r cos(theta) is even in theta, so the n angles in (0, pi) carry twice
// the weight.
#include <algorithm>
#include <cmath>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/channel/special.hpp"
#include "mfswarm/core/units.hpp"

namespace mfswarm {

UserAveragedRate::UserAveragedRate(const Scenario& s)
    : params_(ChannelParams::from(s)),
      dims_(s.geometry.dims >= 2 ? 2 : 1),
      cx_(s.users.center_x),
      cy_(s.users.center_y) {
  const Users& u = s.users;
  const QuadratureRule q = gauss_legendre_unit(s.channel.user_nodes);
  if (dims_ == 1) {
    for (int i = 0; i < q.n; ++i) {
      pos_.push_back(u.center_x + u.extent * (q.x[i] - 0.5));
      cos_.push_back(1.0);
      w_.push_back(q.w[i]);
    }
    return;
  }
  const double rho = 0.5 * u.extent;
  // sum_i w_i s_i = 1/2 for the exact rule, so the weights 2 w_i s_i / n sum to 1.
  for (int i = 0; i < q.n; ++i) {
    for (int k = 0; k < q.n; ++k) {
      pos_.push_back(rho * q.x[i]);
      cos_.push_back(std::cos(kPi * (k + 0.5) / q.n));
      w_.push_back(2.0 * q.w[i] * q.x[i] / q.n);
    }
  }
}

double UserAveragedRate::at(double x, double y) const {
  const int n = static_cast<int>(w_.size());
  double sum = 0.0;
  if (dims_ == 1) {
    for (int i = 0; i < n; ++i) sum += w_[i] * expected_rate(params_, std::abs(x - pos_[i]));
    return sum;
  }
  return at_distance(std::hypot(x - cx_, y - cy_));
}

double UserAveragedRate::at_distance(double q) const {
  const int n = static_cast<int>(w_.size());
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = pos_[i];
    const double d2 = q * q + r * r - 2.0 * q * r * cos_[i];
    sum += w_[i] * expected_rate(params_, std::sqrt(std::max(d2, 0.0)));
  }
  return sum;
}

double UserAveragedRate::operator()(const double* z) const {
  return dims_ == 1 ? at(z[0]) : at(z[0], z[1]);
}

}  // namespace mfswarm
