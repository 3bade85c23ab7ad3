# configs/paper_collision.yaml's `collision` coupling in the plane: w_c * int m(y) phi(z - y) dy in
# the running cost, phi an isotropic Gaussian of std collision_width. Keys not given keep
# configs/paper.yaml's value (the plane's domain, users and initial density are there).
geometry:
  dims: 2
mfg:
  dx: 1.0             # [m] as configs/paper_plane.yaml
  table_every: 4
costs:
  congestion: collision
  w_c: 1.0
  collision_width: 1.25   # [m] d_s / 2
