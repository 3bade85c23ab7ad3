#pragma once
// Upwind-biased reconstructions shared by the FPK (face values from cell averages) and the HJB
// (one-sided derivatives from differences; Jiang & Peng 2000 use the same formulas).
#include <algorithm>
#include <cmath>

namespace mfswarm::detail {

// Squared, regularised WENO5-Z smoothness indicators B_k = (beta_k + eps)^2 of a five-point window
// a..e, and tau^2 = |beta_0 - beta_2|^2 (Borges et al. 2008, p = 2). Mirroring the window swaps
// beta_0 and beta_2 and keeps beta_1 and tau, so one set serves both upwind directions.
struct WenoIndicators {
  double B0, B1, B2, tt;
};
inline WenoIndicators weno5_indicators(double a, double b, double c, double d, double e) {
  constexpr double kEps = 1e-40;
  const double t0 = a - 2.0 * b + c, u0 = a - 4.0 * b + 3.0 * c;
  const double t1 = b - 2.0 * c + d, u1 = b - d;
  const double t2 = c - 2.0 * d + e, u2 = 3.0 * c - 4.0 * d + e;
  const double b0 = 13.0 / 12.0 * t0 * t0 + 0.25 * u0 * u0;
  const double b1 = 13.0 / 12.0 * t1 * t1 + 0.25 * u1 * u1;
  const double b2 = 13.0 / 12.0 * t2 * t2 + 0.25 * u2 * u2;
  const double tau = std::abs(b0 - b2);
  return {(b0 + kEps) * (b0 + kEps), (b1 + kEps) * (b1 + kEps), (b2 + kEps) * (b2 + kEps),
          tau * tau};
}

// The WENO5-Z value at the right face of c from a, b, c, d, e (upwind side first), given the
// indicators of that window orientation. alpha_k = d_k (1 + (tau / B_k)^2), scaled by
// B_0 B_1 B_2 so that one division remains: alpha_k ~ d_k (B_k + tau^2) prod_(j != k) B_j. With
// eps = 1e-40 every product stays above 1e-240, so nothing underflows (beta below 1e50 keeps it
// finite).
inline double weno5_face(double a, double b, double c, double d, double e, double B0, double B1,
                         double B2, double tt) {
  const double a0 = 0.1 * (B0 + tt) * B1 * B2;
  const double a1 = 0.6 * (B1 + tt) * B0 * B2;
  const double a2 = 0.3 * (B2 + tt) * B0 * B1;
  const double q0 = 2.0 * a - 7.0 * b + 11.0 * c, q1 = -b + 5.0 * c + 2.0 * d,
               q2 = 2.0 * c + 5.0 * d - e;
  return (a0 * q0 + a1 * q1 + a2 * q2) / (6.0 * (a0 + a1 + a2));
}

// WENO5-Z: value at the right face of c from the five values a, b, c, d, e (upwind side first).
// Fifth order where smooth; epsilon far below any density.
inline double weno5(double a, double b, double c, double d, double e) {
  const WenoIndicators w = weno5_indicators(a, b, c, d, e);
  return weno5_face(a, b, c, d, e, w.B0, w.B1, w.B2, w.tt);
}

// Both upwind values of one five-point window: left = weno5(a, b, c, d, e) and
// right = weno5(e, d, c, b, a), with the smoothness indicators computed once.
inline void weno5_pair(double a, double b, double c, double d, double e, double& left,
                       double& right) {
  const WenoIndicators w = weno5_indicators(a, b, c, d, e);
  left = weno5_face(a, b, c, d, e, w.B0, w.B1, w.B2, w.tt);
  right = weno5_face(e, d, c, b, a, w.B2, w.B1, w.B0, w.tt);
}

// MUSCL with the monotonised-central limiter: value at the right face of c (upwind b, c, d).
// The face value lies between b..d's neighbours, so it is >= 0 for non-negative data.
inline double muscl(double b, double c, double d) {
  const double l = c - b, r = d - c;
  if (l * r <= 0.0) return c;
  const double s =
      std::copysign(std::min({2.0 * std::abs(l), 2.0 * std::abs(r), 0.5 * std::abs(l + r)}), l);
  return c + 0.5 * s;
}

}  // namespace mfswarm::detail
