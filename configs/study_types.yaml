# The user-type study (docs/types.md; `scripts/reproduce-paper --types`): configs/wide_types.yaml
# (the regime map's best `wide` cell: UMi-AV at 25 m, 20 MHz per UAV, users over the whole 300 m
# line) with K = 1 (users.types: one), 2, 4 and 8 bins of equal user mass, under three airframes:
# the paper's (a_m = 1 kg, wind -3 m/s), a light one (a_m = 0.01 kg, no mean wind) and the
# rotary wing. Each K flies the literal model (against the w_e = 0 baseline at the same setting)
# and the `collision` coupling against the w_e = 0 baseline whose w_c is tuned to the same
# mean-field time-averaged collision fraction (`match:`). The baselines do not price energy, so
# they are the same for every K (users.types: one). The grid is twice the paper's (1 m, 0.1 s) to
# keep the 12 matched searches affordable on two cores. Keys not given keep configs/paper.yaml's.
geometry:
  altitude: 25.0          # [m] configs/wide_types.yaml's cell
users:
  extent: 300.0           # [m] users uniform over the whole line
  types: bins             # K bins of equal user mass along x (K per variant)
  type_count: 8           # [-]
channel:
  shadowing: 3gpp
  bandwidth_mode: per_uav
  bandwidth_per_uav_hz: 2.0e+07
mfg:
  dx: 1.0                 # [m] 300 cells
  dt: 0.1                 # [s] 401 levels
sim:
  replications: 30
  seed: 1
output:
  per_replication: false

sweep:
  key: mfg.gamma
  values: [10]
  variants:
    # paper
    - name: paper_baseline
      set: {users.types: one, costs.w_e: 0}
    - name: paper_k1
      set: {users.types: one}
    - name: paper_k1_collision
      set: {users.types: one, costs.congestion: collision, costs.w_c: 1}
    - name: paper_k1_collision_matched
      set: {users.types: one, costs.congestion: collision, costs.w_e: 0}
      match: paper_k1_collision
      key: costs.w_c
      range: 0.01:1
    - name: paper_k2
      set: {users.type_count: 2}
    - name: paper_k2_collision
      set: {users.type_count: 2, costs.congestion: collision, costs.w_c: 1}
    - name: paper_k2_collision_matched
      set: {users.types: one, costs.congestion: collision, costs.w_e: 0}
      match: paper_k2_collision
      key: costs.w_c
      range: 0.01:1
    - name: paper_k4
      set: {users.type_count: 4}
    - name: paper_k4_collision
      set: {users.type_count: 4, costs.congestion: collision, costs.w_c: 1}
    - name: paper_k4_collision_matched
      set: {users.types: one, costs.congestion: collision, costs.w_e: 0}
      match: paper_k4_collision
      key: costs.w_c
      range: 0.01:1
    - name: paper_k8
      set: {users.type_count: 8}
    - name: paper_k8_collision
      set: {users.type_count: 8, costs.congestion: collision, costs.w_c: 1}
    - name: paper_k8_collision_matched
      set: {users.types: one, costs.congestion: collision, costs.w_e: 0}
      match: paper_k8_collision
      key: costs.w_c
      range: 0.01:1
    # light
    - name: light_baseline
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.types: one, costs.w_e: 0}
    - name: light_k1
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.types: one}
    - name: light_k1_collision
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.types: one, costs.congestion: collision, costs.w_c: 1}
    - name: light_k1_collision_matched
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.types: one, costs.congestion: collision, costs.w_e: 0}
      match: light_k1_collision
      key: costs.w_c
      range: 0.01:1
    - name: light_k2
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.type_count: 2}
    - name: light_k2_collision
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.type_count: 2, costs.congestion: collision, costs.w_c: 1}
    - name: light_k2_collision_matched
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.types: one, costs.congestion: collision, costs.w_e: 0}
      match: light_k2_collision
      key: costs.w_c
      range: 0.01:1
    - name: light_k4
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.type_count: 4}
    - name: light_k4_collision
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.type_count: 4, costs.congestion: collision, costs.w_c: 1}
    - name: light_k4_collision_matched
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.types: one, costs.congestion: collision, costs.w_e: 0}
      match: light_k4_collision
      key: costs.w_c
      range: 0.01:1
    - name: light_k8
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.type_count: 8}
    - name: light_k8_collision
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.type_count: 8, costs.congestion: collision, costs.w_c: 1}
    - name: light_k8_collision_matched
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.types: one, costs.congestion: collision, costs.w_e: 0}
      match: light_k8_collision
      key: costs.w_c
      range: 0.01:1
    # rotary
    - name: rotary_baseline
      set: {airframe.model: rotary_wing, users.types: one, costs.w_e: 0}
    - name: rotary_k1
      set: {airframe.model: rotary_wing, users.types: one}
    - name: rotary_k1_collision
      set: {airframe.model: rotary_wing, users.types: one, costs.congestion: collision, costs.w_c: 1}
    - name: rotary_k1_collision_matched
      set: {airframe.model: rotary_wing, users.types: one, costs.congestion: collision, costs.w_e: 0}
      match: rotary_k1_collision
      key: costs.w_c
      range: 0.01:1
    - name: rotary_k2
      set: {airframe.model: rotary_wing, users.type_count: 2}
    - name: rotary_k2_collision
      set: {airframe.model: rotary_wing, users.type_count: 2, costs.congestion: collision, costs.w_c: 1}
    - name: rotary_k2_collision_matched
      set: {airframe.model: rotary_wing, users.types: one, costs.congestion: collision, costs.w_e: 0}
      match: rotary_k2_collision
      key: costs.w_c
      range: 0.01:1
    - name: rotary_k4
      set: {airframe.model: rotary_wing, users.type_count: 4}
    - name: rotary_k4_collision
      set: {airframe.model: rotary_wing, users.type_count: 4, costs.congestion: collision, costs.w_c: 1}
    - name: rotary_k4_collision_matched
      set: {airframe.model: rotary_wing, users.types: one, costs.congestion: collision, costs.w_e: 0}
      match: rotary_k4_collision
      key: costs.w_c
      range: 0.01:1
    - name: rotary_k8
      set: {airframe.model: rotary_wing, users.type_count: 8}
    - name: rotary_k8_collision
      set: {airframe.model: rotary_wing, users.type_count: 8, costs.congestion: collision, costs.w_c: 1}
    - name: rotary_k8_collision_matched
      set: {airframe.model: rotary_wing, users.types: one, costs.congestion: collision, costs.w_e: 0}
      match: rotary_k8_collision
      key: costs.w_c
      range: 0.01:1
