#pragma once
// The Cucker–Smale flock's test scene: N UAVs without noise or wind on a domain too wide to reach,
// driven phase by phase, with the quantities of the theory (docs/model.md section 9): spread,
// Cucker–Dong energy and its bound.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "mfswarm/sim/step.hpp"
#include "sim_fixtures.hpp"

namespace mfswarm::test {

// N UAVs on a line or plane so wide that no edge is reached, no noise, no wind.
inline Scenario flock_scene(int n, int dims, double dt, double k_align, double k_repulse) {
  Scenario s = test::small_line(n, 1.0, 1);
  s.geometry.dims = dims;
  s.geometry.x_min = s.geometry.y_min = -1e4;
  s.geometry.x_max = s.geometry.y_max = 1e4;
  s.users.center_x = s.users.center_y = 0.0;
  s.initial.mean_x = s.initial.mean_y = 0.0;
  s.wind.eta = 0.0;
  s.wind.mean_x = s.wind.mean_y = 0.0;
  s.sim.control = ControlMode::cucker_smale;
  s.sim.dt = dt;
  s.sim.cs_alignment = k_align;
  s.sim.cs_repulsion = k_repulse;
  return s;
}

// The phases a flock needs, driven by hand: control (the velocity step), then the noiseless move.
struct Flock {
  Scenario s;
  StepParams p;
  SwarmState st;
  UserLinks users;
  Rng rng{1, 0};
  explicit Flock(const Scenario& sc) : s(sc), p(StepParams::make(s, nullptr, ChannelParams{})) {
    st.resize(p.n, p.dims, ChannelConsistency::independent, true);
    users.x.assign(p.n, 0.0);
    users.y.assign(p.n, 0.0);
  }
  void step(SlabPool* pool = nullptr) {
    control_phase(p, users, st, pool);
    wind_sde_phase(p, rng, st, pool);
  }
  double distance(int i, int j) const { return std::hypot(st.x[i] - st.x[j], st.y[i] - st.y[j]); }
  double diameter() const {
    double d = 0.0;
    for (int i = 0; i < st.n; ++i)
      for (int j = i + 1; j < st.n; ++j) d = std::max(d, distance(i, j));
    return d;
  }
  double min_distance() const {
    double d = INFINITY;
    for (int i = 0; i < st.n; ++i)
      for (int j = i + 1; j < st.n; ++j) d = std::min(d, distance(i, j));
    return d;
  }
  // Sum_i |v_i - mean v|^2 [m^2/s^2].
  double spread() const { return spread_of(st.vx, st.vy); }
  double spread_of(const std::vector<double>& vx, const std::vector<double>& vy) const {
    double mx = 0.0, my = 0.0;
    for (int i = 0; i < st.n; ++i) {
      mx += vx[i] / st.n;
      my += vy[i] / st.n;
    }
    double v = 0.0;
    for (int i = 0; i < st.n; ++i) v += (vx[i] - mx) * (vx[i] - mx) + (vy[i] - my) * (vy[i] - my);
    return v;
  }
  // Cucker–Dong's energy: half the spread plus K_r r^(2 - 2 theta) / (2 (theta - 1)) per pair.
  double energy() const { return energy_of(st.x, st.y, st.vx, st.vy); }
  double energy_of(const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<double>& vx, const std::vector<double>& vy) const {
    const double th = s.sim.cs_repulsion_exponent;
    double e = 0.5 * spread_of(vx, vy);
    for (int i = 0; i < st.n; ++i)
      for (int j = i + 1; j < st.n; ++j)
        e += s.sim.cs_repulsion * std::pow(std::hypot(x[i] - x[j], y[i] - y[j]), 2.0 - 2.0 * th) /
             (2.0 * (th - 1.0));
    return e;
  }
  // With repulsion, after the control phase: the energy where the step's deterministic flow ends
  // (positions z + cs_d, velocities cs_v), before the wind moves them.
  double flown_energy() const {
    std::vector<double> x = st.x, y = st.y;
    for (int i = 0; i < st.n; ++i) {
      x[i] += st.cs_dx[i];
      y[i] += st.cs_dy[i];
    }
    return energy_of(x, y, st.cs_vx, st.cs_vy);
  }
  // The distance below which a pair's potential alone would exceed the energy e.
  double cucker_dong_bound(double e) const {
    const double th = s.sim.cs_repulsion_exponent;
    return std::pow(s.sim.cs_repulsion / (2.0 * (th - 1.0) * e), 1.0 / (2.0 * (th - 1.0)));
  }
};

// Random positions (std `spread_m`) and velocities (std 1 m/s) per axis.
inline void scatter_flock(Flock& f, double spread_m, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> z(0.0, 1.0);
  const bool plane = f.p.dims == 2;
  for (int i = 0; i < f.st.n; ++i) {
    f.st.x[i] = spread_m * z(gen);
    f.st.y[i] = plane ? spread_m * z(gen) : 0.0;
    f.st.vx[i] = z(gen);
    f.st.vy[i] = plane ? z(gen) : 0.0;
  }
}

}  // namespace mfswarm::test
