# A small version of configs/study_paper.yaml for CI and for trying the workflow in seconds:
# configs/quick.yaml's scenario with two gamma values and two variants.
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
  snapshot_every: 20

sweep:
  key: mfg.gamma
  values: [1, 10]
  variants:
    - name: gust
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1}
    - name: gust_baseline
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1, costs.w_e: 0}
      values: [0.1, 1, 10, 100]
    - name: gust_matched             # gust_baseline with gamma tuned to each gust point's MF
      set: {costs.congestion: gust, wind.model: ou, wind.theta: 10, wind.sigma_u: 1, costs.w_e: 0}
      match: gust                    #   time-averaged collision fraction (claim 4)
      range: 0.01:1000
