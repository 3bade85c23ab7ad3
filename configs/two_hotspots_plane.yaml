# Two hotspots 200 m apart in the plane, at 40 m under UMi-AV: R-bar has two separate peaks, one
# above each hotspot, and the swarm starts half-way between them without a mean wind. Keys not
# given keep configs/paper_plane.yaml's values (N = 100, initial std sqrt(30) m, eta_A = 0.1).
# At 40 m UMi-AV's LOS probability is 1 only within d1 = 18 m and the path loss grows steeply with
# distance, so each UAV gains by flying to a hotspot (README, "Scenarios beyond the paper").
geometry:
  dims: 2                 # [-] the plane
  altitude: 40.0          # [m]
  x_min: 0.0              # [m] a 400 m x 300 m domain
  x_max: 400.0            # [m]
  y_min: 0.0              # [m]
  y_max: 300.0            # [m]
users:
  hotspots:               # two 60 m discs, half of the users each
    - {center_x: 100.0, center_y: 150.0, shape: uniform, extent: 60.0, share: 0.5}
    - {center_x: 300.0, center_y: 150.0, shape: uniform, extent: 60.0, share: 0.5}
initial:
  mean_x: 200.0           # [m] half-way between the hotspots
  mean_y: 150.0           # [m]
wind:
  mean_x: 0.0             # [m/s] no mean wind: neither hotspot is favoured
mfg:
  dx: 2.0                 # [m] 200 x 150 cells (configs/paper_plane.yaml: the MF collision
                          #     fraction is 2% low on 2 m cells against 1 m)
