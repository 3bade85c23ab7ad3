// The validity ranges of the channel models and the largest UAV-user distance they are checked
// against (scenario.hpp).
#include <algorithm>
#include <array>
#include <cmath>

#include "mfswarm/config/scenario.hpp"

namespace mfswarm {
namespace {

// In ChannelScenario's order. Table B-2 (path loss; Table B-1's LOS probability covers the same
// heights): UMi-AV and UMa-AV 22.5 m < h <= 300 m, d2D <= 4 km; RMa-AV 10 m < h <= 300 m,
// d2D <= 10 km.
constexpr std::array<ChannelValidity, 3> kValidity{{
    {"UMi-AV", 22.5, 300.0, 4000.0},
    {"UMa-AV", 22.5, 300.0, 4000.0},
    {"RMa-AV", 10.0, 300.0, 10000.0},
}};

}  // namespace

const ChannelValidity& channel_validity(ChannelScenario scenario) {
  const auto i = static_cast<std::size_t>(scenario);
  return kValidity[i < kValidity.size() ? i : 0];
}

FarthestLink farthest_link(const Scenario& s) {
  const Geometry& g = s.geometry;
  const Users& u = s.users;
  const double r = 0.5 * u.extent;
  if (g.dims >= 2) {
    const double dx = std::max(std::abs(g.x_min - u.center_x), std::abs(g.x_max - u.center_x));
    const double dy = std::max(std::abs(g.y_min - u.center_y), std::abs(g.y_max - u.center_y));
    const bool x_side = std::abs(g.x_max - u.center_x) >= std::abs(g.x_min - u.center_x);
    return {std::hypot(dx, dy) + r, x_side ? "geometry.x_max" : "geometry.x_min"};
  }
  const double right = std::abs(g.x_max - (u.center_x - r));
  const double left = std::abs((u.center_x + r) - g.x_min);
  return right >= left ? FarthestLink{right, "geometry.x_max"}
                       : FarthestLink{left, "geometry.x_min"};
}

double max_d2d(const Scenario& s) { return farthest_link(s).d2d; }

}  // namespace mfswarm
