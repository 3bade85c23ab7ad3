#pragma once
// One time step of one replication as a short list of named, timed phases (STYLE.md habit 4):
//   control    v_i = v*(t_k, z_i) (table), Proposition 1 with the UAV's own rate (local), 0, or
//              one explicit step of the Cucker–Smale velocity ODE from v(t_{k-1}) (cucker_smale)
//   collisions exact pair count of z(t_k) (every sim.collision_every steps)
//   stats      the per-step figures at t_k
//   wind_sde   Euler–Maruyama from t_k to t_{k+1} under the wind model, reflecting edges
//   channel    LOS state, shadowing and fading of every link at t_{k+1}; rate and large-scale rate
//              (`spatial`: the LOS state and shadowing evolve with the distance moved)
// Everything is allocated before the loop: StepParams is read-only and shared by all threads,
// SwarmState and StepScratch belong to one replication (one worker). A phase may split its UAVs
// into slabs (slab_pool.hpp) over a SlabPool; its results do not depend on the pool.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "mfswarm/airframe/hamiltonian.hpp"
#include "mfswarm/channel/channel.hpp"
#include "mfswarm/config/scenario.hpp"
#include "mfswarm/core/profile.hpp"
#include "mfswarm/core/rng.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/sim/collisions.hpp"
#include "mfswarm/sim/slab_pool.hpp"
#include "mfswarm/sim/swarm_state.hpp"

namespace mfswarm {

// Everything a step needs, derived once from a Scenario (and the policy table).
struct StepParams {
  const Scenario* scenario = nullptr;
  const PolicyTable* policy = nullptr;  // null for control `none`
  ChannelParams channel;
  CollisionDomain domain;
  int n = 0, dims = 1;
  int steps = 0;    // time steps; samples t_k = k dt for k = 0 .. steps [-]
  double dt = 0.0;  // [s]

  // Wind (Scenario::wind): brownian dz = (v + A) dt + eta sqrt(dt) xi; ou: the exact joint
  // Gaussian transition of (u, z) over a step with v held (docs/model.md section 3):
  // u' = A + (u - A) e^{-theta dt} + q xi, z' = z + (v + A) dt + g (u - A) + b q xi + r xi2;
  // each xi = sqrt(rho) xi_common + sqrt(1 - rho) xi_i.
  bool ou = false;
  double ou_decay = 0.0;           // e^{-theta dt} [-]
  double noise = 0.0;              // q: eta sqrt(dt) [m] (brownian) or the OU transition std [m/s]
  double ou_gust_gain = 0.0;       // g = (1 - e^{-theta dt}) / theta [s]
  double ou_noise_gain = 0.0;      // b = tanh(theta dt / 2) / theta: E[dz noise | u noise] [s]
  double ou_position_noise = 0.0;  // r = sigma_u theta^-1.5 sqrt(tau - 2 tanh(tau / 2)) [m]
  double share_common = 0.0;       // sqrt(rho) [-]
  double share_own = 1.0;          // sqrt(1 - rho) [-]

  // Energy: e_i = 1/2 a_m |v_i|^2 + P_u + a_e [W] (kinetic) or P(|v_i|, n) + P_u + a_e
  // (rotary_wing, v_i the whole airspeed vector with the loiter's part), per bit e_i / R_i [J/bit].
  double a_m = 0.0, power_w = 0.0;  // [kg], P_u + a_e [W]
  // The airframe (airframe/flight_model.hpp): the seam for `local` control; for rotary_wing its
  // power at the loiter's load factor, the loiter (every UAV's common offset from its position
  // r e(theta(t)) and circling velocity; positions in the state are the circles' centres) and
  // the acceleration limit: each step the centre's velocity changes by at most accel_budget,
  // max_acceleration dt less the loiter's own turn 2 V_l sin(omega dt / 2), so that the whole
  // control velocity changes by at most max_acceleration dt.
  std::shared_ptr<const FlightModel> flight;
  std::shared_ptr<const Hamiltonian> hamiltonian;
  bool rotary = false;
  RotorPowerAt rotor_power;   // [W]
  Loiter loiter;              // inactive without a loiter
  double accel_budget = 0.0;  // [m/s]; 0 = no limit (kinetic)

