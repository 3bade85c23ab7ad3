#pragma once
// Nonlocal terms on the line and in the plane: out_i = sum_j w_(i-j) in_j for an even kernel
// sampled as cell integrals, w_k = int over cell k of f(x_i - y) dy (so that a cell-average density
// m gives S_i = int m(y) f(x_i - y) dy exactly for piecewise-constant m). The kernel is never
// truncated: the FFT is zero-padded to L >= 2n - 1 points per axis, so the circular product is the
// linear one. FFTW plans and buffers are made once per object and reused; an object is not
// thread-safe (a solve gives each thread its own).
//
// Plane layout: fields are row-major over (x, y), cell (i, j) at i * ny + j; a kernel has
// (2 nx - 1) x (2 ny - 1) weights, offset (k, l) at (k + nx - 1) * (2 ny - 1) + (l + ny - 1). With
// ny = 1 both are the line's layout.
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

// Plane: cell integrals over the dx x dy cells of f(|z|) (tensor Gauss-Legendre, finer near the
// peak), for 1/K and, separably, for the Gaussian phi.
std::vector<double> quadrature_weights(int nx, int ny, double dx, double dy,
                                       const std::function<double(double)>& f);
std::vector<double> interaction_weights(int nx, int ny, double dx, double dy, double gamma,
                                        double beta);
std::vector<double> gaussian_weights(int nx, int ny, double dx, double dy, double width);

// O(n^2) direct sum, the twin of FftConvolution (ny = 1: the line).
void direct_convolution(const std::vector<double>& weights, const double* in, double* out, int nx,
                        int ny = 1);

class FftConvolution {
 public:
  explicit FftConvolution(int nx, int ny = 1);
  ~FftConvolution();
  FftConvolution(const FftConvolution&) = delete;
  FftConvolution& operator=(const FftConvolution&) = delete;

  // Registers a kernel ((2nx - 1)(2ny - 1) weights as above); returns its id. Call it before
  // forward(): it uses the same scratch spectrum.
  int add_kernel(const std::vector<double>& weights);
  // Transforms `in` (nx ny values); the spectrum stays until the next call.
  void forward(const double* in);
  // out (nx ny values) = kernel `id` convolved with the last forward() input.
  void inverse(int id, double* out);
  // Both in one: out = kernel `id` * in.
  void apply(int id, const double* in, double* out) {
    forward(in);
    inverse(id, out);
  }
  int size() const { return nx_ * ny_; }
  // Resident size of an object for nx x ny cells with `kernels` kernels [bytes]: the FFTW buffers
  // and the kernels' spectra (mfg/memory.hpp counts one per solver thread).
  static double bytes(int nx, int ny, int kernels);
  int padded_size() const { return lx_ * ly_; }

 private:
  int nx_ = 0, ny_ = 1;
  int lx_ = 0, ly_ = 1;  // FFT lengths L >= 2n - 1 per axis (ly = 1 on the line), 2-3-5-7 numbers
  int ncy_ = 1;          // plane: ly / 2 + 1, the half spectrum along y
  int nc_ = 0;  // spectrum length: ncy lx in the plane (stored transposed), lx / 2 + 1 on the line
  double* real_ = nullptr;                // r2c input, zero outside the data (nx ly; line lx)
  double* out_ = nullptr;                 // c2r output (nx ly; line lx)
  std::complex<double>* spec_ = nullptr;  // spectrum of the input (nc)
  std::complex<double>* work_ = nullptr;  // product buffer (nc)
  std::complex<double>* rows_ = nullptr;  // plane: the rows' half spectra (nx ncy)
  void* plan_forward_ = nullptr;          // fftw_plan: r2c real_ -> spec_ (plane: -> rows_)
  void* plan_inverse_ = nullptr;          // fftw_plan: c2r work_ -> out_ (plane: rows_ -> out_)
  void* plan_cols_forward_ = nullptr;     // plane: c2c along x, spec_ in place
  void* plan_cols_inverse_ = nullptr;     // plane: c2c along x, work_ in place
  std::vector<std::vector<std::complex<double>>> kernels_;  // spectra / (lx ly), spec_'s layout
};

}  // namespace mfswarm
