#pragma once
// Nonlocal terms on the line: out_i = sum_j w_(i-j) in_j for an even kernel sampled as cell
// integrals, w_k = int over cell k of f(x_i - y) dy (so that a cell-average density m gives
// S_i = int m(y) f(x_i - y) dy exactly for piecewise-constant m). The kernel is never truncated:
// the FFT is zero-padded to L >= 2n - 1 points, so the circular product is the linear one.
// FFTW plans and buffers are made once per object and reused; an object is not thread-safe.
#include <complex>
#include <functional>
#include <vector>

namespace mfswarm {

// Cell integrals w_k, k = -(n-1) .. n-1 (2n - 1 values, offset k at index k + n - 1), of the
// interaction 1/K(d) = (1/gamma + d^2)^-beta for cells of width dx [m]. beta = 1/2 uses the
// primitive asinh(d sqrt(gamma)); other beta use composite Gauss-Legendre quadrature.
std::vector<double> interaction_weights(int n, double dx, double gamma, double beta);

// Cell integrals of the smoothed collision indicator phi(d) = exp(-d^2 / (2 width^2)) [-].
std::vector<double> gaussian_weights(int n, double dx, double width);

// Cell integrals of any even function f by quadrature (the reference for the closed forms).
std::vector<double> quadrature_weights(int n, double dx, const std::function<double(double)>& f);

// O(n^2) direct sum, the twin of FftConvolution.
void direct_convolution(const std::vector<double>& weights, const double* in, double* out, int n);

class FftConvolution {
 public:
  explicit FftConvolution(int n);
  ~FftConvolution();
  FftConvolution(const FftConvolution&) = delete;
  FftConvolution& operator=(const FftConvolution&) = delete;

  // Registers a kernel (2n - 1 weights as above); returns its id. Call it before forward():
  // it uses the same scratch spectrum.
  int add_kernel(const std::vector<double>& weights);
  // Transforms `in` (n values); the spectrum stays until the next call.
  void forward(const double* in);
  // out (n values) = kernel `id` convolved with the last forward() input.
  void inverse(int id, double* out);
  // Both in one: out = kernel `id` * in.
  void apply(int id, const double* in, double* out) {
    forward(in);
    inverse(id, out);
  }
  int size() const { return n_; }
  int padded_size() const { return len_; }

 private:
  int n_ = 0;
  int len_ = 0;                           // FFT length L >= 2n - 1, a product of 2, 3, 5, 7
  double* real_ = nullptr;                // FFTW input buffer, zero beyond n (L)
  double* out_ = nullptr;                 // FFTW output buffer of the inverse (L)
  std::complex<double>* spec_ = nullptr;  // spectrum of the input (L/2 + 1)
  std::complex<double>* work_ = nullptr;  // product buffer (L/2 + 1)
  void* plan_forward_ = nullptr;          // fftw_plan, r2c real_ -> spec_
  void* plan_inverse_ = nullptr;          // fftw_plan, c2r work_ -> out_
  std::vector<std::vector<std::complex<double>>> kernels_;  // kernel spectra / L (L/2 + 1 each)
};

}  // namespace mfswarm
