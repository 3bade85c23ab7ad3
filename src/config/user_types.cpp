// The game's user types (scenario.hpp UserTypes): how the users split into types, each type's
// mass, and which type a user at x belongs to.
#include <algorithm>
#include <cmath>
#include <limits>

#include "mfswarm/config/scenario.hpp"

namespace mfswarm {
namespace {

constexpr int kCdfNodes = 1 << 16;  // nodes of the x-marginal's numerical CDF [-]
constexpr double kPi = 3.14159265358979323846;

// The users' x-marginal density at x (not normalised over the map's cells): the share-weighted
// sum over the hotspots (a segment on the line; a disc's chord length in the plane; a Gaussian
// truncated at kGaussianCut std, radially in the plane) or the map's column sums [1/m].
double x_density(const Scenario& s, double x) {
  const bool plane = s.geometry.dims >= 2;
  const UserMap& map = s.users.map;
  if (!map.file.empty()) {
    const int nx = plane ? map.cols : map.rows, ny = plane ? map.rows : 1;
    const double w = (s.geometry.x_max - s.geometry.x_min) / nx;
    const int i = static_cast<int>(std::floor((x - s.geometry.x_min) / w));
    if (i < 0 || i >= nx) return 0.0;
    double col = 0.0;
    for (int j = 0; j < ny; ++j) col += map.weight[static_cast<size_t>(j) * nx + i];
    return col / w;
  }
  double sum = 0.0;
  for (const Hotspot& h : user_hotspots(s.users)) {
    const double r = hotspot_radius(h), d = x - h.center_x;
    if (std::abs(d) > r || !(r > 0.0)) continue;
    if (h.shape == HotspotShape::uniform) {
      sum += h.share * (plane ? 2.0 * std::sqrt(r * r - d * d) / (kPi * r * r) : 1.0 / (2.0 * r));
      continue;
    }
    // Gaussian, truncated at 4 std (on the line along x, in the plane radially): the truncation's
    // normalisations 1 - 2 Phi(-4) and 1 - e^(-8) are the hotspots' own.
    const double sd = h.size, u = d / sd;
    const double phi = std::exp(-0.5 * u * u) / (std::sqrt(2.0 * kPi) * sd);
    if (!plane) {
      sum += h.share * phi / std::erf(kGaussianCut / std::sqrt(2.0));
    } else {
      const double half = std::sqrt(std::max(kGaussianCut * kGaussianCut - u * u, 0.0));
      sum += h.share * phi * std::erf(half / std::sqrt(2.0)) /
             (1.0 - std::exp(-0.5 * kGaussianCut * kGaussianCut));
    }
  }
  return sum;
}

}  // namespace

TypePartition type_partition(const Scenario& s) {
  TypePartition p;
  const Users& u = s.users;
  if (u.types == UserTypes::one) {
    p.edges = {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    p.mass = {1.0};
    return p;
  }
  if (u.types == UserTypes::hotspot) {
    for (const Hotspot& h : u.hotspots) p.mass.push_back(h.share);
    return p;
  }
  // bins: edges at the quantiles k / K of the x-marginal's CDF, by the trapezoid rule on fine
  // nodes over the domain and linear inverse interpolation.
  const Geometry& g = s.geometry;
  const double h = (g.x_max - g.x_min) / kCdfNodes;
  std::vector<double> cdf(kCdfNodes + 1, 0.0);
  double prev = x_density(s, g.x_min);
  for (int j = 1; j <= kCdfNodes; ++j) {
    const double f = x_density(s, g.x_min + j * h);
    cdf[j] = cdf[j - 1] + 0.5 * h * (prev + f);
    prev = f;
  }
  const double total = cdf.back();
  const int K = std::max(1, u.type_count);
  if (!(total > 0.0)) return p;  // no users along x (validation refuses it)
  int first = 0, last = kCdfNodes;
  while (first < kCdfNodes && cdf[first + 1] == 0.0) ++first;
  while (last > 0 && cdf[last - 1] == total) --last;
  p.support_lo = g.x_min + first * h;
  p.support_hi = g.x_min + last * h;
  p.edges.assign(K + 1, 0.0);
  p.edges[0] = -std::numeric_limits<double>::infinity();
  p.edges[K] = std::numeric_limits<double>::infinity();
  for (int k = 1; k < K; ++k) {
    const double target = total * k / K;
    const auto it = std::lower_bound(cdf.begin(), cdf.end(), target);
    const int j = std::clamp(static_cast<int>(it - cdf.begin()), 1, kCdfNodes);
    const double f = cdf[j] > cdf[j - 1] ? (target - cdf[j - 1]) / (cdf[j] - cdf[j - 1]) : 0.5;
    p.edges[k] = g.x_min + (j - 1 + f) * h;
  }
  p.mass.assign(K, 1.0 / K);
  return p;
}

int TypePartition::type_of(int hotspot, double x) const {
  if (edges.empty()) return hotspot;  // hotspot types
  const int K = static_cast<int>(mass.size());
  const auto it = std::upper_bound(edges.begin() + 1, edges.begin() + K, x);
  return static_cast<int>(it - (edges.begin() + 1));
}

}  // namespace mfswarm
