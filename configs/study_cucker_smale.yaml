# The mean-field table against the full-information Cucker-Smale flock on the paper's line
# (configs/paper.yaml's values for every key not set here: N = 100, gamma = 10, 40 s, Brownian
# wind with eta = 0.1). The table flies the literal model and the collision coupling (as in
# configs/study_paper.yaml); the flock (sim.control: cucker_smale, the paper's kernel
# 1/(1/gamma + r^2)^beta, N - 1 messages per UAV-step) varies its alignment strength K_a over
# four decades, so that scripts/figures.py can read off its energy per bit at the table's
# time-averaged collision fraction (docs/cucker_smale.md). The alignment only damps the initial
# velocity spread (sim.cs_velocity_std), so the flock's collision fraction runs from its
# ballistic spread (K_a = 0) up to the undisturbed drift (K_a large); two initial spreads cover
# both tables.
# - sim.dt = 0.005 s for every point: the explicit alignment step needs sim.dt K_a gamma^beta <= 1,
#   so K_a = 60 needs sim.dt <= 0.0053 s (the solver keeps mfg.dt = 0.05 s; the table is
#   interpolated in time). The table's own numbers move by less than their CIs against 0.05 s.
# - A third family adds Cucker-Dong repulsion (sim.cs_repulsion K_r = 1e-6 ... 1e-3, the default
#   alignment K_a = 1 and initial spread): its close pairs fly in sub-steps (docs/model.md
#   section 9, "Integrator"). The paper's position noise heats a repelling flock: its speeds
#   and energy per bit grow as sim.dt falls, so these points hold for sim.dt = 0.005 s only
#   (docs/cucker_smale.md, "The flock with repulsion").
# One core runs the sweep in about 3 minutes of CPU (6.6 minutes of wall time on a shared machine).
geometry:
  num_uavs: 100       # "one hundred UAVs"
sim:
  dt: 0.005           # [s] for K_a up to 60 (see above)
  replications: 20    # 95% CIs; every point flies the same random streams (seed 1)
  seed: 1
output:
  per_replication: false  # per-replication summaries suffice (scripts/figures.py pairs them)

sweep:
  key: mfg.gamma
  values: [10]                        # "our algorithm with gamma = 10"
  variants:
    - name: literal                   # the table of the paper's equations
    - name: collision                 # the table of the collision coupling (Lagrangian relaxation)
      set: {costs.congestion: collision, costs.w_c: 1}
    - name: cucker_smale              # the flock, alignment only (the classic Cucker-Smale model),
      set: {sim.control: cucker_smale}  # initial velocities N(0, 0.5^2) m/s
      key: sim.cs_alignment
      values: [0, 0.03, 0.3, 1, 3, 10, 60]
    - name: cucker_smale_v1           # the same flock started from N(0, 1) m/s: at K_a = 0 the
      set: {sim.control: cucker_smale, sim.cs_velocity_std: 1}  # 0.5 m/s flock spreads only to
      key: sim.cs_alignment           # c = 0.139, above the collision coupling's table; this one
      values: [0.03, 0.1, 0.3, 1, 3, 60]  # spreads further and brackets it
    - name: cucker_smale_repulsion    # the default flock (K_a = 1, N(0, 0.5^2) m/s) with
      set: {sim.control: cucker_smale}  # Cucker-Dong repulsion K_r r^-2theta, theta = 3/2
      key: sim.cs_repulsion
      values: [1e-6, 1e-5, 1e-4, 1e-3]
