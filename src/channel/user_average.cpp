// The expected rate averaged over the ground users' layout (docs/model.md section 4).
//
// R-bar(z) = sum_k share_k E_{u ~ p_k}[E[R](|z - u|)] + sum_c w_c E[R](|z - c|): hotspots k of
// density p_k, and the cells c of a user map (weights w_c, one term per cell at its centre).
// Line: a uniform segment [c - e/2, c + e/2] by Gauss–Legendre nodes u_i; a Gaussian truncated at
// c -/+ 4 std by the same nodes on that interval, weighted by the Gaussian density. The
// integrand is smooth in u (d3D = sqrt((z-u)^2 + dh^2) with dh > 0), up to the kink of P_LOS at
// d2D = d1, so the rule converges spectrally where the kink does not bind.
// Plane: polar coordinates about the hotspot's centre, r = rho s. A uniform disc of radius rho
// has radial density 2 s ds: Gauss–Legendre in s with weight s; a Gaussian truncated at
// rho = 4 std has s e^(-(rho s)^2 / (2 std^2)) ds. The angle takes the midpoint rule, spectral
// for the smooth periodic integrand, with 2n angles; measured from the direction of the UAV
// (distance q from the centre), d2D^2 = q^2 + r^2 - 2 q r cos(theta) is even in theta, so the n
// angles in (0, pi) carry twice the weight.
#include <algorithm>
#include <cmath>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/channel/special.hpp"
#include "mfswarm/core/units.hpp"

namespace mfswarm {
namespace {

constexpr int kMapTableIntervals = 8192;  // E[R] table of the plane map, over [0, max d2D] [-]

}  // namespace

UserAveragedRate::UserAveragedRate(const Scenario& s)
    : params_(ChannelParams::from(s)), dims_(s.geometry.dims >= 2 ? 2 : 1) {
  const Geometry& g = s.geometry;
  const QuadratureRule q = gauss_legendre_unit(s.channel.user_nodes);
  for (const Hotspot& h : user_hotspots(s.users)) {
    Part part{h, static_cast<int>(w_.size()), 0};
    const bool gauss = h.shape == HotspotShape::gaussian;
    if (dims_ == 1) {
      // Uniform: weights w_i; Gaussian: nodes on c -/+ 4 std, weights w_i phi(t_i) normalised.
      const double width = gauss ? 2.0 * kGaussianCut * h.size : h.size;
      double total = 0.0;
      for (int i = 0; i < q.n; ++i) {
        const double t = 2.0 * kGaussianCut * (q.x[i] - 0.5);  // [std]
        total += gauss ? q.w[i] * std::exp(-0.5 * t * t) : q.w[i];
      }
      for (int i = 0; i < q.n; ++i) {
        const double t = 2.0 * kGaussianCut * (q.x[i] - 0.5);
        pos_.push_back(h.center_x + width * (q.x[i] - 0.5));
        cos_.push_back(1.0);
        w_.push_back(gauss ? h.share * (q.w[i] * std::exp(-0.5 * t * t) / total)
                           : q.w[i] * h.share);
      }
    } else {
      const double rho = gauss ? kGaussianCut * h.size : 0.5 * h.size;
      // Uniform: sum_i w_i s_i = 1/2 for the exact rule, so the weights 2 w_i s_i / n sum to 1.
      double total = 0.0;
      for (int i = 0; i < q.n; ++i)
        total += q.w[i] * q.x[i] * std::exp(-0.5 * kGaussianCut * kGaussianCut * q.x[i] * q.x[i]);
      for (int i = 0; i < q.n; ++i) {
        const double radial =
            gauss ? q.w[i] * q.x[i] *
                        std::exp(-0.5 * kGaussianCut * kGaussianCut * q.x[i] * q.x[i]) / total
                  : 2.0 * q.w[i] * q.x[i];
        for (int k = 0; k < q.n; ++k) {
          pos_.push_back(rho * q.x[i]);
          cos_.push_back(std::cos(kPi * (k + 0.5) / q.n));
          w_.push_back(radial / q.n);
        }
      }
    }
    part.end = static_cast<int>(w_.size());
    parts_.push_back(part);
  }

  // The map: one node per cell with users, at the cell's centre.
  const UserMap& m = s.users.map;
  if (m.file.empty()) return;
  const int nx = dims_ == 1 ? m.rows : m.cols, ny = dims_ == 1 ? 1 : m.rows;
  const double cx = (g.x_max - g.x_min) / nx, cy = dims_ == 1 ? 0.0 : (g.y_max - g.y_min) / ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double w = m.weight[static_cast<std::size_t>(j) * nx + i];
      if (w == 0.0) continue;
      map_x_.push_back(g.x_min + (i + 0.5) * cx);
      map_y_.push_back(dims_ == 1 ? 0.0 : g.y_min + (j + 0.5) * cy);
      map_w_.push_back(w);
    }
  if (dims_ == 1) return;
  // Linear interpolation errs by <= step^2 / 8 max|E[R]''|, with E[R] varying on the scale of
  // the height difference: ~1e-7 relative at the table's step (max d2D / 8192).
  map_step_ = std::max(max_d2d(s), 1.0) / kMapTableIntervals;
  map_table_.resize(kMapTableIntervals + 2);
  for (int k = 0; k < kMapTableIntervals + 2; ++k)
    map_table_[k] = expected_rate(params_, k * map_step_);
}

double UserAveragedRate::tabulated_rate(double d2d) const {
  const double t = d2d / map_step_;
  const int k = std::min(static_cast<int>(t), kMapTableIntervals);
  const double f = t - k;
  return map_table_[k] + f * (map_table_[k + 1] - map_table_[k]);
}

double UserAveragedRate::hotspot_at_distance(int k, double q) const {
  double sum = 0.0;
  for (int i = parts_[k].begin; i < parts_[k].end; ++i) {
    const double r = pos_[i];
    const double d2 = q * q + r * r - 2.0 * q * r * cos_[i];
    sum += w_[i] * expected_rate(params_, std::sqrt(std::max(d2, 0.0)));
  }
  return sum;
}

double UserAveragedRate::map_at(double x, double y) const {
  double sum = 0.0;
  const int n = static_cast<int>(map_w_.size());
  for (int c = 0; c < n; ++c)
    sum += map_w_[c] * tabulated_rate(std::hypot(x - map_x_[c], y - map_y_[c]));
  return sum;
}

double UserAveragedRate::at(double x, double y) const {
  double sum = 0.0;
  if (dims_ == 1) {
    const int n = static_cast<int>(w_.size());
    for (int i = 0; i < n; ++i) sum += w_[i] * expected_rate(params_, std::abs(x - pos_[i]));
    const int cells = static_cast<int>(map_w_.size());
    for (int c = 0; c < cells; ++c)
      sum += map_w_[c] * expected_rate(params_, std::abs(x - map_x_[c]));
    return sum;
  }
  for (int k = 0; k < hotspots(); ++k) {
    const Hotspot& h = parts_[k].spot;
    sum += h.share * hotspot_at_distance(k, std::hypot(x - h.center_x, y - h.center_y));
  }
  if (has_map()) sum += map_at(x, y);
  return sum;
}

double UserAveragedRate::operator()(const double* z) const {
  return dims_ == 1 ? at(z[0]) : at(z[0], z[1]);
}

}  // namespace mfswarm
