#include "mfswarm/airframe/rotor_power.hpp"

#include <cmath>

namespace mfswarm {

RotorPower::RotorPower(const AirframeSpec& a)
    : p0_(a.blade_power),
      pi_(a.induced_power),
      u2_(a.tip_speed * a.tip_speed),
      v02_(a.induced_velocity * a.induced_velocity),
      k3_(0.5 * a.drag_ratio * a.air_density * a.rotor_solidity * a.rotor_area) {}

double RotorPower::power(double v, double load) const { return value(v, load).p; }

RotorPowerAt RotorPower::at_load(double load) const {
  RotorPowerAt k;
  k.p0 = p0_;
  k.p0_3_u2 = 3.0 * p0_ / u2_;
  k.induced = pi_ * load * std::sqrt(load);
  k.inv_4n2v04 = 1.0 / (4.0 * load * load * v02_ * v02_);
  k.inv_2nv02 = 1.0 / (2.0 * load * v02_);
  k.k3 = k3_;
  return k;
}

// With x = V^2 / (2 n v0^2), S = sqrt(1 + x^2) and the induced factor I = (S - x)^(1/2):
// dI/dx = -I / (2 S), so I' = -I x' / (2 S) and I'' = -(I' x' + I x'') / (2 S) + I x' S' / (2 S^2)
// with x' = V / (n v0^2), x'' = 1 / (n v0^2), S' = x x' / S.
PowerValue RotorPower::value(double v, double load) const {
  const double nv2 = load * v02_;
  const double x = v * v / (2.0 * nv2), x1 = v / nv2, x2 = 1.0 / nv2;
  const double s = std::sqrt(1.0 + x * x);
  const double i0 = std::sqrt(s - x);
  const double i1 = -i0 * x1 / (2.0 * s);
  const double s1 = x * x1 / s;
  const double i2 = -(i1 * x1 + i0 * x2) / (2.0 * s) + i0 * x1 * s1 / (2.0 * s * s);
  const double ind = pi_ * load * std::sqrt(load);  // n^(3/2) P_i [W]
  PowerValue out;
  out.p = p0_ * (1.0 + 3.0 * v * v / u2_) + ind * i0 + k3_ * v * v * v;
  out.d1 = 6.0 * p0_ * v / u2_ + ind * i1 + 3.0 * k3_ * v * v;
  out.d2 = 6.0 * p0_ / u2_ + ind * i2 + 6.0 * k3_ * v;
  return out;
}

RotorSpeeds rotor_speeds(const RotorPower& p, double v_max) {
  constexpr int kScan = 4097;  // nodes of the scans, 7 mm apart at 30 m/s [-]
  RotorSpeeds out;
  out.hover_power = p.hover();
  out.endurance_speed = minimise_scan([&](double v) { return p.power(v); }, 0.0, v_max, kScan);
  out.endurance_power = p.power(out.endurance_speed);
  // P / V is infinite at V = 0: the scan starts one node in.
  const double lo = v_max / (kScan - 1);
  out.range_speed = minimise_scan([&](double v) { return p.power(v) / v; }, lo, v_max, kScan);
  out.range_energy = p.power(out.range_speed) / out.range_speed;
  return out;
}

}  // namespace mfswarm
