// `cucker_smale` control: one explicit step of the full-information Cucker–Smale velocity ODE with
// Cucker and Dong's singular repulsion (docs/model.md section 9), by exact sums over all pairs;
// the repulsion leaves out the pairs closer than the near radius, which the close pairs' flow
// flies in sub-steps (cucker_smale_near.cpp). Each row i reads
// every partner j in index order through fixed blocks, so its result does not depend on which
// thread ran it; nothing is allocated.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sim_internal.hpp"

namespace mfswarm::detail {
namespace {

constexpr int kCsPartnerBlock = 256;  // partners j per block of the weight arrays [-]

// The kernel's shape: beta = 1/2 (the paper's) and theta = 3/2 take a square root instead of
// exp(-beta log(.)) on SLEEF's vector kernels.
struct CsKernel {
  double c = 0.0;  // 1 / gamma [m^2]
  double beta = 0.0, theta = 0.0;
  double near2 = 0.0;  // the near radius R^2 [m^2]
  bool beta_half = false, theta_three_halves = false, repulse = false;
  VecIsa isa = VecIsa::sse2;
};

// v[j] = v[j]^-a for j < m, as exp(-a log v) on SLEEF's vector kernels.
void cs_neg_pow(double* v, int m, double a, VecIsa isa) {
  vec_log(v, v, m, isa);
  for (int j = 0; j < m; ++j) v[j] *= -a;
  vec_exp(v, v, m, isa);
}

// w[j] = (c + s[j])^-beta, and with repulsion f[j] = s[j]^-theta from the near radius on, else 0
// (a coincident pair, s = 0, has no direction anyway), for j < m.
void cs_weights(const CsKernel& k, const double* s, int m, double* w, double* f) {
  if (k.beta_half) {
#pragma omp simd
    for (int j = 0; j < m; ++j) w[j] = 1.0 / std::sqrt(k.c + s[j]);
  } else {
    for (int j = 0; j < m; ++j) w[j] = k.c + s[j];
    cs_neg_pow(w, m, k.beta, k.isa);
  }
  if (!k.repulse) return;
  if (k.theta_three_halves) {
#pragma omp simd
    for (int j = 0; j < m; ++j) f[j] = s[j] > 0.0 ? 1.0 / (s[j] * std::sqrt(s[j])) : 0.0;
  } else {
    for (int j = 0; j < m; ++j) f[j] = s[j] > 0.0 ? s[j] : 1.0;
    cs_neg_pow(f, m, k.theta, k.isa);
    for (int j = 0; j < m; ++j) f[j] = s[j] > 0.0 ? f[j] : 0.0;
  }
#pragma omp simd
  for (int j = 0; j < m; ++j) f[j] = s[j] < k.near2 ? 0.0 : f[j];
}

// The next velocities of rows [i0, i1).
template <bool kPlane>
void cs_rows(const StepParams& p, const CsKernel& k, SwarmState& st, int i0, int i1) {
  const int n = st.n;
  const double* x = st.x.data();
  const double* y = st.y.data();
  const double* vx = st.vx.data();
  const double* vy = st.vy.data();
  alignas(64) double s[kCsPartnerBlock], dxs[kCsPartnerBlock], dys[kCsPartnerBlock];
  alignas(64) double w[kCsPartnerBlock], f[kCsPartnerBlock];
  for (int i = i0; i < i1; ++i) {
    const double xi = x[i], yi = kPlane ? y[i] : 0.0;
    const double vxi = vx[i], vyi = kPlane ? vy[i] : 0.0;
    double ax = 0.0, ay = 0.0, rx = 0.0, ry = 0.0;  // alignment and repulsion sums
    for (int j0 = 0; j0 < n; j0 += kCsPartnerBlock) {
      const int m = std::min(kCsPartnerBlock, n - j0);
#pragma omp simd
      for (int j = 0; j < m; ++j) {
        const double dx = x[j0 + j] - xi;
        const double dy = kPlane ? y[j0 + j] - yi : 0.0;
        dxs[j] = dx;
        dys[j] = dy;
        s[j] = dx * dx + dy * dy;
      }
      cs_weights(k, s, m, w, f);
      // Row i's own term is w (v_i - v_i) = 0 and f = 0: no test for j = i is needed.
#pragma omp simd reduction(+ : ax, ay)
      for (int j = 0; j < m; ++j) {
        ax += w[j] * (vx[j0 + j] - vxi);
        if constexpr (kPlane) ay += w[j] * (vy[j0 + j] - vyi);
      }
      if (k.repulse) {
#pragma omp simd reduction(+ : rx, ry)
        for (int j = 0; j < m; ++j) {
          rx -= f[j] * dxs[j];
          if constexpr (kPlane) ry -= f[j] * dys[j];
        }
      }
    }
    st.cs_vx[i] = vxi + p.cs_align_gain * ax + p.cs_repulse_gain * rx;
    st.cs_vy[i] = kPlane ? vyi + p.cs_align_gain * ay + p.cs_repulse_gain * ry : 0.0;
  }
}

}  // namespace

void cucker_smale_update(const StepParams& p, SwarmState& st, SlabPool* pool) {
  CsKernel k;
  k.c = p.cs_inv_gamma;
  k.beta = p.cs_beta;
  k.theta = p.cs_theta;
  k.beta_half = p.cs_beta == 0.5;
  k.theta_three_halves = p.cs_theta == 1.5;
  k.repulse = p.cs_repulse_gain > 0.0;
  k.near2 = p.cs_near_radius * p.cs_near_radius;
  k.isa = best_vec_isa();
  const int n = st.n;
  if (p.cs_mesh) {  // the line without repulsion (validated): v_i + dt K_a / N A_i
    cucker_smale_mesh(p, st, st.cs_vx.data(), pool);
    for (int i = 0; i < n; ++i) st.cs_vx[i] = st.vx[i] + p.cs_align_gain * st.cs_vx[i];
    st.vx.swap(st.cs_vx);
    return;
  }
  const int tasks = (n + kCuckerSmaleRows - 1) / kCuckerSmaleRows;
  const bool plane = p.dims == 2;
  run_slabs(pool, tasks, [&](int t) {
    const int i0 = t * kCuckerSmaleRows, i1 = std::min(n, i0 + kCuckerSmaleRows);
    if (plane) {
      cs_rows<true>(p, k, st, i0, i1);
    } else {
      cs_rows<false>(p, k, st, i0, i1);
    }
  });
  st.vx.swap(st.cs_vx);
  st.vy.swap(st.cs_vy);
}

}  // namespace mfswarm::detail
