# The airframe study (docs/airframes.md; `scripts/reproduce-paper --airframes`): the paper's line
# at gamma = 10 under the paper's kinetic airframe and under a multirotor's propulsion power
# (airframe.model: rotary_wing, its 30 m loiter), each model with its w_e = 0 baseline and the
# baseline tuned to the same mean-field time-averaged collision fraction (`match:`, the
# comparison "under the same target collision probability"). The rotary baselines loiter as the
# energy-aware swarm does; the `*_hover` baselines are the same swarms hovering
# (airframe.loiter_radius: 0; a w_e = 0 game does not involve the power at all), so that a
# saving splits into what flying instead of hovering gives (hover against loiter baseline) and
# what position gives (loiter baseline against the energy-aware swarm). Keys not given keep
# configs/paper.yaml's value.
geometry:
  num_uavs: 100
sim:
  replications: 50
  seed: 1
output:
  per_replication: false

sweep:
  key: mfg.gamma
  values: [10]
  variants:
    # kinetic (the paper's airframe)
    - name: kinetic
    - name: kinetic_baseline
      set: {costs.w_e: 0}
    - name: kinetic_gust
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1}
    - name: kinetic_gust_matched
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1, costs.w_e: 0}
      match: kinetic_gust
      range: 0.01:1000
    - name: kinetic_collision
      set: {costs.congestion: collision, costs.w_c: 1}
    - name: kinetic_collision_matched
      set: {costs.congestion: collision, costs.w_e: 0}
      match: kinetic_collision
      key: costs.w_c
      range: 0.01:1
    # rotary_wing with its loiter
    - name: rotary
      set: {airframe.model: rotary_wing}
    - name: rotary_baseline
      set: {airframe.model: rotary_wing, costs.w_e: 0}
    - name: rotary_baseline_hover
      set: {airframe.model: rotary_wing, airframe.loiter_radius: 0, costs.w_e: 0}
    - name: rotary_gust
      set: {airframe.model: rotary_wing, costs.congestion: gust, wind.model: ou, wind.theta: 10,
            wind.sigma_u: 1}
    - name: rotary_gust_matched
      set: {airframe.model: rotary_wing, costs.congestion: gust, wind.model: ou, wind.theta: 10,
            wind.sigma_u: 1, costs.w_e: 0}
      match: rotary_gust
      range: 0.01:1000
    - name: rotary_gust_matched_hover
      set: {airframe.model: rotary_wing, airframe.loiter_radius: 0, costs.congestion: gust,
            wind.model: ou, wind.theta: 10, wind.sigma_u: 1, costs.w_e: 0}
      match: rotary_gust
      range: 0.01:1000
    - name: rotary_collision
      set: {airframe.model: rotary_wing, costs.congestion: collision, costs.w_c: 1}
    - name: rotary_collision_matched
      set: {airframe.model: rotary_wing, costs.congestion: collision, costs.w_e: 0}
      match: rotary_collision
      key: costs.w_c
      range: 0.01:1
    - name: rotary_collision_matched_hover
      set: {airframe.model: rotary_wing, airframe.loiter_radius: 0, costs.congestion: collision,
            costs.w_e: 0}
      match: rotary_collision
      key: costs.w_c
      range: 0.01:1
