# The long-horizon plane study behind `scripts/reproduce-paper --plane-long` (docs/plane_long.md):
# does the collision fraction fall below 0.005 when the horizon grows to 400 s, and at what
# energy per bit? configs/paper_plane.yaml's scenario at dx = 2 m, T = 400 s, for the literal
# model, `gust` (gamma varied) and `collision` (w_c varied), with their w_e = 0 baselines where
# these converge.
#
# Two winds. Under the paper's mean wind (-3, 0) m/s the swarm starting at x = 210 m reaches the
# domain's wall at x = 0 after about 70 s and piles up against it (variants `wind_*`); that is
# the paper's scenario taken literally to a long horizon. The calm variants (every other one)
# set the mean wind to 0, so the swarm stays above its users and only the model moves it. The
# `*_t200` variants repeat three calm points at T = 200 s, to compare both horizons over their
# common first 200 s (the terminal condition psi(T) = 0 is the only difference). `collision`
# under the paper's wind is left out: against the wall its solve diverged on a 15 m test grid.
#
# The solver's step is 0.2 s (0.05 s in paper_plane.yaml): at T = 40 s it moves the literal
# model's time-averaged MF collision fraction by 0.08% (0.049132 against 0.049169, docs/
# plane_long.md), and makes each solve a quarter of the work. The table keeps every level (0.2 s).
# The agents step at sim.dt = 0.05 s. Keys not given keep configs/paper.yaml's value.
geometry:
  dims: 2             # the plane (x, y)
  num_uavs: 100       # "one hundred UAVs"
time:
  horizon: 400        # [s] ten times the paper's 40 s
mfg:
  dx: 2.0             # [m]
  dt: 0.2             # [s] see above
  table_every: 1      # [steps] every level (0.2 s)
sim:
  dt: 0.05            # [s] the agents' Euler-Maruyama step
  replications: 20    # Monte Carlo replications per point; 95% CIs
  snapshot_every: 200 # positions every 10 s, for the density snapshots
  collision_engine: grid
  seed: 1
output:
  per_replication: false

sweep:
  key: mfg.gamma
  values: [10]
  variants:
    # In the order they run: the cheap and the telling first (the literal model converges in
    # about 7 iterations and `gust` in 50-170 at this horizon).
    # Calm: no mean wind.
    - name: literal
      set: {wind.mean_x: 0}
    - name: literal_baseline
      set: {wind.mean_x: 0, costs.w_e: 0}
    # The paper's mean wind (-3, 0) m/s.
    - name: wind_literal
    - name: gust
      set: {wind.mean_x: 0, costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1}
      values: [10, 1]
    # T = 200 s, to compare both horizons over their common first 200 s.
    - name: literal_t200
      set: {wind.mean_x: 0, time.horizon: 200}
    - name: gust_t200
      set: {wind.mean_x: 0, costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1, time.horizon: 200}
    # `collision` at w_c = 1 with its baseline and its T = 200 s twin, then w_c = 3.
    # From Anderson's default start (mixing 1.0, v = 0) both w_c = 1 points stopped at 300
    # iterations unconverged (velocity residuals 9e-3 and 0.15); at 6 m cells mixing 0.2 took 95
    # iterations against the default's 152. So this family starts Anderson at 0.2 and from the
    # solution on 4 m cells (mfg.coarse_grids: 1).
    - name: collision
      set: {wind.mean_x: 0, costs.congestion: collision, mfg.anderson_mixing: 0.2, mfg.coarse_grids: 1}
      key: costs.w_c
      values: [1]
    - name: collision_baseline
      set: {wind.mean_x: 0, costs.congestion: collision, costs.w_e: 0, mfg.anderson_mixing: 0.2, mfg.coarse_grids: 1}
      key: costs.w_c
      values: [1]
    - name: collision_t200
      set: {wind.mean_x: 0, costs.congestion: collision, costs.w_c: 1, time.horizon: 200, mfg.anderson_mixing: 0.2, mfg.coarse_grids: 1}
    - name: collision_strong
      set: {wind.mean_x: 0, costs.congestion: collision, mfg.anderson_mixing: 0.2, mfg.coarse_grids: 1}
      key: costs.w_c
      values: [3]
    # w_c = 0.3, since w_c = 3 stalled at a velocity residual of 0.4 for 300 iterations. w_c = 3
    # has no baseline here: at w_c = 1 the baseline did not converge on 2 m or 6 m cells, and at
    # w_c = 3 the coupled point itself did not (docs/plane_long.md).
    - name: collision_weak
      set: {wind.mean_x: 0, costs.congestion: collision, mfg.anderson_mixing: 0.2, mfg.coarse_grids: 1}
      key: costs.w_c
      values: [0.3]
    - name: gust_baseline
      set: {wind.mean_x: 0, costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1, costs.w_e: 0}
      values: [10, 1]
    - name: wind_gust
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1}