  // Policy table extent: cell centres +- half a cell, and its last time [m], [s].
  double table_lo[2] = {0, 0}, table_hi[2] = {0, 0}, table_t_end = 0.0;

  // The link budget tabulated on d2d (link_budget() costs several logarithms per call): per node
  // PL_LOS, PL_NLOS [dB] and P_LOS [-], interleaved (nodes x 3), at d2d = k * link_step (0.1 m,
  // or 0.15 m for a 10 km RMa-AV domain). Linear interpolation errs on the path losses
  // a + k log10 d3D by < link_step^2 / 8 * k / (ln 10 H^2) with H = h - h_user and k <= 36.6
  // dB/decade in every model, i.e. < 2 (link_step / H)^2 dB (4e-5 dB at H = 22.5 m, 5e-4 dB for
  // RMa-AV at H = 10 m); where RMa-AV's NLOS max switches (low h) by < 4e-3 dB more. P_LOS errs
  // by < link_step / d1 (d1 >= 18 m) in the one interval holding its kink at d1.
  std::vector<double> link_table;
  double link_step = 0.0;     // [m]
  double sigma_los_db = 0.0;  // shadowing std of a LOS / NLOS link [dB]
  double sigma_nlos_db = 0.0;

  // channel.consistency (docs/model.md section 9); under `spatial` the inverse correlation
  // distances of the LOS-state latent and of the shadowing in LOS and NLOS [1/m], and
  // Phi^-1(P_LOS) at the link table's nodes (clamped to +-10): LOS is g < its linear
  // interpolation, which is off Phi(g) < P_LOS(d2D) in probability by < link_step / d1 in the
  // interval holding d1 (as the P_LOS column) and by < 3e-5 elsewhere, most just beyond d1.
  ChannelConsistency consistency = ChannelConsistency::independent;
  double inv_corr_los_state = 0.0, inv_corr_shadow_los = 0.0, inv_corr_shadow_nlos = 0.0;
  std::vector<double> los_quantile;  // [-] (nodes)

  // `cucker_smale` control (docs/model.md section 9): v_i(t_k) = v_i(t_{k-1}) + dt [(K_a / N)
  // sum_j psi_ij (v_j - v_i) + K_r sum_{j != i} (z_i - z_j) / r_ij^(2 theta)] at the positions
  // z(t_k), psi_ij = (1/gamma + r_ij^2)^-beta. With repulsion the pairs that come within the
  // near radius during the step are flown in sub-steps instead (cucker_smale_near.cpp).
  bool cucker_smale = false;
  double cs_inv_gamma = 0.0;     // 1 / mfg.gamma [m^2]
  double cs_beta = 0.0;          // mfg.beta [-]
  double cs_theta = 0.0;         // sim.cs_repulsion_exponent [-]
  double cs_align_gain = 0.0;    // dt K_a / N [m^(2 beta)]
  double cs_repulse_gain = 0.0;  // dt K_r [m^(2 theta)/s]; 0: no repulsion
  double cs_repulsion = 0.0;     // K_r [m^(2 theta)/s^2]
  // The near radius R [m]: a pair's radial stiffness omega^2 = 2 (2 theta - 1) K_r r^-2theta makes
  // dt omega = kCsFarStiffness at R. The kick leaves out the repulsion of the pairs closer than R.
  double cs_near_radius = 0.0;
  // sim.cs_method: the alignment on the mesh (cucker_smale_mesh.cpp), cells of cs_mesh_step so
  // that a pair's kernel errs by at most kCsMeshTolerance psi(0): step^2 beta gamma / 2 <= it.
  bool cs_mesh = false;
  double cs_mesh_step = 0.0;  // [m]

  // `local` control with local_rate = expected: the UAV's own-link E[R] tabulated on d2d (under a
  // loiter the orbit average at the centre's d2d, as the game has it).
  std::vector<double> own_expected_rate;  // [bit/s] (nodes), at d2d = k * d2d_step
  double d2d_step = 0.0;                  // [m]

