#include <cmath>

#include "mfswarm/config/scenario.hpp"

namespace mfswarm {

// Every default with its reason. Section IV of Kim, Park, Bennis, Kim unless said otherwise.
Scenario paper_defaults() {
  Scenario s;
  Geometry& g = s.geometry;
  g.dims = 1;          // "flying over a line whose length is 300 m"
  g.altitude = 300.0;  // "located at the height of 300 m"
  g.x_min = 0.0;       // the line [0, 300] m
  g.x_max = 300.0;
  g.y_min = 0.0;  // not in the paper: a square of the same size for plane studies
  g.y_max = 300.0;
  g.num_uavs = 100;         // "one hundred UAVs"
  g.safety_distance = 2.5;  // "d_s = 2.5 m"

  Users& u = s.users;
  u.center_x = 150.0;  // "its center is vertically same to the center of the line space"
  u.center_y = 150.0;
  u.extent = 60.0;              // "uniformly distributed on a line of which length is 60m"
  u.height = 0.0;               // users on the ground, "h = 0"
  u.types = UserTypes::one;     // the paper's game: one population, R-bar over every user
  u.type_count = 2;             // `bins` only: two halves of the user mass
  u.pairing = Pairing::random;  // not in the paper: random pairing, no UAV knows a better one

  InitialDensity& m0 = s.initial;
  m0.mean_x = 210.0;  // "N(210, sqrt(30))"
  m0.mean_y = 150.0;  // not in the paper: centred in y
  m0.std = std::sqrt(
      30.0);  // read as the standard deviation (MATLAB's normpdf(x, mu, sigma)
              // convention); it gives the initial collision fraction 0.25 (docs/model.md section 2)

  Wind& w = s.wind;
  w.model = WindModel::brownian;  // the paper's SDE (1)
  w.mean_x = -3.0;                // "A = -3 m/s"
  w.mean_y = 0.0;
  w.eta = 0.1;           // "eta_A = 0.1"
  w.theta = 1.0;         // not in the paper (OU only): gusts decorrelate in about 1 s
  w.sigma_u = 0.1;       // sigma_u / theta = eta: the same long-run spread as brownian
  w.common_share = 0.0;  // "identical and independent among UAVs"

  Channel& c = s.channel;
  c.scenario = ChannelScenario::umi_av;      // "urban-micro UAV channel model provided by the 3GPP"
  c.carrier_ghz = 2.0;                       // "f_c = 2 GHz"
  c.tx_power_dbm = 23.0;                     // "P_u = 23 dBm"
  c.noise_dbm_per_hz = -173.0;               // "N_o = -173 dbm/Hz"
  c.bandwidth_mode = BandwidthMode::shared;  // "B = 20/N MHz"
  c.bandwidth_total_hz = 20e6;
  c.bandwidth_per_uav_hz = 200e3;       // per_uav mode: the paper's 20 MHz / 100
  c.shadowing = ShadowingModel::paper;  // "the shadow fading standard deviation 8 dB"
  c.shadow_sigma_db = 8.0;
  c.fading = FadingModel::rayleigh;  // "g_i(t) is the fading coefficient": Rayleigh, mean one
  c.hermite_nodes = 20;              // shadowing average exact to ~1e-12 relative
  c.user_nodes = 16;                 // user average exact to ~1e-12 for the smooth rate
  // The paper draws every link afresh each step ("g_i(t)", no correlation in time); `spatial`
  // is the 3GPP TR 38.901 section 7.6.3 alternative, an extension.
  c.consistency = ChannelConsistency::independent;

  Costs& k = s.costs;
  k.w_e = 1.0;        // "w_e = 1"
  k.w_f = 1.0;        // "w_f = 1"
  k.a_e = 0.0;        // "a_e = 0"
  k.a_m = 1.0;        // "a_m = 1"
  k.rate_unit = 1e6;  // not in the paper: Mbit/s makes energy matter (docs/model.md section 5)
  k.congestion = Congestion::none;           // the literal model
  k.w_c = 1.0;                               // `collision` coupling only
  k.collision_width = 1.25;                  // `collision` coupling only: d_s / 2
  k.baseline = BaselineSelection::min_norm;  // w_e = 0: the least-norm equilibrium (wind drift)

  // The paper's airframe; the rotary-wing values are Zeng, Xu and Zhang's (IEEE Trans. Wireless
  // Commun. 18(4), 2019, Table I) unless said otherwise.
  AirframeSpec& a = s.airframe;
  a.model = AirframeModel::kinetic;  // "e_m = 1/2 a_m v^2"
  a.blade_power = 79.86;             // P0 = delta / 8 rho s A Omega^3 R^3
  a.induced_power = 88.63;           // P_i = (1 + k) W^(3/2) / sqrt(2 rho A), W = 20 N
  a.tip_speed = 120.0;               // U_tip = Omega R
  a.induced_velocity = 4.03;         // v0 = sqrt(W / (2 rho A))
  a.drag_ratio = 0.6;                // d0
  a.air_density = 1.225;             // rho
  a.rotor_solidity = 0.05;           // s
  a.rotor_area = 0.503;              // A
  a.max_airspeed = 30.0;             // not in Zeng et al.: a small multirotor's top speed
  a.loiter_radius = 30.0;            // not in Zeng et al.: the smallest round radius whose loiter
                           // keeps the game's power curve convex (25 m is; docs/airframes.md)
  a.max_acceleration = 5.0;  // not in Zeng et al.: about 27 degrees of tilt

  s.horizon = 40.0;  // not in the paper: the figures' time axes reach about 40 s

  Mfg& f = s.mfg;
  f.gamma = 10.0;  // "gamma = 10" for the headline; the study sweeps {0.1, 1, 10}
  f.beta = 0.5;    // "beta = 0.5"
  f.dx = 0.5;      // with WENO5, pure drift-diffusion std within 0.1% at T = 40 s
  f.dt = 0.05;     // CFL |A| dt / dx = 0.3
  f.scheme = FpkScheme::weno5;
  f.iteration = Iteration::anderson;
  f.tolerance = 1e-6;
  f.max_iterations = 300;
  f.damping = 0.5;
  f.anderson_window = 10;   // docs/model.md section 10: a window of 10
  f.anderson_mixing = 1.0;  // start undamped; halved down to 0.1 (docs/model.md section 10)
                            // whenever the residual grows: 8 iterations instead of 11
  f.control_tolerance = 1e-12;
  f.control_max_iterations = 500;
  f.table_every = 1;       // every level: the table is the solution
  f.plain_mixing = 0.0;    // as anderson_mixing
  f.coarse_grids = 0;      // start from v = 0 on the grid itself
  f.checkpoint_every = 0;  // every level up to 1024 levels, beyond them checkpoints
  f.velocity_storage = VelocityStorage::automatic;  // single precision beyond 1024 levels

  Sim& m = s.sim;
  m.dt = 0.05;  // the solver's step
  m.replications = 50;
  m.seed = 1;
  m.control = ControlMode::table;
  m.local_rate = LocalRate::expected;
  m.collision_every = 1;
  m.collision_engine = CollisionEngine::automatic;  // FCL (the design card's) for small swarms
  m.snapshot_every = 0;
  m.cs_alignment = 1.0;           // a relaxation rate K_a psi(0) = gamma^beta / s at short range
  m.cs_repulsion = 0.0;           // the classic flock; Cucker–Dong's repulsion is opt-in
  m.cs_repulsion_exponent = 1.5;  // a force ~ 1 / r^2
  m.cs_velocity_std = 0.5;        // [m/s]
  m.cs_method = CsMethod::automatic;

  s.output.compression = 4;
  s.output.per_replication = true;
  return s;
}

double bandwidth_per_uav(const Scenario& s) {
  return s.channel.bandwidth_mode == BandwidthMode::shared
             ? s.channel.bandwidth_total_hz / s.geometry.num_uavs
             : s.channel.bandwidth_per_uav_hz;
}

}  // namespace mfswarm
