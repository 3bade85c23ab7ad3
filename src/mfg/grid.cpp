#include "mfswarm/mfg/grid.hpp"

#include <algorithm>
#include <cmath>

namespace mfswarm {

Grid make_grid(const Scenario& s) {
  Grid g;
  g.dims = s.geometry.dims;
  const int nx =
      std::max(2, static_cast<int>(std::lround((s.geometry.x_max - s.geometry.x_min) / s.mfg.dx)));
  g.space[0] = UniformAxis::cells(s.geometry.x_min, s.geometry.x_max, nx);
  if (g.dims == 2) {
    const int ny = std::max(
        2, static_cast<int>(std::lround((s.geometry.y_max - s.geometry.y_min) / s.mfg.dx)));
    g.space[1] = UniformAxis::cells(s.geometry.y_min, s.geometry.y_max, ny);
  }
  const int steps = std::max(1, static_cast<int>(std::lround(s.horizon / s.mfg.dt)));
  g.time = UniformAxis::nodes(0.0, s.horizon, steps + 1);
  return g;
}

double position_diffusion(const Scenario& s) {
  if (s.wind.model == WindModel::ou) {
    const double r = s.wind.sigma_u / s.wind.theta;
    return 0.5 * r * r;
  }
  return 0.5 * s.wind.eta * s.wind.eta;
}

double gust_coupling(const Scenario& s) {
  if (s.costs.congestion != Congestion::gust) return 0.0;
  return s.geometry.dims * s.costs.w_f * s.wind.sigma_u * s.wind.sigma_u / s.wind.theta *
         (1.0 - s.wind.common_share);
}

}  // namespace mfswarm
