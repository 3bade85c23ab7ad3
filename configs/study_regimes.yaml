# The regime map of `scripts/reproduce-paper --regimes` (docs/regimes.md): where could
# energy-aware flocking save energy per bit at all? Stage 1, `mfswarm ceiling` on this file, gives
# every cell the ceiling 1 - E_floor / E_drift against the w_e = 0 baseline (from the channel
# alone); stage 2 flies the full study (configs/study_regimes_cell.yaml) in the cells it picks.
# Keys not given keep configs/paper.yaml's value: N = 100 on the 300 m line, the swarm starting
# at N(210, sqrt(30)) 60 m from the users' centre, wind A = -3 m/s, T = 40 s.
channel:
  bandwidth_mode: per_uav   # the axis below is the bandwidth of each UAV's link
  shadowing: 3gpp           # each model's own shadowing sigmas

sweep:
  grid:
    channel.scenario: [umi_av, uma_av, rma_av]
    geometry.altitude: [12, 25, 50, 100, 200, 300]   # [m] 12 m is inside RMa-AV's range only
    channel.bandwidth_per_uav_hz: [2.0e+05, 2.0e+06, 2.0e+07]  # [Hz] the paper's 200 kHz to 20 MHz
  variants:                 # the user layouts
    - name: disc            # the paper's hotspot: a 60 m segment centred on the line
    - name: wide            # users spread over the whole line
      set: {users.extent: 300}
    - name: two_hotspots    # two 30 m hotspots, 150 m apart, half the users each
      set: {users.hotspots: "[{center_x: 75, extent: 30, share: 0.5}, {center_x: 225, extent: 30, share: 0.5}]"}
