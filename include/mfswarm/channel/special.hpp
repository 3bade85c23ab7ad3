#pragma once
// Special functions and quadrature rules of the channel averages.
//
// E1 is written here because no library in our dependency set provides it (std::expint is Ei, and
// E1(x) = -Ei(-x) gives only the unscaled value): the Rayleigh mean rate needs e^x E1(x) at
// x = 1/SNR, which for weak links (x > ~700) is a ratio of an overflowing and an underflowing
// factor. Both functions are accurate to ~1e-15 relative.

namespace mfswarm {

// Exponential integral E1(x) = int_x^inf e^(-t)/t dt for x > 0; +inf at 0, NaN for x < 0.
double expint_e1(double x);

// e^x E1(x) for x >= 0, without overflow (-> 1/x as x -> inf); +inf at 0, NaN for x < 0.
double expint_e1_scaled(double x);

// Largest node count of the tabulated Gauss rules.
inline constexpr int kMaxQuadratureNodes = 64;

// A quadrature rule: sum_i w[i] f(x[i]) approximates E[f(X)] for the rule's distribution.
struct QuadratureRule {
  const double* x = nullptr;  // nodes (n)
  const double* w = nullptr;  // weights, summing to 1 (n)
  int n = 0;
};

// Gauss–Hermite for a standard normal X: exact for polynomials of degree <= 2n - 1.
// n in 1..kMaxQuadratureNodes; the tables are built once, on the first call (thread-safe).
QuadratureRule gauss_hermite_normal(int n);

// Gauss–Legendre for X ~ U(0, 1): exact for polynomials of degree <= 2n - 1.
QuadratureRule gauss_legendre_unit(int n);

}  // namespace mfswarm
