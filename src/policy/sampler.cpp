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
  vec(table_.velocity, st, table_.dims, s.velocity);
  vec(table_.grad_psi, st, table_.dims, s.grad_psi);
  vec(table_.flock_q, st, table_.dims, s.flock_q);
  s.flock_s = scalar(table_.flock_s, st);
  for (int j = 0; j < st.ns; ++j) s.expected_rate += st.ws[j] * table_.expected_rate[st.space[j]];
  return s;
}

bool PolicySampler::velocity(double t, const double* z, double* v) const {
  bool clamped = false;
  const Stencil st = stencil(table_, t, z, clamped);
  std::array<double, 2> out;
  vec(table_.velocity, st, table_.dims, out);
  for (int d = 0; d < table_.dims; ++d) v[d] = out[d];
  return clamped;
}

void local_control(const PolicyTable& table, const PolicySample& s, double own_rate, double* v) {
  const double m = table.a_m * table.w_e * table.rate_unit / own_rate + s.flock_s;
  for (int d = 0; d < table.dims; ++d) v[d] = (s.flock_q[d] - s.grad_psi[d]) / m;
}

}  // namespace mfswarm
