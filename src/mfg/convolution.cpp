#include "mfswarm/mfg/convolution.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

#include "mfswarm/core/units.hpp"

namespace mfswarm {
namespace {

// FFTW's planner is not thread-safe (only fftw_execute is): plans are made and destroyed under
// this lock, so that solves may run in parallel threads (e.g. points of a sweep).
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

// Smallest L >= n whose prime factors are 2, 3, 5, 7 (FFTW is fastest on these).
int good_fft_size(int n) {
  for (int l = std::max(n, 2);; ++l) {
    int r = l;
    for (int p : {2, 3, 5, 7})
      while (r % p == 0) r /= p;
    if (r == 1) return l;
  }
}

// Cell integrals from a primitive F: w_k = F(k dx + dx/2) - F(k dx - dx/2).
template <class Primitive>
std::vector<double> from_primitive(int n, double dx, Primitive prim) {
  std::vector<double> w(2 * n - 1);
  for (int k = 0; k < n; ++k) {
    const double v = prim((k + 0.5) * dx) - prim((k - 0.5) * dx);
    w[n - 1 + k] = v;
    w[n - 1 - k] = v;
  }
  return w;
}

}  // namespace

std::vector<double> quadrature_weights(int n, double dx, const std::function<double(double)>& f) {
  // 5-point Gauss-Legendre on 16 sub-intervals near the peak, on 2 sub-intervals elsewhere.
  static const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                               0.9061798459386640};
  static const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};
  std::vector<double> w(2 * n - 1);
  for (int k = 0; k < n; ++k) {
    const int sub = k <= 4 ? 16 : 2;
    const double h = dx / sub;
    double sum = 0.0;
    for (int s = 0; s < sub; ++s) {
      const double c = (k - 0.5) * dx + (s + 0.5) * h;
      for (int q = 0; q < 5; ++q) sum += 0.5 * h * wg[q] * f(c + 0.5 * h * xg[q]);
    }
    w[n - 1 + k] = sum;
    w[n - 1 - k] = sum;
  }
  return w;
}

std::vector<double> interaction_weights(int n, double dx, double gamma, double beta) {
  if (beta == 0.5) {
    // int (1/gamma + d^2)^(-1/2) dd = asinh(d sqrt(gamma))
    const double sg = std::sqrt(gamma);
    return from_primitive(n, dx, [sg](double d) { return std::asinh(d * sg); });
  }
  const double eps = 1.0 / gamma;
  return quadrature_weights(n, dx, [eps, beta](double d) { return std::pow(eps + d * d, -beta); });
}

std::vector<double> gaussian_weights(int n, double dx, double width) {
  // int exp(-d^2 / (2 w^2)) dd = w sqrt(pi/2) erf(d / (w sqrt 2))
  const double c = width * std::sqrt(0.5 * kPi);
  const double s = 1.0 / (width * std::sqrt(2.0));
  return from_primitive(n, dx, [c, s](double d) { return c * std::erf(d * s); });
}

void direct_convolution(const std::vector<double>& w, const double* in, double* out, int n) {
  for (int i = 0; i < n; ++i) {
    double sum = 0.0;
    for (int j = 0; j < n; ++j) sum += w[i - j + n - 1] * in[j];
    out[i] = sum;
  }
}

FftConvolution::FftConvolution(int n) : n_(n), len_(good_fft_size(2 * n - 1)) {
  const int nc = len_ / 2 + 1;
  real_ = fftw_alloc_real(len_);
  out_ = fftw_alloc_real(len_);
  spec_ = reinterpret_cast<std::complex<double>*>(fftw_alloc_complex(nc));
  work_ = reinterpret_cast<std::complex<double>*>(fftw_alloc_complex(nc));
  const std::lock_guard<std::mutex> lock(planner_mutex());
  plan_forward_ =
      fftw_plan_dft_r2c_1d(len_, real_, reinterpret_cast<fftw_complex*>(spec_), FFTW_ESTIMATE);
  plan_inverse_ =
      fftw_plan_dft_c2r_1d(len_, reinterpret_cast<fftw_complex*>(work_), out_, FFTW_ESTIMATE);
  std::fill(real_, real_ + len_, 0.0);
}

FftConvolution::~FftConvolution() {
  const std::lock_guard<std::mutex> lock(planner_mutex());
  fftw_destroy_plan(static_cast<fftw_plan>(plan_forward_));
  fftw_destroy_plan(static_cast<fftw_plan>(plan_inverse_));
  fftw_free(real_);
  fftw_free(out_);
  fftw_free(spec_);
  fftw_free(work_);
}

int FftConvolution::add_kernel(const std::vector<double>& w) {
  // Circular layout: offset k at index k mod L. Output i = sum_j w_(i-j) in_j needs the kernel
  // at offsets -(n-1) .. n-1, all distinct mod L because L >= 2n - 1.
  std::fill(real_, real_ + len_, 0.0);
  for (int k = -(n_ - 1); k <= n_ - 1; ++k) real_[(k + len_) % len_] = w[k + n_ - 1];
  fftw_execute(static_cast<fftw_plan>(plan_forward_));
  std::fill(real_, real_ + len_, 0.0);  // the zero padding that forward() relies on
  const int nc = len_ / 2 + 1;
  std::vector<std::complex<double>> spec(spec_, spec_ + nc);
  for (auto& c : spec) c /= static_cast<double>(len_);  // FFTW's c2r is unnormalised
  kernels_.push_back(std::move(spec));
  return static_cast<int>(kernels_.size()) - 1;
}

void FftConvolution::forward(const double* in) {
  // real_[n, L) stays zero: the out-of-place r2c transform preserves its input.
  std::memcpy(real_, in, sizeof(double) * n_);
  fftw_execute(static_cast<fftw_plan>(plan_forward_));
}

void FftConvolution::inverse(int id, double* out) {
  const int nc = len_ / 2 + 1;
  const std::complex<double>* k = kernels_[id].data();
  for (int i = 0; i < nc; ++i) work_[i] = spec_[i] * k[i];
  fftw_execute(static_cast<fftw_plan>(plan_inverse_));
  std::memcpy(out, out_, sizeof(double) * n_);
}

}  // namespace mfswarm
