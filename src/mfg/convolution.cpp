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

// 5-point Gauss-Legendre on [-1, 1].
constexpr double kGaussX[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                               0.9061798459386640};
constexpr double kGaussW[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};

// Copies the leading rows x cols block of a (row stride sa) into b transposed (row stride sb),
// tile by tile so that both sides stay in cache.
void transpose(const std::complex<double>* a, int rows, int cols, int sa, std::complex<double>* b,
               int sb) {
  constexpr int kTile = 16;
  for (int i0 = 0; i0 < rows; i0 += kTile)
    for (int j0 = 0; j0 < cols; j0 += kTile) {
      const int i1 = std::min(rows, i0 + kTile), j1 = std::min(cols, j0 + kTile);
      for (int i = i0; i < i1; ++i)
        for (int j = j0; j < j1; ++j)
          b[static_cast<size_t>(j) * sb + i] = a[static_cast<size_t>(i) * sa + j];
    }
}

}  // namespace

std::vector<double> quadrature_weights(int n, double dx, const std::function<double(double)>& f) {
  // 5-point Gauss-Legendre on 16 sub-intervals near the peak, on 2 sub-intervals elsewhere.
  std::vector<double> w(2 * n - 1);
  for (int k = 0; k < n; ++k) {
    const int sub = k <= 4 ? 16 : 2;
    const double h = dx / sub;
    double sum = 0.0;
    for (int s = 0; s < sub; ++s) {
      const double c = (k - 0.5) * dx + (s + 0.5) * h;
      for (int q = 0; q < 5; ++q) sum += 0.5 * h * kGaussW[q] * f(c + 0.5 * h * kGaussX[q]);
    }
    w[n - 1 + k] = sum;
    w[n - 1 - k] = sum;
  }
  return w;
}

