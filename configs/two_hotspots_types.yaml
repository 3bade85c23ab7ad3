# User types by hotspot (docs/types.md): the regime map's best cell (RMa-AV at 12 m, 20 MHz per
# UAV, two 30 m hotspots 150 m apart, half of the users each) with one type per hotspot, so each
# UAV's table is that of its own hotspot's users. Keys not given keep configs/paper.yaml's value
# (N = 100 on the 300 m line, the swarm starting at N(210, sqrt(30)), wind A = -3 m/s, T = 40 s).
geometry:
  altitude: 12.0          # [m] inside RMa-AV's range (10 m < h <= 300 m)
users:
  types: hotspot          # type k: the users of hotspot k, mass 0.5 each
  hotspots:               # two 30 m hotspots, 150 m apart, half of the users each
    - {center_x: 75.0, extent: 30.0, share: 0.5}
    - {center_x: 225.0, extent: 30.0, share: 0.5}
channel:
  scenario: rma_av        # 3GPP TR 36.777 Annex B, rural macro
  shadowing: 3gpp         # the model's own LOS and NLOS sigmas
  bandwidth_mode: per_uav # each UAV's own 20 MHz
  bandwidth_per_uav_hz: 2.0e+07
