# Two hotspots 300 m apart in the plane, at 25 m under UMi-AV: R-bar has two separate peaks, one
# near each hotspot, and the swarm starts between them, nearer the left one, without a mean wind.
# Keys not given keep configs/paper.yaml's values (N = 100, B = 20 MHz / N, initial std sqrt(30)
# m, eta_A = 0.1). At 25 m UMi-AV's LOS probability is 1 only within d1 = 18 m and E[R] falls
# from 4.88 Mbit/s above a user to 2.26 at 300 m, convex enough that the average over both
# hotspots' users is 8% higher near a hotspot than half-way (docs/scenarios.md).
geometry:
  dims: 2                 # [-] the plane
  altitude: 25.0          # [m] UMi-AV holds above 22.5 m
  x_min: 0.0              # [m] a 480 m x 300 m domain
  x_max: 480.0            # [m]
  y_min: 0.0              # [m]
  y_max: 300.0            # [m]
users:
  hotspots:               # two 60 m discs, half of the users each
    - {center_x: 90.0, center_y: 150.0, shape: uniform, extent: 60.0, share: 0.5}
    - {center_x: 390.0, center_y: 150.0, shape: uniform, extent: 60.0, share: 0.5}
initial:
  mean_x: 180.0           # [m] 90 m from the left hotspot, 210 m from the right one
  mean_y: 150.0           # [m]
wind:
  mean_x: 0.0             # [m/s] no mean wind: neither hotspot is favoured
mfg:
  dx: 2.0                 # [m] 240 x 150 cells (configs/paper_plane.yaml: the MF collision
                          #     fraction is 2% low on 2 m cells against 1 m)
