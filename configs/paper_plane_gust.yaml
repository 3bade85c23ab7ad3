# configs/paper_gust.yaml's `gust` coupling in the plane: the flocking cost on the actual (gusty)
# velocities, E|u_i - u_j|^2 = sigma_u^2 / theta per axis. Keys not given keep configs/paper.yaml's
# value (the plane's domain, users and initial density are there; see configs/paper_plane.yaml).
geometry:
  dims: 2
mfg:
  dx: 1.0             # [m] as configs/paper_plane.yaml
  table_every: 4
  anderson_mixing: 0.5  # measured at dx = 1 m from v = 0: from 1.0 the residual stalls near 5e-2,
                        # the mixing is halved twice, 32 iterations (510 s); from 0.5, 21 (345 s)
  plain_mixing: 0.7     # the levels between Anderson's coarse levels: 0.45 a sweep instead of 0.6
  coarse_grids: 1       # start from the solve at dx = 2 m (dt 0.1 s, to 1e-4): there 9 iterations
                        # (21 s), then 13 here from a residual of 1.8e-2 (236 s in all; 16 and
                        # 280-320 s with plain_mixing 0.5; from v = 0, 21 iterations and 345 s)
wind:
  model: ou           # "we assume the wind dynamics follows an Ornstein-Uhlenbeck process"
  theta: 10.0         # [1/s] as configs/paper_gust.yaml
  sigma_u: 1.0        # [m/s^1.5] sigma_u / theta = eta_A = 0.1
costs:
  congestion: gust
