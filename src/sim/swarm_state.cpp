#include "mfswarm/sim/swarm_state.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mfswarm/core/units.hpp"

namespace mfswarm {
namespace {

// Redraws of an initial position outside the domain before it is clamped (the chance of needing
// more than 64 is negligible unless the Gaussian lies almost entirely outside) [-].
constexpr int kMaxRedraws = 64;

}  // namespace

void SwarmState::resize(int n_uavs, int d, ChannelConsistency consistency, bool cucker_smale,
                        bool accel_limit) {
  n = n_uavs;
  dims = d;
  step = 0;
  const auto sz = static_cast<std::size_t>(n_uavs);
  for (auto* v : {&x, &y, &ux, &uy, &vx, &vy, &rate, &rate_ls}) v->assign(sz, 0.0);
  const std::size_t spatial = consistency == ChannelConsistency::spatial ? sz : 0;
  for (auto* v : {&los_latent, &shadow_latent, &at_x, &at_y}) v->assign(spatial, 0.0);
  for (auto* v : {&cs_vx, &cs_vy, &cs_dx, &cs_dy}) v->assign(cucker_smale ? sz : 0, 0.0);
  for (auto* v : {&prev_vx, &prev_vy}) v->assign(accel_limit ? sz : 0, 0.0);
  los.assign(sz, 0);
  out_of_table = reflections = nonfinite = cs_unresolved = cs_substeps = accel_limited = 0;
}

void init_swarm(const Scenario& s, const Rng& rng, SwarmState& st) {
  const Geometry& g = s.geometry;
  const bool plane = g.dims == 2;
  const double sd = s.initial.std;
  for (int i = 0; i < st.n; ++i) {
    const auto a = static_cast<std::uint32_t>(i);
    double x = s.initial.mean_x, y = plane ? s.initial.mean_y : 0.0;
    for (int k = 0; k < kMaxRedraws; ++k) {
      const auto z = rng.normal2(a, 0, Purpose::initial_position, static_cast<std::uint32_t>(k));
      x = s.initial.mean_x + sd * z[0];
      y = plane ? s.initial.mean_y + sd * z[1] : 0.0;
      const bool in = x >= g.x_min && x <= g.x_max && (!plane || (y >= g.y_min && y <= g.y_max));
      if (in) break;
    }
    st.x[i] = std::clamp(x, g.x_min, g.x_max);
    st.y[i] = plane ? std::clamp(y, g.y_min, g.y_max) : 0.0;
  }
  // Stationary OU gusts: u = A + s_u (sqrt(rho) xi_common + sqrt(1 - rho) xi_i),
  // s_u^2 = sigma_u^2 / (2 theta).
  const Wind& w = s.wind;
  const double su = w.model == WindModel::ou ? w.sigma_u / std::sqrt(2.0 * w.theta) : 0.0;
  const double rc = std::sqrt(w.common_share), ri = std::sqrt(1.0 - w.common_share);
  const auto c = rng.normal2(0, 0, Purpose::common_wind, 1);
  for (int i = 0; i < st.n; ++i) {
    const auto z = rng.normal2(static_cast<std::uint32_t>(i), 0, Purpose::wind, 1);
    st.ux[i] = w.mean_x + su * (rc * c[0] + ri * z[0]);
    st.uy[i] = plane ? w.mean_y + su * (rc * c[1] + ri * z[1]) : 0.0;
  }
  if (s.sim.control == ControlMode::cucker_smale) {
    const double sv = s.sim.cs_velocity_std;
    for (int i = 0; i < st.n; ++i) {
      const auto z = rng.normal2(static_cast<std::uint32_t>(i), 0, Purpose::initial_velocity);
      st.vx[i] = sv * z[0];
      st.vy[i] = plane ? sv * z[1] : 0.0;
    }
  }
}

namespace {

// User i's position in hotspot h: uniform on the segment or disc of diameter `size`, or Gaussian
// of std `size` redrawn until within kGaussianCut std of the centre (the truncated law R-bar
// integrates; more than 64 redraws has probability < 1e-200, then the centre is taken).
void draw_in_hotspot(const Hotspot& h, bool plane, const Rng& rng, std::uint32_t i, double& x,
                     double& y) {
  if (h.shape == HotspotShape::uniform) {
    const auto r = rng.uniform2(i, 0, Purpose::user_position);
    if (plane) {  // radius ~ sqrt(U)
      const double rad = 0.5 * h.size * std::sqrt(r[0]), phi = 2.0 * kPi * r[1];
      x = h.center_x + rad * std::cos(phi);
      y = h.center_y + rad * std::sin(phi);
    } else {
      x = h.center_x + h.size * (r[0] - 0.5);
      y = 0.0;
    }
    return;
  }
  x = h.center_x;
  y = plane ? h.center_y : 0.0;
  for (int k = 0; k < kMaxRedraws; ++k) {
    const auto z = rng.normal2(i, 0, Purpose::user_position, static_cast<std::uint32_t>(k + 1));
    const double r2 = z[0] * z[0] + (plane ? z[1] * z[1] : 0.0);
    if (r2 <= kGaussianCut * kGaussianCut) {
      x = h.center_x + h.size * z[0];
      y = plane ? h.center_y + h.size * z[1] : 0.0;
      return;
    }
  }
}

// The index of the part whose cumulative share first exceeds u in (0, 1); cum ends at ~1.
int pick(const std::vector<double>& cum, double u) {
  const auto it = std::upper_bound(cum.begin(), cum.end(), u * cum.back());
  return static_cast<int>(
      std::min<std::ptrdiff_t>(it - cum.begin(), static_cast<std::ptrdiff_t>(cum.size()) - 1));
}

// Users before pairing (N): each drawn from the layout, its hotspot or map cell by its share.
void draw_users(const Scenario& s, const Rng& rng, int n, std::vector<double>& px,
                std::vector<double>& py, std::vector<int>& hotspot) {
  const bool plane = s.geometry.dims == 2;
  const Users& u = s.users;
  const std::vector<Hotspot> spots = user_hotspots(u);
  std::vector<double> cum;  // cumulative shares of the hotspots or map cells [-]
  for (const Hotspot& h : spots) cum.push_back((cum.empty() ? 0.0 : cum.back()) + h.share);
  for (const double w : u.map.weight) cum.push_back((cum.empty() ? 0.0 : cum.back()) + w);
  const Geometry& g = s.geometry;
  const int nx = plane ? u.map.cols : u.map.rows;
  const double cx = u.map.file.empty() ? 0.0 : (g.x_max - g.x_min) / nx;
  const double cy = plane && !u.map.file.empty() ? (g.y_max - g.y_min) / u.map.rows : 0.0;
  for (int i = 0; i < n; ++i) {
    const auto a = static_cast<std::uint32_t>(i);
    const int part = cum.size() == 1 ? 0 : pick(cum, rng.uniform2(a, 0, Purpose::user_hotspot)[0]);
    hotspot[i] = spots.empty() ? -1 : part;
    if (!spots.empty()) {
      draw_in_hotspot(spots[part], plane, rng, a, px[i], py[i]);
      continue;
    }
    const auto r = rng.uniform2(a, 0, Purpose::user_position);  // uniform in the map cell
    px[i] = g.x_min + ((part % nx) + r[0]) * cx;
    py[i] = plane ? g.y_min + ((part / nx) + r[1]) * cy : 0.0;
  }
}

}  // namespace

void init_users(const Scenario& s, const Rng& rng, const SwarmState& st, UserLinks& users) {
  const int n = st.n;
  const Users& u = s.users;
  std::vector<double> px(n), py(n);  // user positions before pairing [m] (N)
  std::vector<int> hotspot(n);       // each user's hotspot, -1 for a map cell (N)
  draw_users(s, rng, n, px, py, hotspot);
  std::vector<int> user_of(n);  // user index served by UAV i (N)
  std::iota(user_of.begin(), user_of.end(), 0);
  if (u.pairing == Pairing::random) {
    // Fisher–Yates with Philox draws: swap k with a uniform index in [0, k].
    for (int k = n - 1; k > 0; --k) {
      const double r = rng.uniform2(static_cast<std::uint32_t>(k), 0, Purpose::pairing)[0];
      const int j = std::min(k, static_cast<int>(r * (k + 1)));
      std::swap(user_of[k], user_of[j]);
    }
  } else {
    std::vector<int> uav_rank(n), user_rank(n);
    std::iota(uav_rank.begin(), uav_rank.end(), 0);
    std::iota(user_rank.begin(), user_rank.end(), 0);
    std::stable_sort(uav_rank.begin(), uav_rank.end(),
                     [&](int a, int b) { return st.x[a] < st.x[b]; });
    std::stable_sort(user_rank.begin(), user_rank.end(),
                     [&](int a, int b) { return px[a] < px[b]; });
    for (int k = 0; k < n; ++k) user_of[uav_rank[k]] = user_rank[k];
  }
  users.x.resize(n);
  users.y.resize(n);
  for (int i = 0; i < n; ++i) {
    users.x[i] = px[user_of[i]];
    users.y[i] = py[user_of[i]];
  }
  users.type.clear();
  if (u.types == UserTypes::one) return;
  const TypePartition part = type_partition(s);  // a UAV's type is its user's
  users.type.resize(n);
  for (int i = 0; i < n; ++i) users.type[i] = part.type_of(hotspot[user_of[i]], px[user_of[i]]);
}

}  // namespace mfswarm
