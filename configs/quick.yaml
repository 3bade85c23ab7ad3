# A small, fast scenario for tests, benchmarks and CI: the paper's physics (configs/paper.yaml) on
# a shorter line with fewer UAVs and a shorter horizon. Keys not given keep the paper's values.
geometry:
  x_min: 0.0              # [m] a 100 m line instead of 300 m
  x_max: 100.0            # [m]
  num_uavs: 20            # [-] N = 20 instead of 100

users:
  center_x: 50.0          # [m] centred under the line, as in the paper
  extent: 20.0            # [m] a fifth of the line, as the paper's 60 m of 300 m

initial:
  mean_x: 70.0            # [m] upwind of the users, as the paper's 210 m on 300 m

time:
  horizon: 10.0           # [s] a quarter of the paper's 40 s

mfg:
  dx: 0.5                 # [m] 200 cells
  dt: 0.05                # [s] 200 steps
  max_iterations: 100     # [-]

sim:
  dt: 0.05                # [s]
  replications: 8         # [-]
  collision_every: 1      # [steps]
