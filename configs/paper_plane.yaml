# The paper's scenario in the plane (geometry.dims: 2). The paper places every UAV at z_i in R^3 at
# one altitude, so its model lives in the horizontal plane; only its figures use a line. Keys not
# given keep configs/paper.yaml's value, which already holds the plane's keys:
#   domain       300 m x 300 m square, x and y in [0, 300]     (geometry.x_*, geometry.y_*)
#   users        uniform on a disc of 60 m diameter centred at (150, 150) (users.extent, center_*)
#   initial      Gaussian centred at (210, 150), std sqrt(30) m per axis (initial.*)
#   wind         A = (-3, 0) m/s, eta_A = 0.1 per axis                    (wind.mean_*, wind.eta)
geometry:
  dims: 2                 # [-] the plane (x, y)
mfg:
  dx: 1.0                 # [m] cell side on both axes: the time-averaged MF collision fraction
                          #     changes by 2.0% from 2 m to 1 m and by <= 1% below (README,
                          #     "Plane solver")
  table_every: 4          # [steps] the table keeps every 4th level (0.2 s): the whole table at
                          #         1 m would be 5.2 GB; the solve stays within 4 GB
  coarse_grids: 1         # start from the solve on cells twice as large (to 1e-4): at 1 m 3
                          #     iterations instead of 6, 74 s instead of 96 s; the same solution
                          #     (v within 1.2e-10 m/s; docs/performance.md, "Plane solver")
