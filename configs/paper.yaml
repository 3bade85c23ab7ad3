# The scenario of Section IV ("Numerical Results") of Kim, Park, Bennis, Kim, "Massive
# UAV-to-Ground Communication and its Stable Movement Control: A Mean-Field Approach".
# Every key of mfswarm is here. A quoted comment is the paper's wording; "not in the paper" marks
# what mfswarm chose where the paper is silent, and why (docs/model.md). Units are in
# brackets. Loading this file gives exactly the built-in defaults (paper_defaults()).
geometry:
  dims: 1                 # [-] "flying over a line": the first target is the paper's 1-D line
  altitude: 300.0         # [m] "one hundred UAVs are located at the height of 300 m"
  x_min: 0.0              # [m] "a line whose length is 300 m": x in [0, 300]
  x_max: 300.0            # [m]
  y_min: 0.0              # [m] not in the paper (plane only): a 300 m square for plane studies
  y_max: 300.0            # [m]
  num_uavs: 100           # [-] "one hundred UAVs"
  safety_distance: 2.5    # [m] "d_s = 2.5 m"

users:
  center_x: 150.0         # [m] "its center is vertically same to the center of the line space
                          #      where UAV are flying on"
  center_y: 150.0         # [m] not in the paper (plane only): centred in y
  extent: 60.0            # [m] "uniformly distributed on a line of which length is 60m"
  height: 0.0             # [m] "N ground users are concentrated at a disaster hotspot, i.e., h=0"
  types: one              # the paper's game has one population: R-bar averages over every user
  type_count: 2           # not used under types: one (bins: the number of types)
  pairing: random         # not in the paper: "each user is served by a single dedicated UAV";
                          # which one is not said, so pairs are drawn at random (sorted: option)

initial:
  mean_x: 210.0           # [m] "a normal distribution N(210, sqrt(30))"
  mean_y: 150.0           # [m] not in the paper (plane only): centred in y
  std: 5.477225575051661  # [m] sqrt(30), read as the standard deviation (MATLAB's normpdf(x, mu,
                          #     sigma) convention); it gives the initial collision fraction 0.25

wind:
  model: brownian         # "dz_i(t) = (v_i(t) + A) dt + eta_A dW_i(t)", the paper's SDE (1)
  mean_x: -3.0            # [m/s] "A = -3 m/s"
  mean_y: 0.0             # [m/s] not in the paper (plane only): no cross wind
  eta: 0.1                # [m/s^0.5] "eta_A = 0.1"
  theta: 1.0              # [1/s] not in the paper (ou only): gusts decorrelate in about 1 s
  sigma_u: 0.1            # [m/s^1.5] not in the paper (ou only): sigma_u / theta = eta, the same
                          #           long-run spread as brownian
  common_share: 0.0       # [-] "W_i(t) is the standard Wiener process, which is identical and
                          #     independent among UAVs": no common gust

channel:
  scenario: umi_av        # "the urban-micro UAV channel model provided by the 3GPP" (TR 36.777)
  carrier_ghz: 2.0        # [GHz] "f_c = 2 GHz"
  tx_power_dbm: 23.0      # [dBm] "P_u = 23 dBm"
  noise_dbm_per_hz: -173.0  # [dBm/Hz] "N_o = -173 dbm/Hz"
  bandwidth_mode: shared  # "B = 20/N MHz": a total of 20 MHz split equally among the N UAVs
  bandwidth_total_hz: 2.0e+07  # [Hz] the 20 MHz of "B = 20/N MHz"
  bandwidth_per_uav_hz: 2.0e+05  # [Hz] per_uav mode only: 20 MHz / 100, the paper's value
  shadowing: paper        # "the shadow fading standard deviation 8 dB" for every link
  shadow_sigma_db: 8.0    # [dB] "8 dB"
  fading: rayleigh        # "g_i(t) is the fading coefficient": not specified; Rayleigh, mean one
  hermite_nodes: 20       # [-] not in the paper: Gauss-Hermite nodes of the shadowing average,
                          #     exact to about 1e-12 relative
  user_nodes: 16          # [-] not in the paper: Gauss-Legendre nodes of the user average,
                          #     exact to about 1e-12 for the smooth rate
  consistency: independent  # simulator only: the paper draws every link afresh each step;
                          #     spatial: 3GPP TR 38.901 7.6.3 along each UAV's path

costs:
  w_e: 1.0                # [-] "w_e = 1"
  w_f: 1.0                # [-] "w_f = 1"
  a_e: 0.0                # [W] "a_e = 0"
  a_m: 1.0                # [kg] "a_m = 1"
  rate_unit: 1.0e+06      # [bit/s] not in the paper: rates enter the cost in Mbit/s; in bit/s the
                          #         energy term is about 3e-7 and plays no role (docs/model.md section 5)
  congestion: none        # not in the paper's equations: the literal model, no collision-aware
                          # coupling (gust and collision are docs/model.md section 7's options)
  w_c: 1.0                # [-] collision coupling only: Lagrange multiplier of constraint (3)
  collision_width: 1.25   # [m] collision coupling only: d_s / 2
  baseline: min_norm      # the baseline is "a flocking algorithm with w_e = 0"; w_e = 0 has a
                          # continuum of equilibria: the least-norm one (pure wind drift)

