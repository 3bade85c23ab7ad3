#pragma once
// Interpolation of a PolicyTable at a UAV's time and position: bilinear in (t, x), trilinear in
// (t, x, y). Queries outside the table's time or space range are clamped to its edge and counted;
// the caller reports the count (a UAV that left the table's domain).
#include <array>

#include "mfswarm/policy/policy_table.hpp"

namespace mfswarm {

struct PolicySample {
  std::array<double, 2> velocity{};  // v*(t,z) [m/s]
  std::array<double, 2> grad_psi{};  // [cost/m]
  std::array<double, 2> flock_q{};   // 2 w_f Q [cost*s/m]
  double flock_s = 0.0;              // 2 w_f S [cost*s^2/m^2]
  double expected_rate = 0.0;        // R-bar(z) [bit/s]
  bool clamped = false;              // z (or t) was outside the table and was clamped
};

class PolicySampler {
 public:
  explicit PolicySampler(const PolicyTable& table) : table_(table) {}

  // All stored terms at (t, z); z has table.dims components.
  PolicySample sample(double t, const double* z) const;
  // Only v*(t, z); returns true when clamped.
  bool velocity(double t, const double* z, double* v) const;
  // v*(t, z_i) of n UAVs at one time (the hot path of `table` control): x[i] (and y[i] in the
  // plane) in, vx[i] (and vy[i]) out; y and vy are not touched on the line. Bit for bit what
  // velocity() gives for each UAV (the same weights, summed in the same order), with the time
  // bracket found once and no per-UAV stencil.
  void velocities(double t, const double* x, const double* y, int n, double* vx, double* vy) const;

  const PolicyTable& table() const { return table_; }

 private:
  const PolicyTable& table_;
};

}  // namespace mfswarm
