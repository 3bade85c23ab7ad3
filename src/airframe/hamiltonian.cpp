#include "mfswarm/airframe/hamiltonian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mfswarm {

double Hamiltonian::minimise(double k, double q, double wx, double wy, double& ux,
                             double& uy) const {
  double guess = -1.0;
  return minimise(k, q, wx, wy, ux, uy, guess);
}

double Hamiltonian::minimise(double k, double q, double wx, double wy, double& ux, double& uy,
                             double& guess) const {
  const double omega = std::hypot(wx, wy);
  const SpeedMin s = speed(k, q, omega, guess);
  guess = s.speed;
  const double f = omega > 0.0 ? s.speed / omega : 0.0;
  ux = f * wx;
  uy = f * wy;
  return s.value;
}

namespace {

// Proposition 1: L(u) = 1/2 q |u|^2 - G.u (the kinetic energy's a_m k inside q).
class ClosedForm final : public Hamiltonian {
 public:
  explicit ClosedForm(double a_m) : a_m_(a_m) {}
  bool closed_form() const override { return true; }
  double speed_cap() const override { return std::numeric_limits<double>::infinity(); }
  double hold_power() const override { return 0.0; }
  EnergyWeights solver_weights(double w_e, double r) const override {
    return {0.0, a_m_ * w_e / r};
  }
  EnergyWeights local_weights(double w_e, double rate_unit, double rate) const override {
    return {0.0, a_m_ * w_e * rate_unit / rate};
  }
  SpeedMin speed(double, double q, double omega, double) const override {
    return {omega / q, -0.5 * omega * omega / q};
  }
  HoldPoint hold(double, double q, double v) const override {
    return {true, q * v, -0.5 * q * v * v};
  }
  HoldSpeed hold_speed(double v) const override { return {v, 0.0, 0.0, true, true}; }
  double speed_bound(double, double q, double omega) const override { return omega / q; }
  Curvature curvature(double, double q, double) const override { return {q, q}; }
  double running(double, double q, double v) const override { return 0.5 * q * v * v; }
  void velocity(double, double q, double wx, double wy, double& ux, double& uy) const override {
    ux = wx / q;
    uy = wy / q;
  }

 private:
  double a_m_;
};

// An airframe's power curve: phi(V) = k dPi(V) + 1/2 q V^2 - omega V on [0, V_cap]. With the
// curve concave on [0, V_c) and convex beyond, its curvature rising on [0, V_c]
// (power_curve.hpp), phi is concave on [0, V_q] and convex on [V_q, V_cap], V_q the root of
// k Pi'' + q = 0 (0 when k Pi''(0) + q >= 0). Its global minimum is therefore at V = 0 or at the
// convex branch's single minimum: the larger speed wins only when it is strictly lower (ties go
// to hovering, the least-norm choice, as the w_e = 0 baseline's). A concave start makes phi
// negative next to 0 at omega = 0 already, so V* leaps at omega = 0 from 0 to phi_0's minimum
// V_m > 0, and is continuous beyond: the only jump of u* is its reversal through w = 0.
class Curve final : public Hamiltonian {
 public:
  explicit Curve(const PowerCurve& c) : c_(c), min_curvature_(c_.min_curvature()) {}
  bool closed_form() const override { return false; }
  double speed_cap() const override { return c_.cap(); }
  double hold_power() const override { return c_.at_rest(); }
  EnergyWeights solver_weights(double w_e, double r) const override { return {w_e / r, 0.0}; }
  EnergyWeights local_weights(double w_e, double rate_unit, double rate) const override {
    return {w_e * rate_unit / rate, 0.0};
  }

  SpeedMin speed(double k, double q, double omega, double guess) const override {
    const double cap = c_.cap();
    if (!(k > 0.0)) {  // no energy term
      if (q > 0.0) {
        const double v = std::min(omega / q, cap);
        return {v, 0.5 * q * v * v - omega * v};
      }
      return omega > 0.0 ? SpeedMin{cap, -omega * cap} : SpeedMin{};
    }
    const double vq = convex_start(k, q);
    const SpeedMin b = convex_min(k, q, omega, vq, guess);
    if (vq > 0.0 && !(b.value < 0.0)) return {};  // the concave start: V = 0, h = 0
    return b;
  }

  HoldSpeed hold_speed(double v) const override {
    if (v > c_.cap() * (1.0 + 1e-12)) return {v, 0.0, 0.0, true, false};
    const PowerValue d = c_.delta(v);
    return {v, d.p, d.d1, c_.concave_end() == 0.0, true};
  }

  double speed_bound(double k, double q, double omega) const override {
    const double curv = k * min_curvature_ + q;
    return c_.concave_end() == 0.0 && curv > 0.0 ? std::min(omega / curv, c_.cap()) : c_.cap();
  }

