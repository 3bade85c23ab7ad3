// Bracketing and Brent's method for f(x) = target (root_find.hpp).
#include "mfswarm/core/root_find.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace mfswarm {

const char* to_string(TargetStatus s) {
  switch (s) {
    case TargetStatus::found:
      return "found";
    case TargetStatus::unreachable:
      return "unreachable";
    case TargetStatus::jump:
      return "jump";
    case TargetStatus::exhausted:
      return "exhausted";
  }
  return "?";
}

namespace {

// The search state: the scale, the target and every evaluation so far.
class Search {
 public:
  Search(const std::function<double(double)>& f, double target, const TargetSearchOptions& o)
      : f_(f), target_(target), o_(o) {}

  double to_u(double x) const { return o_.log_scale ? std::log(x) : x; }
  double to_x(double u) const { return o_.log_scale ? std::exp(u) : u; }
  bool budget_left() const { return static_cast<int>(out.history.size()) < o_.max_evaluations; }

  // g(x) = f(x) - target, recorded.
  double g(double x, const char* phase) {
    const double v = f_(x);
    if (!std::isfinite(v))
      throw std::domain_error("the searched function is not finite at x = " + std::to_string(x));
    out.history.push_back({x, v, phase});
    return v - target_;
  }
  bool accepted(double gx) const { return std::abs(gx) <= o_.f_tolerance; }

  // Ends the search with status `s` at the evaluation closest to the target.
  TargetSearch& closest(TargetStatus s) {
    double best = std::numeric_limits<double>::infinity();
    for (const TargetEvaluation& e : out.history)
      if (std::abs(e.f - target_) < best) {
        best = std::abs(e.f - target_);
        out.x = e.x;
        out.f = e.f;
      }
    out.status = s;
    return out;
  }
  TargetSearch& found(double x, double gx) {
    out.status = TargetStatus::found;
    out.x = x;
    out.f = gx + target_;
    return out;
  }

  // Brent's method on [a, b] in u, g(a) and g(b) of opposite signs (Brent 1973, "zeroin").
  TargetSearch& brent(double a, double fa, double b, double fb) {
    double c = a, fc = fa, d = b - a, e = d;
    const double eps = std::numeric_limits<double>::epsilon();
    for (;;) {
      if ((fb > 0.0) == (fc > 0.0)) {  // keep the root between b and c
        c = a;
        fc = fa;
        d = e = b - a;
      }
      if (std::abs(fc) < std::abs(fb)) {  // b is the best estimate so far
        a = b;
        b = c;
        c = a;
        fa = fb;
        fb = fc;
        fc = fa;
      }
      out.bracket_lo = to_x(std::min(b, c));
      out.bracket_hi = to_x(std::max(b, c));
      const double tol = 2.0 * eps * std::abs(b) + 0.5 * o_.x_tolerance;
      const double xm = 0.5 * (c - b);
      if (std::abs(xm) <= tol) {
        out.status = TargetStatus::jump;
        out.x = to_x(b);
        out.f = fb + target_;
        return out;
      }
      if (!budget_left()) {
        out.status = TargetStatus::exhausted;
        out.x = to_x(b);
        out.f = fb + target_;
        return out;
      }
      if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
        // Interpolation: secant when only two points are distinct, inverse quadratic otherwise.
        const double s = fb / fa;
        double p, q;
        if (a == c) {
          p = 2.0 * xm * s;
          q = 1.0 - s;
        } else {
          const double qa = fa / fc, r = fb / fc;
          p = s * (2.0 * xm * qa * (qa - r) - (b - a) * (r - 1.0));
          q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
        }
        if (p > 0.0) q = -q;
        p = std::abs(p);
        // Accept the interpolated step only when it stays well inside the bracket and shrinks
        // faster than the step before last; otherwise bisect (the safeguard).
        if (2.0 * p < std::min(3.0 * xm * q - std::abs(tol * q), std::abs(e * q))) {
          e = d;
          d = p / q;
        } else {
          d = xm;
          e = d;
        }
      } else {
        d = xm;
        e = d;
      }
      a = b;
      fa = fb;
      b += std::abs(d) > tol ? d : (xm > 0.0 ? tol : -tol);
      const double x = to_x(b);
      fb = g(x, "refine");
      if (accepted(fb)) return found(x, fb);
    }
  }

  TargetSearch out;

 private:
  const std::function<double(double)>& f_;
  double target_;
  TargetSearchOptions o_;
};

}  // namespace

TargetSearch find_target(const std::function<double(double)>& f, double lo, double hi,
                         double target, const TargetSearchOptions& options) {
  if (!(lo < hi)) throw std::invalid_argument("find_target: the range needs lo < hi");
  if (options.log_scale && !(lo > 0.0))
    throw std::invalid_argument("find_target: a log-scale range needs lo > 0");
  if (!std::isfinite(target)) throw std::invalid_argument("find_target: the target is not finite");
  Search s(f, target, options);
  s.out.bracket_lo = lo;
  s.out.bracket_hi = hi;

  // The ends.
  const double g_lo = s.g(lo, "bracket");
  if (s.accepted(g_lo)) return s.found(lo, g_lo);
  const double g_hi = s.g(hi, "bracket");
  if (s.accepted(g_hi)) return s.found(hi, g_hi);
  const double u_lo = s.to_u(lo), u_hi = s.to_u(hi);
  if ((g_lo > 0.0) != (g_hi > 0.0)) return s.brent(u_lo, g_lo, u_hi, g_hi);

  // The interior, on an even grid in u, from lo upwards, until a neighbouring pair straddles.
  const double span = options.log_scale ? std::log10(hi / lo) : hi - lo;
  const int intervals =
      std::max(2, static_cast<int>(std::ceil(span * std::max(1, options.scan_points_per_decade))));
  double u_prev = u_lo, g_prev = g_lo;
  for (int k = 1; k <= intervals; ++k) {
    const double u = k == intervals ? u_hi : u_lo + (u_hi - u_lo) * k / intervals;
    double gu = g_hi;
    if (k < intervals) {
      if (!s.budget_left()) return s.closest(TargetStatus::exhausted);
      gu = s.g(s.to_x(u), "bracket");
      if (s.accepted(gu)) return s.found(s.to_x(u), gu);
    }
    if ((g_prev > 0.0) != (gu > 0.0)) return s.brent(u_prev, g_prev, u, gu);
    u_prev = u;
    g_prev = gu;
  }
  return s.closest(TargetStatus::unreachable);
}

}  // namespace mfswarm
