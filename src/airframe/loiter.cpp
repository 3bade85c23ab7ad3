#include "mfswarm/airframe/loiter.hpp"

#include <cmath>

namespace mfswarm {

void Loiter::offset(double t, double& ox, double& oy) const {
  const double th = rate * t;
  ox = radius * std::cos(th);
  oy = radius * std::sin(th);
}

void Loiter::velocity(double t, double& lx, double& ly) const {
  const double th = rate * t;
  lx = -speed * std::sin(th);
  ly = speed * std::cos(th);
}

Loiter best_loiter(const RotorPower& p, double radius, double v_max) {
  Loiter l;
  l.radius = radius;
  auto load = [radius](double v) {
    const double a = v * v / (kStandardGravity * radius);
    return std::sqrt(1.0 + a * a);
  };
  // The power of a circle at airspeed v; its minimum lies where the falling induced power meets
  // the rising turn load and parasite power.
  l.speed = minimise_scan([&](double v) { return p.power(v, load(v)); }, 0.0, v_max, 4097);
  l.load = load(l.speed);
  l.rate = l.speed / radius;
  l.acceleration = l.speed * l.speed / radius;
  l.power = p.power(l.speed, l.load);
  return l;
}

// v(theta) = (u - V sin theta, V cos theta), s = |v|: dP/du = P'(s) c with c = (u - V sin)/s, and
// d2P/du2 = P''(s) c^2 + (P'(s) / s)(1 - c^2). |v|^2 = u^2 + V^2 - 2 u V sin theta is symmetric
// about theta = pi/2, so the midpoints of (-pi/2, pi/2) carry the whole circle.
PowerValue orbit_power(const RotorPower& p, const Loiter& l, double u, int nodes) {
  const int half = nodes / 2;
  const double v = l.speed;
  const PowerValue at0 = p.value(0.0, l.load);
  PowerValue sum;
  for (int k = 0; k < half; ++k) {
    const double th = -0.5 * M_PI + M_PI * (k + 0.5) / half;
    const double ax = u - v * std::sin(th), ay = v * std::cos(th);
    const double s = std::hypot(ax, ay);
    const PowerValue pv = p.value(s, l.load);
    sum.p += pv.p;
    if (s > 1e-9) {
      const double c = ax / s;
      sum.d1 += pv.d1 * c;
      sum.d2 += pv.d2 * c * c + pv.d1 / s * (1.0 - c * c);
    } else {  // at rest in the air: P is smooth and isotropic there, P'(s)/s -> P''(0)
      sum.d2 += at0.d2;
    }
  }
  sum.p /= half;
  sum.d1 /= half;
  sum.d2 /= half;
  return sum;
}

}  // namespace mfswarm
