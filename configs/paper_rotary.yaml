# The paper's line (configs/paper.yaml) flown by multirotors: the propulsion power of Zeng, Xu and
# Zhang (IEEE Trans. Wireless Commun. 18(4), 2019) instead of the paper's 1/2 a_m v^2, every
# airframe parameter at its default (configs/paper.yaml lists them). Hovering costs 168.5 W, the
# best-endurance flight at 10.2 m/s 126.0 W; a UAV holds its place by circling 30 m about it
# (129.7 W), the swarm in one phase. Energy per bit is then propulsion's, about 650 times the
# paper's (docs/airframes.md).
airframe:
  model: rotary_wing
