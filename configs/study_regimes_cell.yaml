# Stage 2 of the regime study (docs/regimes.md): the full study of one cell of
# configs/study_regimes.yaml's map, which scripts/regimes.py runs with the cell's keys as --set
# (channel model, altitude, bandwidth, layout, and costs.rate_unit = 5 B so that the energy term
# weighs as much against flocking as at the paper's 200 kHz). At gamma = 10: the literal model
# and the two collision-aware couplings, each flown by the table and by `local` control (each
# UAV's own rate in Proposition 1), against its w_e = 0 baseline at the same setting and its
# matched baseline at equal mean-field reliability.
channel:
  bandwidth_mode: per_uav
  shadowing: 3gpp
sim:
  replications: 20      # 95% CIs; the savings pair replications, so 20 suffice
  snapshot_every: 20    # positions every second, for the density figure of the best cell
output:
  per_replication: false

sweep:
  key: mfg.gamma
  values: [10]
  variants:
    - name: literal
    - name: literal_local
      set: {sim.control: local}
    - name: literal_baseline
      set: {costs.w_e: 0}
    - name: gust
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1}
    - name: gust_local
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1, sim.control: local}
    - name: gust_baseline
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1, costs.w_e: 0}
    - name: gust_matched
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1, costs.w_e: 0}
      match: gust
      range: 0.01:1000
    - name: collision
      set: {costs.congestion: collision, costs.w_c: 1}
    - name: collision_local
      set: {costs.congestion: collision, costs.w_c: 1, sim.control: local}
    - name: collision_baseline
      set: {costs.congestion: collision, costs.w_c: 1, costs.w_e: 0}
    - name: collision_matched
      set: {costs.congestion: collision, costs.w_e: 0}
      match: collision
      key: costs.w_c
      range: 0.01:1
