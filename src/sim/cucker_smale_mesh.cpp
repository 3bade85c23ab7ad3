// `cucker_smale` on the mesh (sim_internal.hpp, docs/model.md section 9): the alignment sums of
// N UAVs on the line in O(N + M log M) per step for M cells over the swarm's extent, instead of
// the exact pairs' O(N^2). The kernel psi(r) = (1/gamma + r^2)^-beta is smooth on the scale of
// the cells (its width is 1/sqrt(gamma)), so one grid without a near-field correction meets the
// bound kCsMeshTolerance. Written here: no library offers a particle-mesh sum; the FFT is FFTW's
// through core's FftConvolution.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "mfswarm/core/fft_convolution.hpp"
#include "sim_internal.hpp"

namespace mfswarm::detail {

class CsMesh {
 public:
  CsMesh(double step, double inv_gamma, double beta)
      : step_(step), inv_gamma_(inv_gamma), beta_(beta) {}

  void sums(const double* x, const double* v, int n, double* out, SlabPool* pool) {
    // The extent of the finite positions (a non-finite one, counted by the SDE phase, gets NaN).
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < n; ++i)
      if (std::isfinite(x[i])) {
        lo = std::min(lo, x[i]);
        hi = std::max(hi, x[i]);
      }
    if (!(lo <= hi)) {
      std::fill(out, out + n, NAN);
      return;
    }
    // Cells on the global lattice k step, so that the mesh does not depend on the extent's edges.
    const double base = std::floor(lo / step_);
    const int cells = static_cast<int>(std::floor(hi / step_) - base) + 2;
    reserve(cells);
    std::fill(mass_.begin(), mass_.begin() + used_, 0.0);
    std::fill(momentum_.begin(), momentum_.begin() + used_, 0.0);
    used_ = cells;
    for (int i = 0; i < n; ++i) {  // cloud-in-cell deposit, in UAV order
      if (!std::isfinite(x[i]) || !std::isfinite(v[i])) continue;
      const double t = x[i] / step_ - base;
      const int a = static_cast<int>(t);
      const double f = t - a;
      mass_[a] += 1.0 - f;
      mass_[a + 1] += f;
      momentum_[a] += (1.0 - f) * v[i];
      momentum_[a + 1] += f * v[i];
    }
    conv_->apply(kernel_, mass_.data(), s_.data());
    conv_->apply(kernel_, momentum_.data(), q_.data());
    for_slabs(pool, n, [&](int, int i0, int i1) {
      for (int i = i0; i < i1; ++i) {
        if (!std::isfinite(x[i])) {
          out[i] = NAN;
          continue;
        }
        const double t = x[i] / step_ - base;
        const int a = static_cast<int>(t);
        const double f = t - a;
        const double s = (1.0 - f) * s_[a] + f * s_[a + 1];
        const double q = (1.0 - f) * q_[a] + f * q_[a + 1];
        out[i] = q - v[i] * s;  // sum_j psi~_ij (v_j - v_i): the j = i terms cancel
      }
    });
  }

 private:
  // Grows the mesh to at least `cells` (by half again, so that a spreading swarm re-plans its FFT
  // a few times only); the kernel's point values psi(k step), |k| < capacity.
  void reserve(int cells) {
    if (cells <= capacity_) return;
    capacity_ = std::max(cells, capacity_ + capacity_ / 2);
    conv_ = std::make_unique<FftConvolution>(capacity_);
    std::vector<double> w(2 * static_cast<size_t>(capacity_) - 1);
    for (int k = -(capacity_ - 1); k < capacity_; ++k) {
      const double r = k * step_;
      w[k + capacity_ - 1] = std::pow(inv_gamma_ + r * r, -beta_);
    }
    kernel_ = conv_->add_kernel(w);
    for (auto* f : {&mass_, &momentum_, &s_, &q_}) f->assign(capacity_, 0.0);
    used_ = 0;
  }

  double step_, inv_gamma_, beta_;
  int capacity_ = 0, used_ = 0, kernel_ = -1;
  std::unique_ptr<FftConvolution> conv_;
  std::vector<double> mass_, momentum_, s_, q_;  // per cell: deposits and their convolutions
};

void cucker_smale_mesh(const StepParams& p, SwarmState& st, double* out, SlabPool* pool) {
  if (!st.cs_mesh) st.cs_mesh = std::make_shared<CsMesh>(p.cs_mesh_step, p.cs_inv_gamma, p.cs_beta);
  st.cs_mesh->sums(st.x.data(), st.vx.data(), st.n, out, pool);
}

}  // namespace mfswarm::detail
