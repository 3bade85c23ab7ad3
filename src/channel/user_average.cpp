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
#include <cstdio>
#include <string>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/channel/orbit_rate.hpp"
#include "mfswarm/channel/special.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/core/units.hpp"

namespace mfswarm {
namespace {

// E[R] table over [0, max d2D] for the plane map and for hotspots split into panels [-].
constexpr int kTableIntervals = 1 << 16;
// User nodes of one hotspot: the plane solve evaluates them once per distinct distance of its
// cells (about 1e4 at dx = 1 m on 300 m), so 2^18 nodes cost seconds [-].
constexpr double kMaxNodes = 1 << 18;

// A layout whose supports are wide against the height would need more nodes than memory allows.
void check_node_count(double nodes, double dh) {
  if (nodes <= kMaxNodes) return;
  char text[320];
  std::snprintf(text, sizeof text,
                "the layout needs %.0f quadrature nodes for one hotspot, more than %.0f (its "
                "support is wide against the %g m height above the users); use smaller hotspots, "
                "fewer channel.user_nodes or a users.map",
                nodes, kMaxNodes, dh);
  throw InputError("users.hotspots", text);
}

}  // namespace

UserAveragedRate::UserAveragedRate(const Scenario& s)
    : params_(ChannelParams::from(s)), dims_(s.geometry.dims >= 2 ? 2 : 1) {
  const Geometry& g = s.geometry;
  const QuadratureRule q = gauss_legendre_unit(s.channel.user_nodes);
  // E[R] varies on the scale of the height difference dh: a support wider than dh is split into
  // panels of at most dh, each with the rule's n nodes (and in the plane the angles grow with the
  // circumference, so that neighbouring nodes stay within dh). The paper's layouts need one panel.
  const double dh = params_.altitude - params_.user_height;
  bool tabulate = false;
  for (const Hotspot& h : user_hotspots(s.users)) {
    Part part{h, static_cast<int>(w_.size()), 0};
    const bool gauss = h.shape == HotspotShape::gaussian;
    if (dims_ == 1) {
      // Uniform: weights w_i; Gaussian: nodes on c -/+ 4 std, weights w_i phi(t_i) normalised.
      const double width = 2.0 * hotspot_radius(h);
      const int panels = std::max(1, static_cast<int>(std::ceil(width / dh - 1e-9)));
      check_node_count(static_cast<double>(panels) * q.n, dh);
      double total = 0.0;
      for (int p = 0; p < panels; ++p)
        for (int i = 0; i < q.n; ++i) {
          const double t = 2.0 * kGaussianCut * ((p + q.x[i]) / panels - 0.5);  // [std]
          total += gauss ? q.w[i] / panels * std::exp(-0.5 * t * t) : q.w[i] / panels;
        }
      for (int p = 0; p < panels; ++p)
        for (int i = 0; i < q.n; ++i) {
          const double u = (p + q.x[i]) / panels, w = q.w[i] / panels;  // on the unit support
          const double t = 2.0 * kGaussianCut * (u - 0.5);
          pos_.push_back(h.center_x + width * (u - 0.5));
          cos_.push_back(1.0);
          w_.push_back(gauss ? h.share * (w * std::exp(-0.5 * t * t) / total) : w * h.share);
        }
    } else {
      const double rho = hotspot_radius(h);
      const int panels = std::max(1, static_cast<int>(std::ceil(rho / dh - 1e-9)));
      const int angles = q.n * std::max(1, static_cast<int>(std::ceil(kPi * rho / (dh * q.n))));
      check_node_count(static_cast<double>(panels) * q.n * angles, dh);
      // Uniform: sum w_i s_i = 1/2 for the exact rule, so the weights 2 w_i s_i / n sum to 1.
      const double c2 = 0.5 * kGaussianCut * kGaussianCut;
      double total = 0.0;
      for (int p = 0; p < panels; ++p)
        for (int i = 0; i < q.n; ++i) {
          const double r = (p + q.x[i]) / panels;
          total += q.w[i] / panels * r * std::exp(-c2 * r * r);
        }
      for (int p = 0; p < panels; ++p)
        for (int i = 0; i < q.n; ++i) {
          const double r = (p + q.x[i]) / panels, w = q.w[i] / panels;  // radius / rho, weight
          const double radial = gauss ? w * r * std::exp(-c2 * r * r) / total : 2.0 * w * r;
          for (int k = 0; k < angles; ++k) {
            pos_.push_back(rho * r);
            cos_.push_back(std::cos(kPi * (k + 0.5) / angles));
            w_.push_back(radial / angles);
          }
        }
    }
    part.end = static_cast<int>(w_.size());
    // More nodes than the one-panel rule: E[R] from the table (an exact evaluation per node
    // and grid cell would cost minutes for a kilometre-wide hotspot at low altitude).
    part.tabulated = part.end - part.begin > (dims_ == 1 ? q.n : q.n * q.n);
    tabulate = tabulate || part.tabulated;
    parts_.push_back(part);
  }

  // The map: one node per cell with users, at the cell's centre.
  const UserMap& m = s.users.map;
  if (!m.file.empty()) {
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
    tabulate = tabulate || dims_ == 2;
  }
  if (s.airframe.model == AirframeModel::rotary_wing && s.airframe.loiter_radius > 0.0)
    orbit_ = std::make_unique<OrbitRate>(params_, s.airframe.loiter_radius, max_d2d(s));
  if (!tabulate || orbit_) return;
  // Linear interpolation errs by <= step^2 / 8 max|E[R]''|, and E[R] varies on the scale of dh:
  // about (step / dh)^2 / 8 relative, 1e-8 for a 2 km line at 30 m.
  table_step_ = std::max(max_d2d(s), 1.0) / kTableIntervals;
  table_.resize(kTableIntervals + 2);
  for (int k = 0; k < kTableIntervals + 2; ++k) table_[k] = expected_rate(params_, k * table_step_);
}

UserAveragedRate::~UserAveragedRate() = default;
UserAveragedRate::UserAveragedRate(UserAveragedRate&&) noexcept = default;

double UserAveragedRate::link(double d2d, bool tabulated) const {
  if (orbit_) return orbit_->at(d2d);
  return tabulated ? tabulated_rate(d2d) : expected_rate(params_, d2d);
}

double UserAveragedRate::tabulated_rate(double d2d) const {
  const double t = d2d / table_step_;
  const int k = std::min(static_cast<int>(t), kTableIntervals);
  const double f = t - k;
  return table_[k] + f * (table_[k + 1] - table_[k]);
}

double UserAveragedRate::hotspot_at_distance(int k, double q) const {
  double sum = 0.0;
  const Part& part = parts_[k];
  for (int i = part.begin; i < part.end; ++i) {
    const double r = pos_[i];
    const double d = std::sqrt(std::max(q * q + r * r - 2.0 * q * r * cos_[i], 0.0));
    sum += w_[i] * link(d, part.tabulated);
  }
  return sum;
}

double UserAveragedRate::hotspot_on_line(int k, double x) const {
  double sum = 0.0;
  const Part& part = parts_[k];
  for (int i = part.begin; i < part.end; ++i)
    sum += w_[i] * link(std::abs(x - pos_[i]), part.tabulated);
  return sum / part.spot.share;  // the line's weights carry the share
}

double UserAveragedRate::map_at(double x, double y) const {
  double sum = 0.0;
  const int n = static_cast<int>(map_w_.size());
  for (int c = 0; c < n; ++c)
    sum += map_w_[c] * link(std::hypot(x - map_x_[c], y - map_y_[c]), true);
  return sum;
}

double UserAveragedRate::at(double x, double y) const {
  double sum = 0.0;
  if (dims_ == 1) {
    for (const Part& part : parts_)
      for (int i = part.begin; i < part.end; ++i) {
        const double d = std::abs(x - pos_[i]);
        sum += w_[i] * link(d, part.tabulated);
      }
    const int cells = static_cast<int>(map_w_.size());
    for (int c = 0; c < cells; ++c) sum += map_w_[c] * link(std::abs(x - map_x_[c]), false);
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
