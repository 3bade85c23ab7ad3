#include "mfswarm/channel/type_rate.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "mfswarm/channel/orbit_rate.hpp"
#include "mfswarm/channel/special.hpp"
#include "mfswarm/core/units.hpp"

namespace mfswarm {
namespace {

constexpr int kTableIntervals = 1 << 16;  // E[R] on d2d, as UserAveragedRate's table [-]

// Gauss–Legendre nodes on [a, b] in panels no wider than `width`, as (position, weight).
std::vector<std::pair<double, double>> panels(const QuadratureRule& q, double a, double b,
                                              double width) {
  std::vector<std::pair<double, double>> out;
  if (!(b > a)) return out;
  const int np = std::max(1, static_cast<int>(std::ceil((b - a) / width - 1e-9)));
  const double h = (b - a) / np;
  for (int p = 0; p < np; ++p)
    for (int i = 0; i < q.n; ++i) out.emplace_back(a + (p + q.x[i]) * h, q.w[i] * h);
  return out;
}

}  // namespace

TypeRates::~TypeRates() = default;

TypeRates::TypeRates(const Scenario& s)
    : kind_(s.users.types), rbar_(s), dims_(s.geometry.dims >= 2 ? 2 : 1) {
  const TypePartition part = type_partition(s);
  mass_ = part.mass;
  if (kind_ != UserTypes::bins) return;
  const ChannelParams& c = rbar_.params();
  const double dh = c.altitude - c.user_height;
  const QuadratureRule q = gauss_legendre_unit(s.channel.user_nodes);
  const Geometry& g = s.geometry;
  const bool plane = dims_ == 2;
  const int K = part.count();
  nodes_.assign(K, {});
  for (int k = 0; k < K; ++k) {
    const double a = std::max(part.edges[k], g.x_min), b = std::min(part.edges[k + 1], g.x_max);
    std::vector<Node>& out = nodes_[k];
    for (const Hotspot& h : user_hotspots(s.users)) {
      const double r = hotspot_radius(h), lo = std::max(a, h.center_x - r),
                   hi = std::min(b, h.center_x + r);
      if (!(hi > lo) || !(r > 0.0)) continue;
      const bool gauss = h.shape == HotspotShape::gaussian;
      const double sd = h.size;
      if (!plane) {
        const double norm = gauss ? std::erf(kGaussianCut / std::sqrt(2.0)) : 1.0;
        for (const auto& [x, w] : panels(q, lo, hi, dh)) {
          const double u = (x - h.center_x) / sd;
          const double f =
              gauss ? std::exp(-0.5 * u * u) / (std::sqrt(2.0 * kPi) * sd * norm) : 1.0 / (2.0 * r);
          out.push_back({x, 0.0, h.share * f * w});
        }
        continue;
      }
      if (!gauss) {  // x = c + r sin t: dx = r cos t dt, the chord's half-length r cos t
        const double t0 = std::asin(std::clamp((lo - h.center_x) / r, -1.0, 1.0));
        const double t1 = std::asin(std::clamp((hi - h.center_x) / r, -1.0, 1.0));
        for (const auto& [t, wt] : panels(q, t0, t1, dh / r)) {
          const double x = h.center_x + r * std::sin(t), half = r * std::cos(t);
          for (const auto& [y, wy] : panels(q, h.center_y - half, h.center_y + half, dh))
            out.push_back({x, y, h.share * r * std::cos(t) * wt * wy / (kPi * r * r)});
        }
        continue;
      }
      const double norm = 1.0 - std::exp(-0.5 * kGaussianCut * kGaussianCut);
      for (const auto& [x, wx] : panels(q, lo, hi, dh)) {
        const double dx = x - h.center_x, half = std::sqrt(std::max(r * r - dx * dx, 0.0));
        for (const auto& [y, wy] : panels(q, h.center_y - half, h.center_y + half, dh)) {
          const double dy = y - h.center_y;
          const double f =
              std::exp(-0.5 * (dx * dx + dy * dy) / (sd * sd)) / (2.0 * kPi * sd * sd * norm);
          out.push_back({x, y, h.share * f * wx * wy});
        }
      }
    }
    const UserMap& m = s.users.map;
    if (!m.file.empty()) {  // the map's cells cut at the bin's edges, users uniform inside
      const int nx = plane ? m.cols : m.rows, ny = plane ? m.rows : 1;
      const double cx = (g.x_max - g.x_min) / nx, cy = plane ? (g.y_max - g.y_min) / ny : 0.0;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const double w = m.weight[static_cast<size_t>(j) * nx + i];
          const double x0 = std::max(a, g.x_min + i * cx), x1 = std::min(b, g.x_min + (i + 1) * cx);
          if (w == 0.0 || !(x1 > x0)) continue;
          out.push_back(
              {0.5 * (x0 + x1), plane ? g.y_min + (j + 0.5) * cy : 0.0, w * (x1 - x0) / cx});
        }
    }
    double sum = 0.0;
    for (const Node& n : out) sum += n.w;
    for (Node& n : out) n.w /= sum;  // the type's own average
  }
  // E[R] of a link on d2d: the orbit average under a loiter, else exact at the table's nodes.
  const double top = std::max(max_d2d(s), 1.0) * 1.01;
  step_ = top / kTableIntervals;
  table_.resize(kTableIntervals + 2);
  const bool loiter =
      s.airframe.model == AirframeModel::rotary_wing && s.airframe.loiter_radius > 0.0;
  std::unique_ptr<OrbitRate> orbit;
  if (loiter) orbit = std::make_unique<OrbitRate>(c, s.airframe.loiter_radius, top);
  for (int j = 0; j < kTableIntervals + 2; ++j)
    table_[j] = loiter ? orbit->at(j * step_) : expected_rate(c, j * step_);
}

double TypeRates::link(double d2d) const {
  const double t = d2d / step_;
  const int j = std::min(static_cast<int>(t), kTableIntervals);
  return table_[j] + (t - j) * (table_[j + 1] - table_[j]);
}

double TypeRates::at(int k, double x, double y) const {
  switch (kind_) {
    case UserTypes::one:
      return rbar_.at(x, y);
    case UserTypes::hotspot: {
      const Hotspot& h = rbar_.hotspot(k);
      return dims_ == 1 ? rbar_.hotspot_on_line(k, x)
                        : rbar_.hotspot_at_distance(k, std::hypot(x - h.center_x, y - h.center_y));
    }
    case UserTypes::bins:
      break;
  }
  double sum = 0.0;
  for (const Node& n : nodes_[k]) {
    const double dx = x - n.x, dy = dims_ == 2 ? y - n.y : 0.0;
    sum += n.w * link(std::sqrt(dx * dx + dy * dy));
  }
  return sum;
}

}  // namespace mfswarm
