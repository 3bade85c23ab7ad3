# The `gust` collision-aware coupling (docs/model.md section 7): the paper's flocking cost evaluated on
# the actual velocities (control + Ornstein-Uhlenbeck gust) instead of the controls alone. With
# independent gusts E|u_i - u_j|^2 = sigma_u^2 / theta, so the flocking cost gains
# w_f (sigma_u^2 / theta) S(z): the crowd costs something by itself, and gamma becomes the
# collision-aversion factor the paper says it is. Keys not given keep configs/paper.yaml's value.
wind:
  model: ou           # "we assume the wind dynamics follows an Ornstein-Uhlenbeck process"
  theta: 10.0         # [1/s] gusts decorrelate in 0.1 s; the agents' (u, z) step is exact at
                      #       any theta * sim.dt (docs/model.md section 3)
  sigma_u: 1.0        # [m/s^1.5] sigma_u / theta = eta_A = 0.1: the paper's long-run spread, and
                      #           E|u_i - u_j|^2 = sigma_u^2 / theta = 0.1 (m/s)^2 in the cost
costs:
  congestion: gust
