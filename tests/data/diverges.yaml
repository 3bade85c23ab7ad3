# A scenario the mean-field solver cannot finish, on purpose: every key is within its allowed
# range, but a fixed power a_e = 1e308 W makes the energy cost (a_e + P_u) / R-bar, and so the value
# function psi integrated over the horizon, overflow to inf on the first HJB sweep; grad psi is then
# inf - inf = NaN. The outcome is deterministic: `mfswarm solve` ends as diverged (exit code 3)
# after one iteration and writes nothing. tests/cli_solve_test.cpp uses it.
geometry:
  num_uavs: 20
  x_min: 0
  x_max: 100
users:
  center_x: 50
initial:
  mean_x: 70
time:
  horizon: 20
mfg:
  dx: 0.5
  dt: 0.1
costs:
  a_e: 1.0e+308
