# The paper plane with the other reading of the initial spread N(210, sqrt(30)): sqrt(30) as the
# variance s^2, so the std per axis is 30^(1/4) = 2.34 m. In the plane two UAVs of an isotropic
# Gaussian of std s collide (|z - z'| < d_s) with probability 1 - exp(-d_s^2 / (4 s^2)): 0.051 for
# the std reading (s = 5.48 m) and 0.248 for this one, near the line's 0.25 for the std reading.
# At dx = 1 m the piecewise-constant density's variance s^2 + dx^2 / 6 makes the MF collision
# fraction read about dx^2 / (6 s^2) = 3% low at the start (0.5 m: 0.8%).
# Keys not given keep configs/paper.yaml's value (see configs/paper_plane.yaml).
geometry:
  dims: 2
mfg:
  dx: 1.0             # [m] as configs/paper_plane.yaml
  table_every: 4
initial:
  std: 2.340347319320716  # [m] 30^(1/4): sqrt(30) read as the variance
