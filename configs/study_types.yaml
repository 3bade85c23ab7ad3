# The user-type study (docs/types.md; `scripts/reproduce-paper --types`): the regime map's best
# `wide` cell (UMi-AV at 25 m, 20 MHz per UAV, users over the whole 300 m line) with K = 1
# (users.types: one), 2, 4 and 8 bins of equal user mass, under the paper's airframe (a_m = 1 kg,
# wind -3 m/s), a light one (a_m = 0.01 kg, no mean wind) and the light one with weak flocking
# (w_f = 1e-3), each against its w_e = 0 baseline at the same setting (the baseline does not
# price energy, so it is the same for every K). The rotary wing is not in it: its typed solves do
# not reach the fixed point over 40 s (docs/types.md). The grid is twice the paper's (1 m, 0.1 s).
# Keys not given keep configs/paper.yaml's.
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
    - name: paper_k2
      set: {users.type_count: 2}
    - name: paper_k4
      set: {users.type_count: 4}
    - name: paper_k8
      set: {users.type_count: 8}
    # light
    - name: light_baseline
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.types: one, costs.w_e: 0}
    - name: light_k1
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.types: one}
    - name: light_k2
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.type_count: 2}
    - name: light_k4
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.type_count: 4}
    - name: light_k8
      set: {costs.a_m: 0.01, wind.mean_x: 0, users.type_count: 8}
    # light_weak
    - name: light_weak_baseline
      set: {costs.a_m: 0.01, wind.mean_x: 0, costs.w_f: 0.001, users.types: one, costs.w_e: 0}
    - name: light_weak_k1
      set: {costs.a_m: 0.01, wind.mean_x: 0, costs.w_f: 0.001, users.types: one}
    - name: light_weak_k2
      set: {costs.a_m: 0.01, wind.mean_x: 0, costs.w_f: 0.001, users.type_count: 2}
    - name: light_weak_k4
      set: {costs.a_m: 0.01, wind.mean_x: 0, costs.w_f: 0.001, users.type_count: 4}
    - name: light_weak_k8
      set: {costs.a_m: 0.01, wind.mean_x: 0, costs.w_f: 0.001, users.type_count: 8}
