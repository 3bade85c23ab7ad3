# The paper's line under the 3GPP UMa-AV (urban macro) channel at 50 m instead of UMi-AV at 300 m.
# Keys not given keep configs/paper.yaml's value (N = 100, the 300 m line, users on a 60 m segment
# centred at 150 m, the swarm starting at N(210, sqrt(30)), wind A = -3 m/s).
# At 50 m UMa-AV's LOS probability is 1 up to d2D = d1 = 81.5 m and falls beyond it, and the path
# loss grows with 22 log10 d3D (LOS) against 0.5 km of height at 300 m: R-bar is no longer flat
# (docs/scenarios.md).
geometry:
  altitude: 50.0          # [m] UMa-AV holds for 22.5 m < h <= 300 m
channel:
  scenario: uma_av        # 3GPP TR 36.777 Annex B, urban macro
  shadowing: 3gpp         # the model's own sigmas: LOS 4.64 exp(-0.0066 h) = 3.33 dB, NLOS 6 dB
