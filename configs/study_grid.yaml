# A small grid sweep on configs/quick.yaml's scenario: gamma crossed with the channel model, each
# cell with the energy-aware policy and its w_e = 0 baseline (8 points, a few seconds each).
geometry:
  num_uavs: 20
  x_min: 0
  x_max: 100
users:
  center_x: 50
initial:
  mean_x: 70
time:
  horizon: 20
sim:
  replications: 8

sweep:
  grid:
    mfg.gamma: [1, 10]
    channel.scenario: [umi_av, uma_av]
  variants:
    - name: mf
    - name: baseline
      set: {costs.w_e: 0}