airframe:
  model: kinetic          # "e_m = 1/2 a_m v^2": hovering costs nothing (rotary_wing: a multirotor's
                          # propulsion power, configs/paper_rotary.yaml, docs/airframes.md)
  # rotary_wing only, Zeng, Xu and Zhang 2019, Table I:
  blade_power: 79.86      # [W] P0, blade profile power in hover
  induced_power: 88.63    # [W] P_i, induced power in hover
  tip_speed: 120.0        # [m/s] U_tip, rotor blade tip speed
  induced_velocity: 4.03  # [m/s] v0, mean rotor induced velocity in hover
  drag_ratio: 0.6         # [-] d0, fuselage drag ratio
  air_density: 1.225      # [kg/m^3] rho
  rotor_solidity: 0.05    # [-] s
  rotor_area: 0.503       # [m^2] A, rotor disc area
  max_airspeed: 30.0      # [m/s] not in Zeng et al.: a small multirotor's top speed
  loiter_radius: 30.0     # [m] not in Zeng et al.: a UAV holds its place by circling, the swarm in
                          #     one phase; 0 hovers (a relaxed control, docs/airframes.md)
  max_acceleration: 5.0   # [m/s^2] not in Zeng et al.: about 27 degrees of tilt

time:
  horizon: 40.0           # [s] not in the paper's text: the figures' time axes reach about 40 s

mfg:
  gamma: 10.0             # [1/m^2] "our algorithm with gamma = 10" (the headline); the figures
                          #         also show gamma = 0.1 and 1 (sweep mfg.gamma)
  beta: 0.5               # [-] "beta = 0.5"
  dx: 0.5                 # [m] not in the paper ("MATLAB PDE solver"): with WENO5 the pure
                          #     drift-diffusion std is within 0.1% at T = 40 s
  dt: 0.05                # [s] not in the paper: CFL |A| dt / dx = 0.3
  scheme: weno5           # not in the paper: low numerical diffusion; first-order upwinding
                          # spreads the swarm by numerical diffusion alone (docs/model.md section 12)
  iteration: anderson     # not in the paper: Anderson acceleration of the HJB-FPK fixed point
  tolerance: 1.0e-06      # [-] not in the paper: the fixed-point tolerance of docs/model.md section 10
  max_iterations: 300     # [-] not in the paper
  damping: 0.5            # [-] not in the paper: Picard relaxation, used by iteration: picard
  anderson_window: 10     # [-] docs/model.md section 10: a window of 10
  anderson_mixing: 1.0    # [-] initial mixing, halved down to 0.1 whenever the residual grows
                          #     (docs/model.md sections 10 and 12: mixing near 0.1 converges)
  control_tolerance: 1.0e-12  # [-] not in the paper: residual of the Proposition 1 control solve
  control_max_iterations: 500  # [-] not in the paper
  table_every: 1          # [steps] not in the paper: the policy table keeps every time level (the
                          #         plane at dx = 1 m needs 4 to stay within 4 GB of memory)
  plain_mixing: 0         # [-] not in the paper: in the plane, the step of the levels between
                          #     Anderson's coarse levels; 0 = anderson_mixing
  coarse_grids: 0         # [-] not in the paper: 0 starts from v = 0; k > 0 solves the grids 2^k,
                          #     .., 2 times coarser first, each the start of the next
  checkpoint_every: 0     # [steps] not in the paper: the density is kept at every k-th level and
                          #     recomputed in between; 0 = every level up to 1024 levels, beyond
                          #     them k = ceil(sqrt(levels)) (memory of long horizons)
  velocity_storage: auto  # not in the paper: the plane's control iterate in double or single
                          #     precision; auto = single beyond 1024 levels (memory of long horizons)

sim:
  dt: 0.05                # [s] not in the paper: the solver's step
  replications: 50        # [-] not in the paper: 95% confidence intervals over 50 swarms
  seed: 1                 # [-] not in the paper: the Philox key; same seed, same data
  control: table          # the MF policy v*(t, x) of Proposition 1, read from the solved table
  local_rate: expected    # control: local only: "own location and channel states" with R-bar
  collision_every: 1      # [steps] not in the paper: the collision fraction at every step
  collision_engine: auto  # not in the paper: FCL broadphase (spheres of radius d_s / 2) for N <= 200,
                          # else the exact counts of sort (line) or grid (plane)
  snapshot_every: 0       # [steps] not in the paper: no position snapshots
  cs_alignment: 1.0       # [m^(2 beta)/s] control: cucker_smale only: alignment strength K_a
  cs_repulsion: 0.0       # [m^(2 theta)/s^2] control: cucker_smale only: no Cucker-Dong repulsion
  cs_repulsion_exponent: 1.5  # [-] control: cucker_smale only: repulsive force ~ 1 / r^2
  cs_velocity_std: 0.5    # [m/s] control: cucker_smale only: initial velocity std per axis
  cs_method: auto         # control: cucker_smale only: exact pair sums up to 10000 UAVs, else the
                          #     alignment on a mesh (the line, no repulsion)

output:
  compression: 4          # [-] not in the paper: gzip level 4 of the HDF5 datasets
  per_replication: true   # not in the paper: keep each replication's series besides mean and CI
