#pragma once
// The closed form of the linear-quadratic game with wind, shared by the line's and the plane's
// tests (in the plane the costs separate, so each axis is this game).
#include <cmath>

namespace mfswarm::test {

// The linear-quadratic game with wind (docs/model.md section 10):
// dX = (alpha + A) dt + sigma dW, cost int 1/2 alpha^2 + 1/2 q (X - mbar)^2 dt + 1/2 qT (X_T -
// mbar_T)^2. Value u = 1/2 P (x - mbar)^2 + c(t), control alpha = -P (x - mbar), mean
// mbar_t = mbar_0 + A t, variance V' = -2 P V + sigma^2.
struct LqCase {
  double q = 1.0, qT = 0.5, T = 2.0, A = 0.5, sigma = 0.4, mean0 = -0.5, std0 = 0.6;
  double lo = -6.0, hi = 6.0;
  double P(double t) const {
    const double k = std::sqrt(q), th = std::tanh(k * (T - t));
    return k * (qT + k * th) / (k + qT * th);
  }
  double c(
      double t) const {  // 1/2 sigma^2 int_t^T P = 1/2 sigma^2 ln(cosh k tau + qT/k sinh k tau)
    const double k = std::sqrt(q), tau = T - t;
    return 0.5 * sigma * sigma * std::log(std::cosh(k * tau) + qT / k * std::sinh(k * tau));
  }
  double mean(double t) const { return mean0 + A * t; }
  double variance(double t) const {  // RK4 on V' = -2 P V + sigma^2
    const int steps = 4000;
    const double h = t / steps;
    double V = std0 * std0;
    auto f = [&](double s, double v) { return -2.0 * P(s) * v + sigma * sigma; };
    for (int i = 0; i < steps; ++i) {
      const double s = i * h;
      const double k1 = f(s, V), k2 = f(s + h / 2, V + h / 2 * k1),
                   k3 = f(s + h / 2, V + h / 2 * k2), k4 = f(s + h, V + h * k3);
      V += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return V;
  }
};

}  // namespace mfswarm::test
