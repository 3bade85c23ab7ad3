# User types by position (docs/types.md): the regime map's `wide` layout (users spread over the
# whole 300 m line) in K = 8 bins of equal user mass along x, so each UAV's table is that of the
# users in its own user's 37.5 m bin. Keys not given keep configs/paper.yaml's value (N = 100,
# the swarm starting at N(210, sqrt(30)), wind A = -3 m/s, T = 40 s); the channel is the map's
# best `wide` cell (UMi-AV at 25 m, 20 MHz per UAV).
geometry:
  altitude: 25.0          # [m] UMi-AV holds above 22.5 m
users:
  extent: 300.0           # [m] users uniform over the whole line
  types: bins             # K bins of equal user mass along x
  type_count: 8           # [-] K
channel:
  shadowing: 3gpp         # the model's own LOS and NLOS sigmas
  bandwidth_mode: per_uav # each UAV's own 20 MHz
  bandwidth_per_uav_hz: 2.0e+07
