# A rural deployment on a 2 km line: the 3GPP RMa-AV channel at 30 m, users spread as a Gaussian
# of std 250 m about the line's centre (truncated at 4 std, the whole line), and the swarm starting
# 300 m from it. Keys not given keep configs/paper.yaml's value.
# At 30 m RMa-AV's LOS probability is 1 up to d2D = 393 m and then falls slowly (p1 = 6.1 km), and
# the expected rate falls by about half from 0 to 1 km: whether a UAV flies towards the user
# mass is a real trade-off here (docs/scenarios.md).
geometry:
  altitude: 30.0          # [m] RMa-AV holds for 10 m < h <= 300 m and d2D <= 10 km
  x_min: 0.0              # [m] a 2 km line
  x_max: 2000.0           # [m]
users:
  hotspots:               # one Gaussian hotspot of std 250 m: spread users
    - {center_x: 1000.0, shape: gaussian, std: 250.0, share: 1.0}
initial:
  mean_x: 1300.0          # [m] 300 m downstream of the users' centre (the wind blows to -x)
channel:
  scenario: rma_av        # 3GPP TR 36.777 Annex B, rural macro
  shadowing: 3gpp         # the model's own sigmas: LOS 4.2 exp(-0.0046 h) = 3.66 dB, NLOS 6 dB
mfg:
  dx: 1.0                 # [m] 2000 cells; the swarm's 5.5 m std spans 5 cells