  HoldPoint hold(double k, double q, double v) const override {
    if (v > c_.cap() * (1.0 + 1e-12)) return {};
    if (!(k > 0.0)) return {true, q * v, -0.5 * q * v * v};
    // A concave start makes phi_0 = k dPi + q V^2 / 2 negative next to V = 0, so its convex
    // envelope is flat from 0 to phi_0's minimum V_m: every hold speed up to V_m holds at omega = 0
    // (the relaxed control dithers at +-V_m there).
    const double vq = convex_start(k, q);
    if (vq > 0.0) {
      const SpeedMin m = convex_min(k, q, 0.0, vq, -1.0);
      if (v <= m.speed) return {true, 0.0, m.value};
    }
    const PowerValue d = c_.delta(v);
    const double slope = k * d.d1 + q * v;
    return {true, slope, k * d.p + 0.5 * q * v * v - slope * v};
  }

  Curvature curvature(double k, double q, double v) const override {
    const PowerValue d = c_.delta(v);
    const double radial = k * d.d2 + q;
    return {radial, v > 0.0 ? (k * d.d1 + q * v) / v : radial};
  }

  double running(double k, double q, double v) const override {
    return k * c_.delta(v).p + 0.5 * q * v * v;
  }
  void velocity(double k, double q, double wx, double wy, double& ux, double& uy) const override {
    minimise(k, q, wx, wy, ux, uy);
  }

 private:
  double phi(double k, double q, double omega, double v) const {
    return k * c_.delta(v).p + 0.5 * q * v * v - omega * v;
  }

  // V_q: where k Pi''(V) + q turns non-negative on the rising curvature of [0, V_c].
  double convex_start(double k, double q) const {
    const double vc = c_.concave_end();
    if (vc == 0.0 || k * c_.curvature_at_rest() + q >= 0.0) return 0.0;
    return c_.curvature_inverse(-q / k);
  }

  // The minimiser of phi on [a, V_cap], where phi is convex, and phi there: Newton on
  // phi' = k dPi' + q V - omega, safeguarded by its bracket, from the guess (or the quadratic one,
  // omega over the curvature at rest). Its convergence is quadratic, so once a step is below 1e-6
  // of the speed the next error is about 1e-12 of it: the loop stops there without a confirming
  // evaluation, and phi at the new speed comes from the last evaluation's Taylor series (its
  // third-order term is below 1e-18 relative). phi'(0) = -omega <= 0 needs no evaluation
  // (Pi'(0) = 0 for both curves).
  SpeedMin convex_min(double k, double q, double omega, double a, double guess) const {
    const double cap = c_.cap();
    auto slope = [&](double v) { return k * c_.delta(v).d1 + q * v - omega; };
    if (a > 0.0 && slope(a) >= 0.0) return {a, phi(k, q, omega, a)};
    double lo = a, hi = cap;
    bool cap_checked = false;
    const double curv0 = k * std::max(c_.curvature_at_rest(), 0.0) + q;
    double x = guess >= 0.0  ? std::clamp(guess, lo, hi)
               : curv0 > 0.0 ? std::clamp(omega / curv0, lo, hi)
                             : 0.5 * (lo + hi);
    for (int it = 0; it < 200; ++it) {
      const PowerValue d = c_.delta(x);
      const double f = k * d.d1 + q * x - omega, fp = k * d.d2 + q;
      const double value = k * d.p + 0.5 * q * x * x - omega * x;
      if (f == 0.0) return {x, value};
      (f < 0.0 ? lo : hi) = x;
      double next = fp > 0.0 ? x - f / fp : 0.5 * (lo + hi);
      if (next >= cap && f < 0.0 && !cap_checked) {  // the minimum may lie at the bound
        cap_checked = true;
        if (slope(cap) <= 0.0) return {cap, phi(k, q, omega, cap)};
      }
      const bool newton = next > lo && next < hi;
      if (!newton) next = 0.5 * (lo + hi);
      const double step = next - x;
      if (newton && std::abs(step) <= 1e-6 * next)
        return {next, value + step * (f + 0.5 * fp * step)};
      x = next;
      if (hi - lo <= 1e-15 * hi) break;
    }
    return {x, phi(k, q, omega, x)};
  }

  PowerCurve c_;
  double min_curvature_ = 0.0;  // min over [0, V_cap] of Pi'' [W s^2/m^2]
};

}  // namespace

std::unique_ptr<Hamiltonian> make_hamiltonian(const FlightModel& f) {
  if (f.kinetic()) return std::make_unique<ClosedForm>(f.mass());
  return std::make_unique<Curve>(f.curve());
}

}  // namespace mfswarm
