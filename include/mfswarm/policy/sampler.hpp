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
  // Samples user type `type`'s fields of a table with several types (PolicyTable::types: its
  // velocity, grad_psi and expected_rate; flock_q and flock_s are shared); of one population the
  // table's own (type 0).
  explicit PolicySampler(const PolicyTable& table, int type = 0)
      : table_(table),
        velocity_(table.types.empty() ? table.velocity : table.types[type].velocity),
        grad_psi_(table.types.empty() ? table.grad_psi : table.types[type].grad_psi),
        rate_(table.types.empty() ? table.expected_rate : table.types[type].expected_rate) {}

  // All stored terms at (t, z); z has table.dims components.
  PolicySample sample(double t, const double* z) const;
  // Only v*(t, z); returns true when clamped.
  bool velocity(double t, const double* z, double* v) const;
  // v*(t, z_i) of n UAVs at one time (the hot path of `table` control): x[i] (and y[i] in the
  // plane) in, vx[i] (and vy[i]) out; y and vy are not touched on the line. Bit for bit what
  // velocity() gives for each UAV (the same weights, summed in the same order), with the time
  // bracket found once and no per-UAV stencil. With `type` (n values) and a typed table, UAV i
  // reads its own type's field (type[i]).
  void velocities(double t, const double* x, const double* y, int n, double* vx, double* vy,
                  const int* type = nullptr) const;

  const PolicyTable& table() const { return table_; }

 private:
  const PolicyTable& table_;
  const std::vector<double>& velocity_;  // the type's fields
  const std::vector<double>& grad_psi_;
  const std::vector<double>& rate_;
};

}  // namespace mfswarm
