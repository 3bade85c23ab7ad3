# The `collision` collision-aware coupling (docs/model.md section 7): a Lagrangian relaxation of the
# paper's constraint (3), adding w_c * integral of m(y) phi(z - y) dy to the running cost, with phi
# a Gaussian of std collision_width smoothing the indicator 1(|z - y| < d_s). w_c is the multiplier
# a target collision probability epsilon fixes. Keys not given keep configs/paper.yaml's value.
costs:
  congestion: collision
  w_c: 1.0            # multiplier [cost per unit collision density]: large enough to show the effect
  collision_width: 1.25   # std of phi [m]: d_s / 2
