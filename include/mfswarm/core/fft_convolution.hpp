#pragma once
// Discrete linear convolution on the line and in the plane by FFT: out_i = sum_j w_(i-j) in_j for
// an even kernel of (2 nx - 1) x (2 ny - 1) weights. The kernel is never truncated: the FFT is
// zero-padded to L >= 2n - 1 points per axis, so the circular product is the linear one. FFTW
// plans and buffers are made once per object and reused; an object is not thread-safe (give each
// thread its own), and plans are made under a lock, so objects may be built in parallel threads.
//
// Plane layout: fields are row-major over (x, y), cell (i, j) at i * ny + j; a kernel has
// (2 nx - 1) x (2 ny - 1) weights, offset (k, l) at (k + nx - 1) * (2 ny - 1) + (l + ny - 1). With
// ny = 1 both are the line's layout. The solver (mfg/convolution.hpp) and the Cucker–Smale mesh
// (sim) use it.
#include <complex>
#include <vector>

namespace mfswarm {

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
  // Plane: r2c plans over k kRowQuantum rows (slot k), made when first needed: forward()
  // transforms only the rows that hold data, whose spectra are the only ones not zero.
  std::vector<void*> row_plans_;
  void* row_plan(int rows);  // the plan over `rows` rows (a multiple of kRowQuantum, or nx)
};

}  // namespace mfswarm