std::vector<double> quadrature_weights(int nx, int ny, double dx, double dy,
                                       const std::function<double(double)>& f) {
  // The same rule per axis (16 sub-intervals within 4 cells of the peak on both axes, else 2);
  // the kernel is even in each axis, so one quadrant is computed and mirrored.
  const int wy = 2 * ny - 1;
  std::vector<double> w(static_cast<size_t>(2 * nx - 1) * wy);
  std::vector<double> px, py;  // quadrature points and weights along each axis of one cell
  std::vector<double> wx, wyv;
  auto rule = [](int k, double h0, int sub, std::vector<double>& pts, std::vector<double>& wts) {
    pts.clear();
    wts.clear();
    const double h = h0 / sub;
    for (int s = 0; s < sub; ++s) {
      const double c = (k - 0.5) * h0 + (s + 0.5) * h;
      for (int q = 0; q < 5; ++q) {
        pts.push_back(c + 0.5 * h * kGaussX[q]);
        wts.push_back(0.5 * h * kGaussW[q]);
      }
    }
  };
  for (int k = 0; k < nx; ++k)
    for (int l = 0; l < ny; ++l) {
      const int sub = (k <= 4 && l <= 4) ? 16 : 2;
      rule(k, dx, sub, px, wx);
      rule(l, dy, sub, py, wyv);
      double sum = 0.0;
      for (size_t a = 0; a < px.size(); ++a) {
        double inner = 0.0;
        for (size_t b = 0; b < py.size(); ++b) inner += wyv[b] * f(std::hypot(px[a], py[b]));
        sum += wx[a] * inner;
      }
      for (int sx : {-1, 1})
        for (int sy : {-1, 1})
          w[static_cast<size_t>(nx - 1 + sx * k) * wy + (ny - 1 + sy * l)] = sum;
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

std::vector<double> interaction_weights(int nx, int ny, double dx, double dy, double gamma,
                                        double beta) {
  const double eps = 1.0 / gamma;
  if (beta == 0.5)
    return quadrature_weights(nx, ny, dx, dy,
                              [eps](double d) { return 1.0 / std::sqrt(eps + d * d); });
  return quadrature_weights(nx, ny, dx, dy,
                            [eps, beta](double d) { return std::pow(eps + d * d, -beta); });
}

std::vector<double> gaussian_weights(int nx, int ny, double dx, double dy, double width) {
  // exp(-|z|^2 / (2 w^2)) is the product of the axes' Gaussians: its cell integrals are products.
  const std::vector<double> gx = gaussian_weights(nx, dx, width),
                            gy = gaussian_weights(ny, dy, width);
  std::vector<double> w(gx.size() * gy.size());
  for (size_t k = 0; k < gx.size(); ++k)
    for (size_t l = 0; l < gy.size(); ++l) w[k * gy.size() + l] = gx[k] * gy[l];
  return w;
}

void direct_convolution(const std::vector<double>& w, const double* in, double* out, int nx,
                        int ny) {
  const int wy = 2 * ny - 1;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      double sum = 0.0;
      for (int a = 0; a < nx; ++a)
        for (int b = 0; b < ny; ++b)
          sum += w[static_cast<size_t>(i - a + nx - 1) * wy + (j - b + ny - 1)] * in[a * ny + b];
      out[i * ny + j] = sum;
    }
}

FftConvolution::FftConvolution(int nx, int ny)
    : nx_(nx),
      ny_(ny),
      lx_(good_fft_size(2 * nx - 1)),
      ly_(ny > 1 ? good_fft_size(2 * ny - 1) : 1),
      ncy_(ny > 1 ? ly_ / 2 + 1 : 1),
      nc_(ny > 1 ? lx_ * ncy_ : lx_ / 2 + 1) {
  const int rows = ny_ > 1 ? nx_ : 1;  // the plane transforms only the nx rows that hold data
  real_ = fftw_alloc_real(static_cast<size_t>(rows) * (ny_ > 1 ? ly_ : lx_));
  out_ = fftw_alloc_real(static_cast<size_t>(rows) * (ny_ > 1 ? ly_ : lx_));
  spec_ = reinterpret_cast<std::complex<double>*>(fftw_alloc_complex(nc_));
  work_ = reinterpret_cast<std::complex<double>*>(fftw_alloc_complex(nc_));
  auto* spec = reinterpret_cast<fftw_complex*>(spec_);
  auto* work = reinterpret_cast<fftw_complex*>(work_);
  // FFTW_ESTIMATE plans are a function of the sizes alone, so every object of one size computes
  // the same bits (which a solve's threads rely on).
  const std::lock_guard<std::mutex> lock(planner_mutex());
  if (ny_ > 1) {
    // The plane's 2-D transform by hand, pruned and with every 1-D transform contiguous (FFTW's
    // estimated 2-D plan runs its column pass strided, about twice as slow at 600 x 600):
    // r2c along y of the nx data rows only (the padding rows transform to zero), a transpose,
    // c2c along x over contiguous rows; the spectrum and the kernels are kept transposed,
    // (ly/2 + 1) x lx; the inverse runs the same steps backwards and keeps the nx x ny outputs.
    rows_ = reinterpret_cast<std::complex<double>*>(
        fftw_alloc_complex(static_cast<size_t>(nx_) * ncy_));
    auto* rows_c = reinterpret_cast<fftw_complex*>(rows_);
    const int ly = ly_, lx = lx_;
    plan_forward_ = fftw_plan_many_dft_r2c(1, &ly, nx_, real_, nullptr, 1, ly_, rows_c, nullptr, 1,
                                           ncy_, FFTW_ESTIMATE);
    plan_cols_forward_ = fftw_plan_many_dft(1, &lx, ncy_, spec, nullptr, 1, lx_, spec, nullptr, 1,
                                            lx_, FFTW_FORWARD, FFTW_ESTIMATE);
    plan_cols_inverse_ = fftw_plan_many_dft(1, &lx, ncy_, work, nullptr, 1, lx_, work, nullptr, 1,
                                            lx_, FFTW_BACKWARD, FFTW_ESTIMATE);
    plan_inverse_ = fftw_plan_many_dft_c2r(1, &ly, nx_, rows_c, nullptr, 1, ncy_, out_, nullptr, 1,
                                           ly_, FFTW_ESTIMATE);
    std::fill(real_, real_ + static_cast<size_t>(nx_) * ly_, 0.0);
  } else {
    plan_forward_ = fftw_plan_dft_r2c_1d(lx_, real_, spec, FFTW_ESTIMATE);
    plan_inverse_ = fftw_plan_dft_c2r_1d(lx_, work, out_, FFTW_ESTIMATE);
    std::fill(real_, real_ + lx_, 0.0);
  }
}

double FftConvolution::bytes(int nx, int ny, int kernels) {
  const double lx = good_fft_size(2 * nx - 1), ly = ny > 1 ? good_fft_size(2 * ny - 1) : 1;
  const double ncy = ny > 1 ? std::floor(ly / 2) + 1 : 1;
  const double nc = ny > 1 ? lx * ncy : std::floor(lx / 2) + 1;  // complex values per spectrum
  const double real = ny > 1 ? nx * ly : lx;                     // real_ and out_ each
  const double rows = ny > 1 ? nx * ncy : 0.0;                   // complex
  return 8.0 * 2.0 * real + 16.0 * (2.0 * nc + rows + kernels * nc);
}

FftConvolution::~FftConvolution() {
  const std::lock_guard<std::mutex> lock(planner_mutex());
  for (void* p : {plan_forward_, plan_inverse_, plan_cols_forward_, plan_cols_inverse_})
    if (p) fftw_destroy_plan(static_cast<fftw_plan>(p));
  fftw_free(real_);
  fftw_free(out_);
  fftw_free(spec_);
  fftw_free(work_);
  fftw_free(rows_);
}

int FftConvolution::add_kernel(const std::vector<double>& w) {
  // Circular layout: offset (k, l) at index (k mod lx, l mod ly). Output i = sum_j w_(i-j) in_j
  // needs the kernel at offsets -(n-1) .. n-1 per axis, all distinct because L >= 2n - 1.
  const int len = lx_ * ly_, wy = 2 * ny_ - 1;
  std::vector<double> circ(len, 0.0);
  for (int k = -(nx_ - 1); k <= nx_ - 1; ++k)
    for (int l = -(ny_ - 1); l <= ny_ - 1; ++l)
      circ[((k + lx_) % lx_) * ly_ + (l + ly_) % ly_] =
          w[static_cast<size_t>(k + nx_ - 1) * wy + (l + ny_ - 1)];
  // A kernel fills every row, so it takes a full transform once (a plan of its own, made here).
  std::vector<std::complex<double>> full(ny_ > 1 ? static_cast<size_t>(lx_) * ncy_ : nc_);
  {
    const std::lock_guard<std::mutex> lock(planner_mutex());
    auto* out = reinterpret_cast<fftw_complex*>(full.data());
    fftw_plan p = ny_ > 1 ? fftw_plan_dft_r2c_2d(lx_, ly_, circ.data(), out, FFTW_ESTIMATE)
                          : fftw_plan_dft_r2c_1d(lx_, circ.data(), out, FFTW_ESTIMATE);
    fftw_execute(p);
    fftw_destroy_plan(p);
  }
  std::vector<std::complex<double>> spec(nc_);
  if (ny_ > 1)
    transpose(full.data(), lx_, ncy_, ncy_, spec.data(), lx_);  // to the (ly/2 + 1) x lx layout
  else
    spec = full;
  for (auto& c : spec) c /= static_cast<double>(len);  // FFTW's c2r is unnormalised
  kernels_.push_back(std::move(spec));
  return static_cast<int>(kernels_.size()) - 1;
}

void FftConvolution::forward(const double* in) {
  // The padding of real_ stays zero: the out-of-place r2c transform preserves its input.
  if (ny_ == 1) {
    std::memcpy(real_, in, sizeof(double) * nx_);
    fftw_execute(static_cast<fftw_plan>(plan_forward_));
    return;
  }
  for (int i = 0; i < nx_; ++i)
    std::memcpy(real_ + static_cast<size_t>(i) * ly_, in + static_cast<size_t>(i) * ny_,
                sizeof(double) * ny_);
  fftw_execute(static_cast<fftw_plan>(plan_forward_));
  // In place along x (FFTW's out-of-place plan here measured slower): the transpose fills the
  // first nx entries of each row of spec_, the padding is zeroed again.
  transpose(rows_, nx_, ncy_, ncy_, spec_, lx_);
  for (int q = 0; q < ncy_; ++q)
    std::fill(spec_ + static_cast<size_t>(q) * lx_ + nx_, spec_ + static_cast<size_t>(q + 1) * lx_,
              std::complex<double>(0.0));
  fftw_execute(static_cast<fftw_plan>(plan_cols_forward_));
}

void FftConvolution::inverse(int id, double* out) {
  const std::complex<double>* k = kernels_[id].data();
  // The product written out: std::complex's operator* calls __muldc3 (its inf/nan recovery),
  // several times slower, for values that are always finite here.
  const double* a = reinterpret_cast<const double*>(spec_);
  const double* b = reinterpret_cast<const double*>(k);
  double* w = reinterpret_cast<double*>(work_);
  for (int i = 0; i < nc_; ++i) {
    const double ar = a[2 * i], ai = a[2 * i + 1], br = b[2 * i], bi = b[2 * i + 1];
    w[2 * i] = ar * br - ai * bi;
    w[2 * i + 1] = ar * bi + ai * br;
  }
  if (ny_ == 1) {
    fftw_execute(static_cast<fftw_plan>(plan_inverse_));
    std::memcpy(out, out_, sizeof(double) * nx_);
    return;
  }
  fftw_execute(static_cast<fftw_plan>(plan_cols_inverse_));
  transpose(work_, ncy_, nx_, lx_, rows_, ncy_);  // only the nx rows of output that are kept
  fftw_execute(static_cast<fftw_plan>(plan_inverse_));
  for (int i = 0; i < nx_; ++i)
    std::memcpy(out + static_cast<size_t>(i) * ny_, out_ + static_cast<size_t>(i) * ly_,
                sizeof(double) * ny_);
}

}  // namespace mfswarm
