#include "mfswarm/airframe/power_curve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mfswarm {

// Quintic Hermite on t in [0, 1]: values f0, f1, first derivatives d0, d1 and second
// derivatives s0, s1 (all in t) give p(t) = sum c_k t^k with
//   c0 = f0, c1 = d0, c2 = s0/2,
//   c3 = 10 (f1 - f0) - 6 d0 - 4 d1 - 1.5 s0 + 0.5 s1,
//   c4 = -15 (f1 - f0) + 8 d0 + 7 d1 + 1.5 s0 - s1,
//   c5 = 6 (f1 - f0) - 3 d0 - 3 d1 - 0.5 s0 + 0.5 s1.
PowerCurve::PowerCurve(const std::function<PowerValue(double)>& exact, double cap, int intervals)
    : cap_(cap), h_(cap / intervals), inv_h_(1.0 / h_), inv_h2_(1.0 / (h_ * h_)) {
  std::vector<PowerValue> node(static_cast<size_t>(intervals) + 1);
  for (int j = 0; j <= intervals; ++j) node[j] = exact(j * h_);
  rest_ = node[0].p;
  d2_0_ = node[0].d2;
  d2_min_ = node[0].d2;
  for (const PowerValue& v : node) d2_min_ = std::min(d2_min_, v.d2);
  c_.resize(static_cast<size_t>(intervals) * 6);
  for (int j = 0; j < intervals; ++j) {
    const double f0 = node[j].p - rest_, f1 = node[j + 1].p - rest_;
    const double d0 = node[j].d1 * h_, d1 = node[j + 1].d1 * h_;
    const double s0 = node[j].d2 * h_ * h_, s1 = node[j + 1].d2 * h_ * h_;
    const double df = f1 - f0;
    double* c = c_.data() + static_cast<size_t>(j) * 6;
    c[0] = f0;
    c[1] = d0;
    c[2] = 0.5 * s0;
    c[3] = 10.0 * df - 6.0 * d0 - 4.0 * d1 - 1.5 * s0 + 0.5 * s1;
    c[4] = -15.0 * df + 8.0 * d0 + 7.0 * d1 + 1.5 * s0 - s1;
    c[5] = 6.0 * df - 3.0 * d0 - 3.0 * d1 - 0.5 * s0 + 0.5 * s1;
  }
  // Shape from the exact curvature at the nodes: negative on a first run of nodes, then not.
  int last_concave = -1;
  for (int j = 0; j <= intervals; ++j)
    if (node[j].d2 < 0.0) last_concave = j;
  for (int j = 0; j <= last_concave && problem_.empty(); ++j) {
    if (node[j].d2 >= 0.0 || (j > 0 && node[j].d2 < node[j - 1].d2)) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "its power curve is not convex between %.3g and %.3g m/s beyond a concave "
                    "start (its curvature is %s there)",
                    j * h_, last_concave * h_, node[j].d2 >= 0.0 ? "positive" : "falling");
      problem_ = text;
    }
  }
  concave_ = last_concave < 0 ? 0.0 : std::min(cap_, (last_concave + 1) * h_);
  // Where the exact curvature changes sign inside the last concave interval: refine the end by
  // bisection on the interpolant's curvature (it is increasing there).
  if (last_concave >= 0 && last_concave < intervals) {
    double a = last_concave * h_, b = concave_;
    for (int it = 0; it < 80 && b - a > 1e-15 * cap_; ++it) {
      const double m = 0.5 * (a + b);
      (delta(m).d2 < 0.0 ? a : b) = m;
    }
    concave_ = b;
  }
  for (int j = 0; j * h_ <= concave_ + h_ && j <= intervals; ++j) d2_.push_back(delta(j * h_).d2);
  int best = 0;
  for (int j = 1; j <= intervals; ++j)
    if (node[j].p < node[best].p) best = j;
  least_v_ = minimise_scan([&](double v) { return exact(v).p; }, std::max(0.0, (best - 1) * h_),
                           std::min(cap_, (best + 1) * h_), 65);
  least_ = exact(least_v_).p;
}

double PowerCurve::curvature_inverse(double target) const {
  if (d2_.size() < 2) return 0.0;
  // The last node whose curvature is still below the target.
  const auto it = std::lower_bound(d2_.begin(), d2_.end(), target);
  const int j =
      std::clamp(static_cast<int>(it - d2_.begin()) - 1, 0, static_cast<int>(d2_.size()) - 2);
  const double* c = c_.data() + static_cast<size_t>(j) * 6;
  double lo = 0.0, hi = 1.0, t = 0.5;  // in the interval's own t
  for (int k = 0; k < 60; ++k) {
    const double f =
        (2.0 * c[2] + t * (6.0 * c[3] + t * (12.0 * c[4] + t * 20.0 * c[5]))) / (h_ * h_) - target;
    const double fp = (6.0 * c[3] + t * (24.0 * c[4] + t * 60.0 * c[5])) / (h_ * h_);
    (f < 0.0 ? lo : hi) = t;
    double next = fp > 0.0 ? t - f / fp : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::abs(next - t) <= 1e-15 || hi - lo <= 1e-15;
    t = next;
    if (done) break;
  }
  return std::min((j + t) * h_, concave_);
}

PowerValue PowerCurve::delta(double v) const {
  const int n = static_cast<int>(c_.size() / 6);
  const double s = std::clamp(v, 0.0, cap_) * inv_h_;
  const int j = std::min(static_cast<int>(s), n - 1);
  const double t = s - j;
  const double* c = c_.data() + static_cast<size_t>(j) * 6;
  PowerValue out;
  out.p = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
  out.d1 =
      (c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * (4.0 * c[4] + t * 5.0 * c[5])))) * inv_h_;
  out.d2 = (2.0 * c[2] + t * (6.0 * c[3] + t * (12.0 * c[4] + t * 20.0 * c[5]))) * inv_h2_;
  return out;
}

}  // namespace mfswarm
