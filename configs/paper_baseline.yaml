# The paper's baseline: "a flocking algorithm with w_e = 0, which ignores the energy consumption
# per downlink rate". Every key not given here keeps the value of configs/paper.yaml (the paper's
# Section IV defaults).
costs:
  w_e: 0              # "flocking algorithm with w_e = 0"
  # w_e = 0 has a continuum of equilibria (psi = 0 with any common velocity). min_norm picks the
  # least-norm one, v = 0: the swarm drifts with the wind. flock is the w_e -> 0+ limit: a rigid
  # flock at the energy-optimal common velocity. The paper does not say; see README.
  baseline: min_norm
