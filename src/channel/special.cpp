// E1 and the Gauss rules of the channel averages.
#include "mfswarm/channel/special.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "mfswarm/core/units.hpp"

namespace mfswarm {
namespace {

constexpr double kEulerGamma = 0.57721566490153286061;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// x <= 1: E1(x) = -gamma - ln x - sum_{k>=1} (-x)^k / (k k!). The terms fall like 1/k!, and the
// largest is x <= 1, so the cancellation costs at most a few ulps against E1(1) = 0.219.
double e1_series(double x) {
  double sum = 0.0;
  double term = 1.0;  // (-x)^k / k!
  for (int k = 1; k < 60; ++k) {
    term *= -x / k;
    const double add = term / k;
    sum += add;
    if (std::abs(add) < kEps * std::abs(sum)) break;
  }
  return -kEulerGamma - std::log(x) - sum;
}

// x > 1: e^x E1(x) = 1/(x+1- 1/(x+3- 4/(x+5- 9/(x+7- ...)))), evaluated by the modified Lentz
// method; it converges in a few dozen terms at x = 1 and in a handful for large x.
double e1_scaled_fraction(double x) {
  constexpr double tiny = 1e-300;
  double b = x + 1.0;
  double c = 1.0 / tiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < 500; ++i) {
    const double an = -static_cast<double>(i) * i;
    b += 2.0;
    d = 1.0 / (an * d + b);
    c = b + an / c;
    const double del = c * d;
    h *= del;
    if (std::abs(del - 1.0) < kEps) break;
  }
  return h;
}

// Table of every rule 1..kMaxQuadratureNodes, slot n holding the n-point rule.
struct RuleTable {
  std::array<std::vector<double>, kMaxQuadratureNodes + 1> x, w;
};

// Gauss–Legendre on [-1, 1] by Newton on P_n (three-term recurrence), mapped to U(0, 1):
// node (1 + t)/2, weight w/2 so the weights sum to 1.
RuleTable build_legendre() {
  RuleTable t;
  for (int n = 1; n <= kMaxQuadratureNodes; ++n) {
    std::vector<double>& x = t.x[n];
    std::vector<double>& w = t.w[n];
    x.assign(n, 0.0);
    w.assign(n, 0.0);
    for (int i = 0; i < (n + 1) / 2; ++i) {
      double z = std::cos(kPi * (i + 0.75) / (n + 0.5));  // Tricomi's first guess
      double dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = 0.0;
        for (int j = 1; j <= n; ++j) {  // P_j = ((2j-1) z P_{j-1} - (j-1) P_{j-2}) / j
          const double p2 = p1;
          p1 = p0;
          p0 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p2) / j;
        }
        dp = n * (z * p0 - p1) / (z * z - 1.0);  // P_n'
        const double dz = p0 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      // Recompute P_n' at the converged root for the weight 2 / ((1 - z^2) P_n'^2).
      double p0 = 1.0, p1 = 0.0;
      for (int j = 1; j <= n; ++j) {
        const double p2 = p1;
        p1 = p0;
        p0 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p2) / j;
      }
      dp = n * (z * p0 - p1) / (z * z - 1.0);
      const double wt = 2.0 / ((1.0 - z * z) * dp * dp);
      x[i] = 0.5 * (1.0 - z);
      x[n - 1 - i] = 0.5 * (1.0 + z);
      w[i] = w[n - 1 - i] = 0.5 * wt;
    }
  }
  return t;
}

// Gauss–Hermite for the weight e^(-t^2) by Newton on the orthonormal Hermite functions
// (Numerical Recipes' gauher recurrence, stable for large n), mapped to N(0, 1):
// node sqrt(2) t, weight w / sqrt(pi).
RuleTable build_hermite() {
  RuleTable t;
  const double pim4 = std::pow(kPi, -0.25);
  for (int n = 1; n <= kMaxQuadratureNodes; ++n) {
    std::vector<double>& x = t.x[n];
    std::vector<double>& w = t.w[n];
    x.assign(n, 0.0);
    w.assign(n, 0.0);
    std::vector<double> root((n + 1) / 2);
    double z = 0.0;
    for (int i = 0; i < (n + 1) / 2; ++i) {
      // Initial guesses for the largest roots, then from the previous roots.
      if (i == 0)
        z = std::sqrt(2.0 * n + 1.0) - 1.85575 * std::pow(2.0 * n + 1.0, -1.0 / 6.0);
      else if (i == 1)
        z -= 1.14 * std::pow(static_cast<double>(n), 0.426) / z;
      else if (i == 2)
        z = 1.86 * z - 0.86 * root[0];
      else if (i == 3)
        z = 1.91 * z - 0.91 * root[1];
      else
        z = 2.0 * z - root[i - 2];
      // Orthonormal Hermite recurrence: returns h_n(z) and sets pp = h_n'(z).
      double pp = 0.0;
      auto hermite = [&](double x) {
        double p1 = pim4, p2 = 0.0;
        for (int j = 0; j < n; ++j) {
          const double p3 = p2;
          p2 = p1;
          p1 = x * std::sqrt(2.0 / (j + 1)) * p2 - std::sqrt(static_cast<double>(j) / (j + 1)) * p3;
        }
        pp = std::sqrt(2.0 * n) * p2;
        return p1;
      };
      for (int it = 0; it < 200; ++it) {
        const double dz = hermite(z) / pp;  // Newton step
        z -= dz;
        if (std::abs(dz) <= 1e-15 * std::max(1.0, std::abs(z))) break;
      }
      hermite(z);  // pp at the converged root, for the weight
      root[i] = z;
      const double wt = 2.0 / (pp * pp);
      x[i] = -std::sqrt(2.0) * z;
      x[n - 1 - i] = std::sqrt(2.0) * z;
      w[i] = w[n - 1 - i] = wt / std::sqrt(kPi);
    }
    if (n % 2 == 1) x[n / 2] = 0.0;
  }
  return t;
}

const RuleTable& legendre_table() {
  static const RuleTable table = build_legendre();
  return table;
}

const RuleTable& hermite_table() {
  static const RuleTable table = build_hermite();
  return table;
}

QuadratureRule rule_of(const RuleTable& t, int n) {
  if (n < 1) n = 1;
  if (n > kMaxQuadratureNodes) n = kMaxQuadratureNodes;
  return {t.x[n].data(), t.w[n].data(), n};
}

}  // namespace

double expint_e1(double x) {
  if (std::isnan(x) || x < 0.0) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return std::numeric_limits<double>::infinity();
  if (x <= 1.0) return e1_series(x);
  return std::exp(-x) * e1_scaled_fraction(x);
}

double expint_e1_scaled(double x) {
  if (std::isnan(x) || x < 0.0) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return std::numeric_limits<double>::infinity();
  if (std::isinf(x)) return 0.0;
  if (x <= 1.0) return std::exp(x) * e1_series(x);
  return e1_scaled_fraction(x);
}

QuadratureRule gauss_hermite_normal(int n) { return rule_of(hermite_table(), n); }
QuadratureRule gauss_legendre_unit(int n) { return rule_of(legendre_table(), n); }

}  // namespace mfswarm
