#include "mfswarm/core/fft_convolution.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cstring>
#include <mutex>

namespace mfswarm {
namespace {

// FFTW's planner is not thread-safe (only fftw_execute is): plans are made and destroyed under
// this lock, so that solves may run in parallel threads (e.g. points of a sweep).
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

// The rows forward() transforms are a multiple of this, so that few plans are made [-].
constexpr int kRowQuantum = 8;

// Smallest L >= n whose prime factors are 2, 3, 5, 7 (FFTW is fastest on these).
int good_fft_size(int n) {
  for (int l = std::max(n, 2);; ++l) {
    int r = l;
    for (int p : {2, 3, 5, 7})
      while (r % p == 0) r /= p;
    if (r == 1) return l;
  }
}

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
    row_plans_.assign(static_cast<size_t>(nx_ / kRowQuantum + 1), nullptr);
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
  for (void* p : row_plans_)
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

void* FftConvolution::row_plan(int rows) {
  if (rows == nx_) return plan_forward_;
  void*& p = row_plans_[static_cast<size_t>(rows / kRowQuantum)];
  if (!p) {
    const std::lock_guard<std::mutex> lock(planner_mutex());
    const int ly = ly_;
    p = fftw_plan_many_dft_r2c(1, &ly, rows, real_, nullptr, 1, ly_,
                               reinterpret_cast<fftw_complex*>(rows_), nullptr, 1, ncy_,
                               FFTW_ESTIMATE);
  }
  return p;
}

void FftConvolution::forward(const double* in) {
  // The padding of real_ stays zero: the out-of-place r2c transform preserves its input.
  if (ny_ == 1) {
    std::memcpy(real_, in, sizeof(double) * nx_);
    fftw_execute(static_cast<fftw_plan>(plan_forward_));
    return;
  }
  // Only the rows [r0, r0 + rows) that hold data are transformed along y (the solver's density
  // fills part of the domain, and a zero row's spectrum is zero), rounded up to kRowQuantum rows.
  auto zero_row = [&](int i) {
    const double* r = in + static_cast<size_t>(i) * ny_;
    return std::all_of(r, r + ny_, [](double v) { return v == 0.0; });
  };
  int r0 = 0, r1 = nx_;
  while (r0 < r1 && zero_row(r0)) ++r0;
  while (r1 > r0 && zero_row(r1 - 1)) --r1;
  int rows = std::min(nx_, (r1 - r0 + kRowQuantum - 1) / kRowQuantum * kRowQuantum);
  r0 = std::min(r0, nx_ - rows);
  // A plan applies to arrays of its own alignment (FFTW's new-array execute); else all rows.
  if (fftw_alignment_of(real_ + static_cast<size_t>(r0) * ly_) != fftw_alignment_of(real_) ||
      fftw_alignment_of(reinterpret_cast<double*>(rows_ + static_cast<size_t>(r0) * ncy_)) !=
          fftw_alignment_of(reinterpret_cast<double*>(rows_))) {
    r0 = 0;
    rows = nx_;
  }
  for (int i = r0; i < r0 + rows; ++i)
    std::memcpy(real_ + static_cast<size_t>(i) * ly_, in + static_cast<size_t>(i) * ny_,
                sizeof(double) * ny_);
  if (rows > 0)
    fftw_execute_dft_r2c(static_cast<fftw_plan>(row_plan(rows)),
                         real_ + static_cast<size_t>(r0) * ly_,
                         reinterpret_cast<fftw_complex*>(rows_ + static_cast<size_t>(r0) * ncy_));
  // In place along x (FFTW's out-of-place plan here measured slower): the transpose fills
  // entries r0 .. r0 + rows of each row of spec_, the rest is zeroed again.
  transpose(rows_ + static_cast<size_t>(r0) * ncy_, rows, ncy_, ncy_, spec_ + r0, lx_);
  for (int q = 0; q < ncy_; ++q) {
    std::complex<double>* row = spec_ + static_cast<size_t>(q) * lx_;
    std::fill(row, row + r0, std::complex<double>(0.0));
    std::fill(row + r0 + rows, row + lx_, std::complex<double>(0.0));
  }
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