  // Throws nothing: the Scenario is validated, `channel` comes from ChannelParams::from.
  static StepParams make(const Scenario& s, const PolicyTable* policy, const ChannelParams& c);
};

// The mesh's bound on one pair's kernel error, relative to psi(0) = gamma^beta [-].
inline constexpr double kCsMeshTolerance = 1e-4;
// dt omega of a pair's repulsion at the near radius, omega^2 its radial stiffness [-].
inline constexpr double kCsFarStiffness = 0.1;

// Correlation distances of the spatially consistent channel [m]: shadowing in LOS and NLOS (3GPP
// TR 38.901 Table 7.5-6 Part-1, SF) and the LOS/NLOS state (Table 7.6.3.1-2).
struct CorrelationDistances {
  double shadow_los = 0.0, shadow_nlos = 0.0, los_state = 0.0;
};
CorrelationDistances correlation_distances(ChannelScenario scenario);

// The tabulated link budget at horizontal distance d2d (held at the table's last node beyond it).
LinkBudget tabulated_budget(const StepParams& p, double d2d);

// What the stats phase measures at one sample time (one replication).
struct StepSample {
  bool collisions_counted = false;
  double collision_fraction = 0.0;  // 2 pairs / N^2 [-]
  double uavs_in_collision = 0.0;   // fraction of UAVs with a neighbour closer than d_s [-]
  double min_distance = 0.0;        // [m]
  double epb_mean = 0.0;            // mean_i e_i / R_i [J/bit]
  double epb_swarm = 0.0;           // sum_i e_i / sum_i R_i [J/bit]
  double epb_median = 0.0;          // median_i e_i / R_i [J/bit]
  double mean_rate = 0.0;           // [bit/s]
  double mean_speed = 0.0;          // mean |v_i| [m/s]
  double mean_x = 0.0;              // swarm centre x [m]
  double var_x = 0.0;               // variance of x over UAVs [m^2]
};

// Scratch of the median over UAVs on the slab pool (median_select.cpp).
struct MedianScratch {
  std::vector<std::uint32_t> hist;        // per slab, a histogram of the keys (slabs x bins)
  std::vector<std::uint64_t> keys, pick;  // order-preserving keys; the middle bins' keys (N)
  std::vector<std::array<std::uint64_t, 2>> span;  // per slab: key range, then offset in pick
  void allocate(int n);
};

// Per-replication scratch, allocated once.
struct StepScratch {
  std::unique_ptr<CollisionCounter> counter;
  std::vector<std::uint8_t> in_collision;   // (N)
  std::vector<double> epb;                  // e_i / R_i [J/bit] (N)
  std::vector<int> order;                   // closest-pair sweep (N)
  std::vector<std::array<double, 5>> sums;  // per-slab partial sums of the stats phase
  MedianScratch median;                     // the energy-per-bit median
  CollisionCount last_count;
  Profile profile;
  SlabPool* pool =
      nullptr;  // slabs of every phase run here (null: one thread); set before allocate

  void allocate(const StepParams& p);
};

// The common loiter offset and circling velocity at step k (zero without a loiter) [m], [m/s].
struct LoiterState {
  double ox = 0.0, oy = 0.0, lx = 0.0, ly = 0.0;
};
LoiterState loiter_at(const StepParams& p, int k);

// The phases (also used one by one by the benchmarks and tests).
void control_phase(const StepParams& p, const UserLinks& users, SwarmState& st,
                   SlabPool* pool = nullptr);
CollisionCount collision_phase(const StepParams& p, SwarmState& st, StepScratch& scratch);
StepSample stats_phase(const StepParams& p, const SwarmState& st, StepScratch& scratch,
                       bool counted);
// t_k -> t_{k+1}; under `cucker_smale` with repulsion the control's drift is the displacement
// the control phase flew (SwarmState::cs_dx), so control_phase comes first in every step.
void wind_sde_phase(const StepParams& p, const Rng& rng, SwarmState& st, SlabPool* pool = nullptr);
void channel_phase(const StepParams& p, const Rng& rng, const UserLinks& users, SwarmState& st,
                   SlabPool* pool = nullptr);

// control, collisions (when due), stats at t_k; then, unless k is the last sample, wind_sde and
// channel to t_{k+1}. Each phase is timed into scratch.profile.
StepSample step(const StepParams& p, const Rng& rng, const UserLinks& users, SwarmState& st,
                StepScratch& scratch);

}  // namespace mfswarm
