# The plane study behind `scripts/reproduce-paper --plane`: configs/paper_plane.yaml's scenario
# (300 m x 300 m, users on the 60 m disc at (150, 150), the initial Gaussian at (210, 150) with std
# sqrt(30) m per axis, wind (-3, 0) m/s, dx = 2 m), gamma in {0.1, 1, 10}, for the literal model and
# the two collision-aware couplings, each with its w_e = 0 baseline. The baselines sweep more
# settings than the MF points, so that each MF point's time-averaged collision fraction is
# bracketed and the saving "under the same target collision probability" can be read off by
# interpolation (scripts/figures.py). The `*_matched` variants make that comparison directly: each
# is the baseline family with its key tuned (`mfswarm tune`'s search, warm-started) until its
# mean-field time-averaged collision fraction equals that of one MF point; claim 4 is reported
# from them. Keys not given keep configs/paper.yaml's value.
geometry:
  dims: 2             # the plane (x, y)
  num_uavs: 100       # "one hundred UAVs"
mfg:
  dx: 2.0             # [m] as configs/paper_plane.yaml
sim:
  replications: 50    # Monte Carlo replications per point; 95% CIs in every figure
  snapshot_every: 20  # positions every 20 steps (1 s) for the density snapshots
  collision_engine: grid  # exact, and the fastest in the plane
  seed: 1

sweep:
  key: mfg.gamma
  values: [0.1, 1, 10]                 # "gamma in {0.1, 1, 10}"
  variants:
    - name: literal                    # the paper's equations, low-diffusion numerics
    - name: literal_baseline           # "flocking algorithm with w_e = 0"
      set: {costs.w_e: 0}
    - name: gust                       # flocking cost on actual (gusty) velocities
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1}
    - name: gust_baseline
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1, costs.w_e: 0}
      values: [0.001, 0.003, 0.01, 0.1, 1, 10, 100, 1000]   # down to 1e-3: the gust points at gamma = 0.1, 1 collide more than gamma = 0.01
    - name: collision                  # Lagrangian relaxation of the collision constraint
      set: {costs.congestion: collision, costs.w_c: 1}
    - name: collision_baseline
      set: {costs.congestion: collision, costs.w_e: 0}
      key: costs.w_c
      values: [0.1, 0.3, 1, 3]
    - name: gust_matched               # gust_baseline with gamma tuned to each gust point's MF
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1, costs.w_e: 0}
      match: gust                      #   time-averaged collision fraction
      range: 0.0001:1000
    # No collision_matched in the plane: the collision baselines at w_c = 0.3 and 1 bracket the
    # collision points (the interpolated saving at equal collision fraction), and a tune of w_c
    # solves collision baselines of 9 to 106 iterations each (w_c = 3: 955 s at dx = 2 m).
