# configs/two_hotspots_plane.yaml with a type per hotspot (docs/types.md): each UAV's table is
# that of its own hotspot's users. Two 60 m discs 300 m apart at 25 m under UMi-AV, the swarm
# starting between them without mean wind, on 2 m cells.
geometry:
  dims: 2                 # [-] the plane
  altitude: 25.0          # [m] UMi-AV holds above 22.5 m
  x_min: 0.0              # [m] a 480 m x 300 m domain
  x_max: 480.0            # [m]
  y_min: 0.0              # [m]
  y_max: 300.0            # [m]
users:
  types: hotspot          # type k: the users of hotspot k, mass 0.5 each
  hotspots:               # two 60 m discs, half of the users each
    - {center_x: 90.0, center_y: 150.0, shape: uniform, extent: 60.0, share: 0.5}
    - {center_x: 390.0, center_y: 150.0, shape: uniform, extent: 60.0, share: 0.5}
initial:
  mean_x: 180.0           # [m] 90 m from the left hotspot, 210 m from the right one
  mean_y: 150.0           # [m]
wind:
  mean_x: 0.0             # [m/s] no mean wind
mfg:
  dx: 2.0                 # [m] 240 x 150 cells
