# The paper's plane (configs/paper_plane.yaml) flown by multirotors (configs/paper_rotary.yaml):
# the loiter circles lie in the plane, one phase for the whole swarm, so that distances between
# UAVs are those between the circles' centres (docs/airframes.md).
geometry:
  dims: 2                 # [-] the plane (x, y)
mfg:
  dx: 1.0                 # [m] as configs/paper_plane.yaml
  table_every: 4          # [steps] as configs/paper_plane.yaml
  coarse_grids: 1         # as configs/paper_plane.yaml
airframe:
  model: rotary_wing
