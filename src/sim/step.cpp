#include "mfswarm/sim/step.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <stdexcept>

#include "mfswarm/channel/orbit_rate.hpp"
#include "mfswarm/core/units.hpp"
#include "mfswarm/policy/sampler.hpp"
#include "mfswarm/sim/local_control.hpp"
#include "sim_internal.hpp"

namespace mfswarm {
namespace {

// Relative tolerance of the policy-table extent test, so that round-off at the edge of the table
// is not counted as leaving it [-].
constexpr double kEdgeTolerance = 1e-9;

// Reflects a coordinate into [lo, hi] (no-flux edges): z -> 2 lo - z or 2 hi - z; a step longer
// than the domain is clamped. Returns 1 when it reflected.
inline int reflect(double& z, double lo, double hi) {
  if (z < lo) {
    z = std::min(2.0 * lo - z, hi);
    return 1;
  }
  if (z > hi) {
    z = std::max(2.0 * hi - z, lo);
    return 1;
  }
  return 0;
}

inline double d2d_of(const SwarmState& st, const UserLinks& u, int i, bool plane) {
  const double dx = st.x[i] - u.x[i];
  if (!plane) return std::abs(dx);
  const double dy = st.y[i] - u.y[i];
  return std::sqrt(dx * dx + dy * dy);
}

// Linear interpolation of the own-link expected-rate table at d2d [bit/s].
inline double own_expected(const StepParams& p, double d2d) {
  const auto& f = p.own_expected_rate;
  const double s = d2d / p.d2d_step;
  const int last = static_cast<int>(f.size()) - 1;
  if (!(s < last)) return f[last];
  const int k = static_cast<int>(s);
  const double w = s - k;
  return (1.0 - w) * f[k] + w * f[k + 1];
}

// tau - 2 tanh(tau / 2): the variance of the integrated OU gust over a step given the gust's own
// increment, in units of sigma_u^2 / theta^3; its series below 0.1, where the difference cancels.
double ou_conditional_variance(double tau) {
  if (tau >= 0.1) return tau - 2.0 * std::tanh(0.5 * tau);
  const double t2 = tau * tau;
  return tau * t2 *
         (1.0 / 12.0 +
          t2 * (-1.0 / 120.0 +
                t2 * (17.0 / 20160.0 + t2 * (-31.0 / 362880.0 + t2 * 691.0 / 79833600.0))));
}

}  // namespace

StepParams StepParams::make(const Scenario& s, const PolicyTable* policy, const ChannelParams& c) {
  StepParams p;
  p.scenario = &s;
  p.cucker_smale = s.sim.control == ControlMode::cucker_smale;
  p.policy = s.sim.control == ControlMode::none || p.cucker_smale ? nullptr : policy;
  p.channel = c;
  p.domain = collision_domain(s);
  p.n = s.geometry.num_uavs;
  p.dims = s.geometry.dims;
  p.dt = s.sim.dt;
  p.steps = std::max(0, static_cast<int>(std::lround(s.horizon / s.sim.dt)));

  const Wind& w = s.wind;
  p.ou = w.model == WindModel::ou;
  if (p.ou) {
    const double tau = w.theta * p.dt;
    p.ou_decay = std::exp(-tau);
    p.noise = w.sigma_u * std::sqrt(-std::expm1(-2.0 * tau) / (2.0 * w.theta));
    p.ou_gust_gain = -std::expm1(-tau) / w.theta;
    p.ou_noise_gain = std::tanh(0.5 * tau) / w.theta;
    p.ou_position_noise =
        w.sigma_u * std::pow(w.theta, -1.5) * std::sqrt(ou_conditional_variance(tau));
  } else {
    p.noise = w.eta * std::sqrt(p.dt);
  }
  p.share_common = std::sqrt(w.common_share);
  p.share_own = std::sqrt(1.0 - w.common_share);

  p.a_m = s.costs.a_m;
  p.power_w = c.tx_power_w + s.costs.a_e;
  {
    auto flight = std::make_shared<FlightModel>(s.airframe, s.costs.a_m);
    p.hamiltonian = make_hamiltonian(*flight);
    p.rotary = !flight->kinetic();
    if (p.rotary) {
      p.loiter = flight->loiter();
      p.rotor_power = flight->rotor().at_load(p.loiter.load);
      const double turn =
          p.loiter.active() ? 2.0 * p.loiter.speed * std::sin(0.5 * p.loiter.rate * p.dt) : 0.0;
      p.accel_budget = std::max(0.0, s.airframe.max_acceleration * p.dt - turn);
    }
    p.flight = std::move(flight);
  }
  if (p.cucker_smale) {
    p.cs_inv_gamma = 1.0 / s.mfg.gamma;
    p.cs_beta = s.mfg.beta;
    p.cs_theta = s.sim.cs_repulsion_exponent;
    p.cs_align_gain = p.n > 0 ? p.dt * s.sim.cs_alignment / p.n : 0.0;
    p.cs_repulse_gain = p.dt * s.sim.cs_repulsion;
    p.cs_repulsion = s.sim.cs_repulsion;
    if (p.cs_repulsion > 0.0) {  // dt^2 2 (2 theta - 1) K_r r^-2theta = kCsFarStiffness^2
      const double k = 2.0 * (2.0 * p.cs_theta - 1.0) * p.cs_repulsion * p.dt * p.dt;
      p.cs_near_radius = std::pow(k / (kCsFarStiffness * kCsFarStiffness), 0.5 / p.cs_theta);
    }
    p.cs_mesh = s.sim.cs_method == CsMethod::mesh ||
                (s.sim.cs_method == CsMethod::automatic && p.n > kCuckerSmaleMaxUavs);
    p.cs_mesh_step = std::sqrt(2.0 * kCsMeshTolerance / (s.mfg.beta * s.mfg.gamma));
  }

  if (p.policy) {
    const PolicyTable& t = *p.policy;
    for (int d = 0; d < t.dims && d < 2; ++d) {
      const UniformAxis& a = t.space[d];
      const double tol = kEdgeTolerance * std::max(1.0, std::abs(a.back()) + a.step);
      p.table_lo[d] = a.front() - 0.5 * a.step - tol;
      p.table_hi[d] = a.back() + 0.5 * a.step + tol;
    }
    p.table_t_end = t.time.back() + kEdgeTolerance * std::max(1.0, t.time.back());
  }
  {
    // Nodes every 0.1 m up to the largest d2d, at most 2^16 of them.
    constexpr double kFinest = 0.1;  // [m]
    constexpr int kMaxNodes = 1 << 16;
    const double top = std::max(s.geometry.num_uavs > 0 ? max_d2d(s) : 0.0, 1.0) * 1.01 + 1.0;
    p.link_step = std::max(kFinest, top / (kMaxNodes - 1));
    const int nodes = static_cast<int>(std::ceil(top / p.link_step)) + 2;
    p.link_table.resize(static_cast<std::size_t>(nodes) * 3);
    for (int k = 0; k < nodes; ++k) {
      const LinkBudget b = link_budget(c, k * p.link_step);
      p.link_table[3 * k] = b.pl_los_db;
      p.link_table[3 * k + 1] = b.pl_nlos_db;
      p.link_table[3 * k + 2] = b.p_los;
    }
    const LinkBudget b0 = link_budget(c, 0.0);
    p.sigma_los_db = b0.sigma_los_db;
    p.sigma_nlos_db = b0.sigma_nlos_db;
  }
  p.consistency = s.channel.consistency;
  if (p.consistency == ChannelConsistency::spatial) {
    const CorrelationDistances d = correlation_distances(s.channel.scenario);
    p.inv_corr_los_state = 1.0 / d.los_state;
    p.inv_corr_shadow_los = 1.0 / d.shadow_los;
    p.inv_corr_shadow_nlos = 1.0 / d.shadow_nlos;
    const std::size_t nodes = p.link_table.size() / 3;
    p.los_quantile.resize(nodes);
    for (std::size_t k = 0; k < nodes; ++k)
      p.los_quantile[k] = detail::normal_quantile(p.link_table[3 * k + 2]);
  }
  if (p.policy && s.sim.control == ControlMode::local && s.sim.local_rate == LocalRate::expected) {
    // E[R] of the UAV's own link on 2048 intervals of d2d; E[R] varies on the scale of h, so
    // linear interpolation is accurate to ~(step / h)^2.
    constexpr int kIntervals = 2048;
    const double top = std::max(max_d2d(s), 1.0) * 1.01;
    p.d2d_step = top / kIntervals;
    p.own_expected_rate.resize(kIntervals + 1);
    if (p.loiter.active()) {
      const OrbitRate orbit(c, p.loiter.radius, top);
      for (int k = 0; k <= kIntervals; ++k) p.own_expected_rate[k] = orbit.at(k * p.d2d_step);
    } else {
      for (int k = 0; k <= kIntervals; ++k)
        p.own_expected_rate[k] = expected_rate(c, k * p.d2d_step);
    }
  }
  return p;
}

LoiterState loiter_at(const StepParams& p, int k) {
  LoiterState l;
  if (!p.loiter.active()) return l;
  const double t = k * p.dt;
  p.loiter.offset(t, l.ox, l.oy);
  p.loiter.velocity(t, l.lx, l.ly);
  return l;
}

LinkBudget tabulated_budget(const StepParams& p, double d2d) {
  return detail::tabulated_budget(p, detail::link_table_last(p), d2d);
}

void StepScratch::allocate(const StepParams& p) {
  counter = make_collision_counter(p.scenario->sim.collision_engine, p.domain, p.n);
  counter->set_pool(pool);
  sums.assign(static_cast<std::size_t>(slab_count(p.n)), {});
  in_collision.assign(static_cast<std::size_t>(p.n), 0);
  epb.assign(static_cast<std::size_t>(p.n), 0.0);
  order.assign(static_cast<std::size_t>(p.n), 0);
  median.allocate(p.n);
  last_count = {};
}

namespace {

// Control of the UAVs [i0, i1) (a policy table is present); returns their UAV-steps outside it.
std::int64_t control_slab(const StepParams& p, const UserLinks& users, SwarmState& st, int i0,
                          int i1) {
  const bool plane = p.dims == 2;
  const PolicyTable& table = *p.policy;
  const PolicySampler sampler(table);
  const double t = st.step * p.dt;
  const bool late = t > p.table_t_end;
  const Sim& sim = p.scenario->sim;
  std::int64_t outside = 0;
  const bool typed = !users.type.empty();
  if (sim.control == ControlMode::table) {  // the whole slab at once, each UAV its type's table
    sampler.velocities(t, st.x.data() + i0, plane ? st.y.data() + i0 : nullptr, i1 - i0,
                       st.vx.data() + i0, plane ? st.vy.data() + i0 : nullptr,
                       typed ? users.type.data() + i0 : nullptr);
    if (!plane) std::fill(st.vy.begin() + i0, st.vy.begin() + i1, 0.0);
  }
  for (int i = i0; i < i1; ++i) {
    const double z[2] = {st.x[i], plane ? st.y[i] : 0.0};
    if (sim.control != ControlMode::table) {  // `local`: Proposition 1 with the UAV's own rate
      double v[2] = {0.0, 0.0};
      const PolicySample smp =
          typed ? PolicySampler(table, users.type[i]).sample(t, z) : sampler.sample(t, z);
      const double r = sim.local_rate == LocalRate::instantaneous ? st.rate[i]
                       : sim.local_rate == LocalRate::large_scale
                           ? st.rate_ls[i]
                           : own_expected(p, d2d_of(st, users, i, plane));
      local_control(*p.hamiltonian, table, smp, r, v);
      st.vx[i] = v[0];
      st.vy[i] = plane ? v[1] : 0.0;
    }
    const bool in = z[0] >= p.table_lo[0] && z[0] <= p.table_hi[0] &&
                    (!plane || (z[1] >= p.table_lo[1] && z[1] <= p.table_hi[1]));
    outside += (!in || late) ? 1 : 0;
  }
  return outside;
}

}  // namespace

namespace {

// The velocities of the step, before the acceleration limit.
void control_velocities(const StepParams& p, const UserLinks& users, SwarmState& st,
                        SlabPool* pool) {
  const int n = st.n;
  if (p.cucker_smale) {  // the drawn velocity at t_0, then one step of the velocity ODE per step
    if (st.step > 0) detail::cucker_smale_update(p, st, pool);
    // With repulsion the close pairs fly the step in sub-steps, from t_0 on.
    if (p.cs_repulsion > 0.0) detail::cucker_smale_near_flow(p, st, st.step > 0, pool);
    return;
  }
  if (!p.policy) {  // `none`: drift with the wind
    std::fill(st.vx.begin(), st.vx.end(), 0.0);
    std::fill(st.vy.begin(), st.vy.end(), 0.0);
    // `table` or `local` without a table: every UAV-step flew without its policy.
    if (p.scenario->sim.control != ControlMode::none) st.out_of_table += n;
    return;
  }
  std::atomic<std::int64_t> outside{0};
  for_slabs(pool, n, [&](int, int i0, int i1) { outside += control_slab(p, users, st, i0, i1); });
  st.out_of_table += outside;
}

// Each centre velocity moves by at most p.accel_budget from the last step's: the whole control
// velocity, the loiter's part included, by at most max_acceleration dt (step.hpp).
void limit_acceleration(const StepParams& p, SwarmState& st, SlabPool* pool) {
  const double b = p.accel_budget;
  std::atomic<std::int64_t> limited{0};
  for_slabs(pool, st.n, [&](int, int i0, int i1) {
    std::int64_t held = 0;
    for (int i = i0; i < i1; ++i) {
      const double dx = st.vx[i] - st.prev_vx[i], dy = st.vy[i] - st.prev_vy[i];
      const double d = std::sqrt(dx * dx + dy * dy);
      if (d <= b) continue;
      const double f = b / d;
      st.vx[i] = st.prev_vx[i] + f * dx;
      st.vy[i] = st.prev_vy[i] + f * dy;
      ++held;
    }
    limited += held;
  });
  st.accel_limited += limited;
}

}  // namespace

void control_phase(const StepParams& p, const UserLinks& users, SwarmState& st, SlabPool* pool) {
  const bool limit = p.accel_budget > 0.0 && st.step > 0;
  if (limit) {
    std::copy(st.vx.begin(), st.vx.end(), st.prev_vx.begin());
    std::copy(st.vy.begin(), st.vy.end(), st.prev_vy.begin());
  }
  control_velocities(p, users, st, pool);
  if (limit) limit_acceleration(p, st, pool);
}

CollisionCount collision_phase(const StepParams& p, SwarmState& st, StepScratch& sc) {
  (void)p;
  sc.last_count = sc.counter->count(st.x.data(), st.y.data(), sc.in_collision.data());
  return sc.last_count;
}

namespace {

// The constants of one wind step, passed by value: a kernel's stores to the state cannot alias
// its own copy, so they stay in registers (read through a lambda's references, they were
// reloaded after every store).
struct WindConstants {
  double ax, ay;            // mean wind A [m/s]
  double cx, cy, cx2, cy2;  // common normals times sqrt(rho) [-]
  double dt, q, own, b, r;  // step [s], noise scale, sqrt(1 - rho), OU noise and position gains
  double gust_gain, decay;  // OU: the gust's weight in the position, its decay over a step
  double x_min, x_max, y_min, y_max;  // the reflecting edges [m]
  bool cucker_smale;                  // the velocity is state: an edge turns it
};

// UAVs [b0, b1) of one block: z (and, OU, z2) hold their own normals. The arithmetic is the
// paper's SDE, or the exact joint transition of (u, z) under OU, as documented in step.hpp.
// kFlown: the control's drift is st.cs_dx, st.cs_dy and an edge turns the step's end velocity
// st.cs_vx, st.cs_vy (swapped in after the phase).
template <bool kPlane, bool kOu, bool kFlown>
void wind_kernel(const WindConstants c, const double* z, const double* z2, SwarmState& st, int b0,
                 int b1, std::int64_t& reflections, std::int64_t& nonfinite) {
  double* xs = st.x.data();
  double* ys = st.y.data();
  double* vx = kFlown ? st.cs_vx.data() : st.vx.data();
  double* vy = kFlown ? st.cs_vy.data() : st.vy.data();
  const double* fx = kFlown ? st.cs_dx.data() : nullptr;
  const double* fy = kFlown ? st.cs_dy.data() : nullptr;
  double* ux = st.ux.data();
  double* uy = st.uy.data();
  std::int64_t refl = 0, bad = 0;
  for (int i = b0; i < b1; ++i) {
    const int j = i - b0;
    const double nx = c.cx + c.own * (kPlane ? z[2 * j] : z[j]);
    const double ny = c.cy + c.own * (kPlane ? z[2 * j + 1] : 0.0);
    double x = xs[i], y = ys[i];
    if constexpr (kFlown) {  // the flown displacement, then the wind as below
      x += fx[i];
      if constexpr (kPlane) y += fy[i];
    }
    if constexpr (kOu) {
      const double mx = c.cx2 + c.own * (kPlane ? z2[2 * j] : z2[j]);
      x += (kFlown ? c.ax : vx[i] + c.ax) * c.dt + c.gust_gain * (ux[i] - c.ax) + c.b * c.q * nx +
           c.r * mx;
      ux[i] = c.ax + (ux[i] - c.ax) * c.decay + c.q * nx;
      if constexpr (kPlane) {
        const double my = c.cy2 + c.own * z2[2 * j + 1];
        y += (kFlown ? c.ay : vy[i] + c.ay) * c.dt + c.gust_gain * (uy[i] - c.ay) + c.b * c.q * ny +
             c.r * my;
        uy[i] = c.ay + (uy[i] - c.ay) * c.decay + c.q * ny;
      }
    } else {  // dz = (v + A) dt + eta dW
      x += (kFlown ? c.ax : vx[i] + c.ax) * c.dt + c.q * nx;
      if constexpr (kPlane) y += (kFlown ? c.ay : vy[i] + c.ay) * c.dt + c.q * ny;
    }
    bad += std::isfinite(x) && std::isfinite(y) ? 0 : 1;
    if (reflect(x, c.x_min, c.x_max)) {
      ++refl;
      if (c.cucker_smale) vx[i] = -vx[i];
    }
    if (kPlane && reflect(y, c.y_min, c.y_max)) {
      ++refl;
      if (c.cucker_smale) vy[i] = -vy[i];
    }
    xs[i] = x;
    ys[i] = y;
  }
  reflections += refl;
  nonfinite += bad;
}

}  // namespace

void wind_sde_phase(const StepParams& p, const Rng& rng, SwarmState& st, SlabPool* pool) {
  const Scenario& s = *p.scenario;
  const Geometry& g = s.geometry;
  const auto k = static_cast<std::uint32_t>(st.step);
  // The gust common to all UAVs (zero weight when rho = 0).
  const auto cn = rng.normal2(0, k, Purpose::common_wind);
  // OU only: the common part of the positions' own noise xi2 (sub-stream 2 of the common gust;
  // sub-stream 1 at step 0 is the initial gust).
  const auto cn2 = p.ou ? rng.normal2(0, k, Purpose::common_wind, 2) : std::array<double, 2>{};
  const WindConstants c{.ax = s.wind.mean_x,
                        .ay = s.wind.mean_y,
                        .cx = p.share_common * cn[0],
                        .cy = p.share_common * cn[1],
                        .cx2 = p.share_common * cn2[0],
                        .cy2 = p.share_common * cn2[1],
                        .dt = p.dt,
                        .q = p.noise,
                        .own = p.share_own,
                        .b = p.ou_noise_gain,
                        .r = p.ou_position_noise,
                        .gust_gain = p.ou_gust_gain,
                        .decay = p.ou_decay,
                        .x_min = g.x_min,
                        .x_max = g.x_max,
                        .y_min = g.y_min,
                        .y_max = g.y_max,
                        .cucker_smale = p.cucker_smale};
  const bool plane = p.dims == 2;
  const bool flown = p.cucker_smale && p.cs_repulsion > 0.0;
  const auto kernel =
      flown ? (plane ? (p.ou ? wind_kernel<true, true, true> : wind_kernel<true, false, true>)
                     : (p.ou ? wind_kernel<false, true, true> : wind_kernel<false, false, true>))
            : (plane ? (p.ou ? wind_kernel<true, true, false> : wind_kernel<true, false, false>)
                     : (p.ou ? wind_kernel<false, true, false> : wind_kernel<false, false, false>));
  std::atomic<std::int64_t> reflected{0}, nonfinite{0};
  // One Box–Muller pair per UAV in the plane (x and y); on the line one pair serves the UAVs
  // 2m and 2m + 1 (counter m), so no normal is wasted (slabs and blocks start at even UAVs). The
  // normals of a block are drawn first, with vectorised sincospi and log (detail::draw_normals).
  for_slabs(pool, st.n, [&](int, int i0, int i1) {
    constexpr int kBlock = 256;  // UAVs per block (even) [-]
    alignas(64) double z[2 * kBlock];
    alignas(64) double z2[2 * kBlock];  // OU only: the positions' own normals xi2
    std::int64_t refl = 0, bad = 0;
    for (int b0 = i0; b0 < i1; b0 += kBlock) {
      const int b1 = std::min(i1, b0 + kBlock);
      const auto m0 = static_cast<std::uint32_t>(plane ? b0 : b0 >> 1);
      const int pairs = plane ? b1 - b0 : (b1 - b0 + 1) / 2;
      detail::draw_normals(rng, k, Purpose::wind, m0, pairs, z);
      if (p.ou) detail::draw_normals(rng, k, Purpose::wind_position, m0, pairs, z2);
      kernel(c, z, z2, st, b0, b1, refl, bad);
    }
    reflected += refl;
    nonfinite += bad;
  });
  st.reflections += reflected;
  st.nonfinite += nonfinite;
  if (flown) {  // the velocity at the step's end becomes the next step's
    st.vx.swap(st.cs_vx);
    st.vy.swap(st.cs_vy);
  }
  ++st.step;
}

void channel_phase(const StepParams& p, const Rng& rng, const UserLinks& users, SwarmState& st,
                   SlabPool* pool) {
  std::atomic<std::int64_t> nonfinite{0};
  const bool spatial = p.consistency == ChannelConsistency::spatial;
  if (spatial && st.los_latent.size() != static_cast<std::size_t>(st.n))
    throw std::invalid_argument("channel_phase: the swarm state was not resized for `spatial`");
  for_slabs(pool, st.n, [&](int, int i0, int i1) {
    nonfinite += spatial ? detail::draw_channel_spatial(p, rng, users, st, i0, i1)
                         : detail::draw_channel(p, rng, users, st, i0, i1);
  });
  st.nonfinite += nonfinite;
}

StepSample step(const StepParams& p, const Rng& rng, const UserLinks& users, SwarmState& st,
                StepScratch& sc) {
  {
    ScopedPhase ph(sc.profile, "control");
    control_phase(p, users, st, sc.pool);
  }
  const int every = std::max(1, p.scenario->sim.collision_every);
  const bool due = st.step % every == 0;
  if (due) {
    ScopedPhase ph(sc.profile, "collisions");
    collision_phase(p, st, sc);
  }
  StepSample s;
  {
    ScopedPhase ph(sc.profile, "stats");
    s = stats_phase(p, st, sc, due);
  }
  if (st.step < p.steps) {
    {
      ScopedPhase ph(sc.profile, "wind_sde");
      wind_sde_phase(p, rng, st, sc.pool);
    }
    ScopedPhase ph(sc.profile, "channel");
    channel_phase(p, rng, users, st, sc.pool);
  }
  return s;
}

}  // namespace mfswarm
