# The study behind `scripts/reproduce-paper`: the paper's Section IV (configs/paper.yaml's values
# for every key not set here), gamma in {0.1, 1, 10}, for the literal model, its first-order
# upwind artefact, and the two collision-aware couplings, each with its w_e = 0 baseline.
# The baselines sweep more settings than the MF points, so that each MF point's time-averaged
# collision fraction is bracketed and the saving "under the same target collision probability"
# can be read off by interpolation (scripts/figures.py). The `*_matched` variants make that
# comparison directly: each is the baseline family with its key tuned (`mfswarm tune`'s search)
# until its mean-field time-averaged collision fraction equals that of one MF point; claim 4 is
# reported from them.
geometry:
  num_uavs: 100       # "one hundred UAVs"
sim:
  replications: 50    # Monte Carlo replications per point; 95% CIs in every figure
  snapshot_every: 20  # positions every 20 steps (1 s) for the empirical heat maps of Fig. 2
  seed: 1
output:
  per_replication: false  # means, CIs and per-replication summaries suffice for the figures; the
                          # R x nt series would make each point's file 3 MB (paper.yaml keeps them)

sweep:
  key: mfg.gamma
  values: [0.1, 1, 10]                 # "gamma in {0.1, 1, 10}"
  variants:
    - name: literal                    # the paper's equations, low-diffusion numerics
    - name: literal_baseline           # "flocking algorithm with w_e = 0"
      set: {costs.w_e: 0}
    - name: upwind                     # the same equations, first-order upwind FPK
      set: {mfg.scheme: upwind}
    - name: gust                       # flocking cost on actual (gusty) velocities
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1}
    - name: gust_baseline
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1, costs.w_e: 0}
      values: [0.01, 0.03, 0.1, 0.3, 1, 3, 10, 30, 100]
    - name: collision                  # Lagrangian relaxation of the collision constraint
      set: {costs.congestion: collision, costs.w_c: 1}
    - name: collision_wc               # the collision coupling at gamma = 10 with w_c varied: a
      set: {costs.congestion: collision, mfg.gamma: 10}   # family of its own in the Pareto figure
      key: costs.w_c
      values: [0.1, 0.3, 1, 3]
    - name: collision_baseline
      set: {costs.congestion: collision, costs.w_e: 0}
      key: costs.w_c
      values: [0.03, 0.1, 0.2, 0.3, 0.5, 1]   # brackets the MF points; w_c >= 3 does not converge in 300 iterations
    - name: gust_matched               # gust_baseline with gamma tuned to each gust point's MF
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1, costs.w_e: 0}
      match: gust                      #   time-averaged collision fraction
      range: 0.01:1000
    - name: collision_matched          # collision_baseline with w_c tuned to each collision point's
      set: {costs.congestion: collision, costs.w_e: 0}
      match: collision
      key: costs.w_c
      range: 0.01:1                    # the baselines above converge up to w_c = 1
