#include "mfswarm/airframe/hamiltonian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mfswarm {

double Hamiltonian::minimise(double k, double q, double wx, double wy, double& ux,
                             double& uy) const {
  const double omega = std::hypot(wx, wy);
  const SpeedMin s = speed(k, q, omega);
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
  EnergyWeights solver_weights(double w_e, double r) const override { return {0.0, a_m_ * w_e / r}; }
  EnergyWeights local_weights(double w_e, double rate_unit, double rate) const override {
    return {0.0, a_m_ * w_e * rate_unit / rate};
  }
  SpeedMin speed(double, double q, double omega) const override {
    return {omega / q, -0.5 * omega * omega / q};
  }
  HoldPoint hold(double, double q, double v) const override { return {true, q * v, -0.5 * q * v * v}; }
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
  explicit Curve(const PowerCurve& c) : c_(c) {}
  bool closed_form() const override { return false; }
  double speed_cap() const override { return c_.cap(); }
  double hold_power() const override { return c_.at_rest(); }
  EnergyWeights solver_weights(double w_e, double r) const override { return {w_e / r, 0.0}; }
  EnergyWeights local_weights(double w_e, double rate_unit, double rate) const override {
    return {w_e * rate_unit / rate, 0.0};
  }

  SpeedMin speed(double k, double q, double omega) const override {
    const double cap = c_.cap();
    if (!(k > 0.0)) {  // no energy term
      if (q > 0.0) {
        const double v = std::min(omega / q, cap);
        return {v, 0.5 * q * v * v - omega * v};
      }
      return omega > 0.0 ? SpeedMin{cap, -omega * cap} : SpeedMin{};
    }
    const double vq = convex_start(k, q);
    const double vb = convex_min(k, q, omega, vq);
    const double fb = phi(k, q, omega, vb);
    if (vq > 0.0 && !(fb < 0.0)) return {};  // the concave start: V = 0, h = 0
    return {vb, fb};
  }

  HoldPoint hold(double k, double q, double v) const override {
    if (v > c_.cap() * (1.0 + 1e-12)) return {};
    if (!(k > 0.0)) return {true, q * v, -0.5 * q * v * v};
    // A concave start makes phi_0 = k dPi + q V^2 / 2 negative next to V = 0, so its convex
    // envelope is flat from 0 to phi_0's minimum V_m: every hold speed up to V_m holds at omega = 0
    // (the relaxed control dithers at +-V_m there).
    const double vq = convex_start(k, q);
    if (vq > 0.0) {
      const double vm = convex_min(k, q, 0.0, vq);
      if (v <= vm) return {true, 0.0, phi(k, q, 0.0, vm)};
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

  // The minimiser of phi on [a, V_cap], where phi is convex: Newton on phi' = k dPi' + q V - omega,
  // safeguarded by its bracket, to 1e-14 relative.
  double convex_min(double k, double q, double omega, double a) const {
    const double cap = c_.cap();
    auto slope = [&](double v) { return k * c_.delta(v).d1 + q * v - omega; };
    if (slope(a) >= 0.0) return a;
    if (slope(cap) <= 0.0) return cap;
    double lo = a, hi = cap;
    const double curv0 = k * std::max(c_.curvature_at_rest(), 0.0) + q;
    double x = curv0 > 0.0 ? std::clamp(omega / curv0, lo, hi) : 0.5 * (lo + hi);
    for (int it = 0; it < 200; ++it) {
      const PowerValue d = c_.delta(x);
      const double f = k * d.d1 + q * x - omega, fp = k * d.d2 + q;
      if (f == 0.0) return x;
      (f < 0.0 ? lo : hi) = x;
      double next = fp > 0.0 ? x - f / fp : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool done = std::abs(next - x) <= 1e-14 * next || hi - lo <= 1e-15 * hi;
      x = next;
      if (done) break;
    }
    return x;
  }

  PowerCurve c_;
};

}  // namespace

std::unique_ptr<Hamiltonian> make_hamiltonian(const FlightModel& f) {
  if (f.kinetic()) return std::make_unique<ClosedForm>(f.mass());
  return std::make_unique<Curve>(f.curve());
}

}  // namespace mfswarm
