#include "mfswarm/policy/sampler.hpp"

#include <algorithm>
#include <cmath>

namespace mfswarm {
namespace {

// Lower index and weight of the upper neighbour on a uniform axis, clamped to the axis.
struct Bracket {
  int i;
  double w;
};
Bracket bracket(const UniformAxis& a, double x, bool& clamped) {
  const double s = (x - a.origin) / a.step;
  if (!(s >= 0.0)) {  // also catches NaN
    clamped = clamped || s < 0.0 || std::isnan(s);
    return {0, 0.0};
  }
  if (s >= a.size - 1) {
    clamped = clamped || s > a.size - 1;
    return {a.size - 2, 1.0};
  }
  const int i = static_cast<int>(s);
  return {i, s - i};
}

// Corners of the interpolation cell: up to 8 (t, x, y) corners with weights.
struct Stencil {
  int n = 0;
  long cell[8];  // flat (t, x[, y]) index
  double w[8];
  long space[4];  // flat spatial index of each spatial corner (for time-independent fields)
  double ws[4];
  int ns = 0;
};

Stencil stencil(const PolicyTable& t, double time, const double* z, bool& clamped) {
  Stencil st;
  const Bracket bt = bracket(t.time, time, clamped);
  const Bracket bx = bracket(t.space[0], z[0], clamped);
  if (t.dims == 1) {
    st.ns = 2;
    st.space[0] = bx.i;
    st.space[1] = bx.i + 1;
    st.ws[0] = 1.0 - bx.w;
    st.ws[1] = bx.w;
  } else {
    const Bracket by = bracket(t.space[1], z[1], clamped);
    st.ns = 4;
    const long y0 = by.i, y1 = by.i + 1;
    st.space[0] = bx.i * t.space[1].size + y0;
    st.space[1] = bx.i * t.space[1].size + y1;
    st.space[2] = (bx.i + 1) * t.space[1].size + y0;
    st.space[3] = (bx.i + 1) * t.space[1].size + y1;
    st.ws[0] = (1.0 - bx.w) * (1.0 - by.w);
    st.ws[1] = (1.0 - bx.w) * by.w;
    st.ws[2] = bx.w * (1.0 - by.w);
    st.ws[3] = bx.w * by.w;
  }
  const long nc = t.cells();
  for (int k = 0; k < 2; ++k) {
    const long ti = bt.i + k;
    const double wt = k == 0 ? 1.0 - bt.w : bt.w;
    for (int j = 0; j < st.ns; ++j) {
      st.cell[st.n] = ti * nc + st.space[j];
      st.w[st.n] = wt * st.ws[j];
      ++st.n;
    }
  }
  return st;
}

double scalar(const std::vector<double>& f, const Stencil& st) {
  double s = 0.0;
  for (int k = 0; k < st.n; ++k) s += st.w[k] * f[st.cell[k]];
  return s;
}

void vec(const std::vector<double>& f, const Stencil& st, int dims, std::array<double, 2>& out) {
  out = {0.0, 0.0};
  for (int k = 0; k < st.n; ++k)
    for (int d = 0; d < dims; ++d) out[d] += st.w[k] * f[st.cell[k] * dims + d];
}

}  // namespace

PolicySample PolicySampler::sample(double t, const double* z) const {
  PolicySample s;
  const Stencil st = stencil(table_, t, z, s.clamped);
  vec(velocity_, st, table_.dims, s.velocity);
  vec(grad_psi_, st, table_.dims, s.grad_psi);
  vec(table_.flock_q, st, table_.dims, s.flock_q);
  s.flock_s = scalar(table_.flock_s, st);
  for (int j = 0; j < st.ns; ++j) s.expected_rate += st.ws[j] * rate_[st.space[j]];
  return s;
}

bool PolicySampler::velocity(double t, const double* z, double* v) const {
  bool clamped = false;
  const Stencil st = stencil(table_, t, z, clamped);
  std::array<double, 2> out;
  vec(velocity_, st, table_.dims, out);
  for (int d = 0; d < table_.dims; ++d) v[d] = out[d];
  return clamped;
}

void PolicySampler::velocities(double t, const double* x, const double* y, int n, double* vx,
                               double* vy, const int* type) const {
  bool clamped = false;
  const Bracket bt = bracket(table_.time, t, clamped);
  const UniformAxis& ax = table_.space[0];
  const long nc = table_.cells();
  const double wt0 = 1.0 - bt.w, wt1 = bt.w;
  // The UAV's own type's velocity field (a typed table and `type`), else the sampler's.
  auto field = [&](int i) {
    return type != nullptr && !table_.types.empty() ? table_.types[type[i]].velocity.data()
                                                    : velocity_.data();
  };
  if (table_.dims == 1) {
    for (int i = 0; i < n; ++i) {
      const double* f0 = field(i) + bt.i * nc;  // the two time levels
      const double* f1 = f0 + nc;
      const Bracket bx = bracket(ax, x[i], clamped);
      const double w0 = 1.0 - bx.w, w1 = bx.w;
      // stencil() order: (t0, x0), (t0, x1), (t1, x0), (t1, x1), each weight wt * wx.
      double v = 0.0;
      v += wt0 * w0 * f0[bx.i];
      v += wt0 * w1 * f0[bx.i + 1];
      v += wt1 * w0 * f1[bx.i];
      v += wt1 * w1 * f1[bx.i + 1];
      vx[i] = v;
    }
    return;
  }
  const UniformAxis& ay = table_.space[1];
  for (int i = 0; i < n; ++i) {
    const double* f0 = field(i) + bt.i * nc * 2;
    const double* f1 = f0 + nc * 2;
    const Bracket bx = bracket(ax, x[i], clamped);
    const Bracket by = bracket(ay, y[i], clamped);
    const long y0 = by.i, y1 = by.i + 1;
    const long c[4] = {bx.i * ay.size + y0, bx.i * ay.size + y1, (bx.i + 1) * ay.size + y0,
                       (bx.i + 1) * ay.size + y1};
    const double ws[4] = {(1.0 - bx.w) * (1.0 - by.w), (1.0 - bx.w) * by.w, bx.w * (1.0 - by.w),
                          bx.w * by.w};
    double u = 0.0, v = 0.0;
    for (int k = 0; k < 4; ++k) {
      u += wt0 * ws[k] * f0[c[k] * 2];
      v += wt0 * ws[k] * f0[c[k] * 2 + 1];
    }
    for (int k = 0; k < 4; ++k) {
      u += wt1 * ws[k] * f1[c[k] * 2];
      v += wt1 * ws[k] * f1[c[k] * 2 + 1];
    }
    vx[i] = u;
    vy[i] = v;
  }
}

}  // namespace mfswarm
