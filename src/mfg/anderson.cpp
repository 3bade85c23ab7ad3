#include "mfswarm/mfg/anderson.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace mfswarm {

Anderson::Anderson(int n, int window, double mixing)
    : n_(n),
      window_(std::max(window, 0)),
      beta_(mixing),
      x_prev_(n),
      f_prev_(n),
      f_(n),
      dx_(window_),  // columns are allocated when first used
      df_(window_),
      gram_(static_cast<size_t>(window_) * window_),
      rhs_(window_) {}

void Anderson::restart() {
  count_ = 0;
  head_ = 0;
  have_prev_ = false;
}

void Anderson::update(std::vector<double>& x, const std::vector<double>& fx) {
  const int n = n_;
  for (int i = 0; i < n; ++i) f_[i] = fx[i] - x[i];
  if (window_ > 0 && have_prev_) {
    // New difference column at slot head_.
    detail::BigBuffer& cx = dx_[head_];
    detail::BigBuffer& cf = df_[head_];
    if (cx.empty()) {  // columns are allocated when first used (n doubles each)
      cx.resize(n);
      cf.resize(n);
    }
    for (int i = 0; i < n; ++i) {
      cx[i] = x[i] - x_prev_[i];
      cf[i] = f_[i] - f_prev_[i];
    }
    count_ = std::min(count_ + 1, window_);
    // Gram row of the new column; the right-hand sides dF_j^T f follow without a pass over the
    // old columns: f_k = f_(k-1) + df_new, so dF_j^T f_k = dF_j^T f_(k-1) + dF_j^T df_new.
    for (int j = 0; j < count_; ++j) {
      double g = 0.0;
      const detail::BigBuffer& o = df_[j];
      for (int i = 0; i < n; ++i) g += cf[i] * o[i];
      gram_[head_ * window_ + j] = g;
      gram_[j * window_ + head_] = g;
      if (j != head_) rhs_[j] += g;
    }
    double r = 0.0;
    for (int i = 0; i < n; ++i) r += cf[i] * f_[i];
    rhs_[head_] = r;
    head_ = (head_ + 1) % window_;
  }
  if (window_ > 0) {
    std::copy(x.begin(), x.end(), x_prev_.data());
    std::copy(f_.data(), f_.data() + n, f_prev_.data());
    have_prev_ = true;
  }
  const int k = count_;
  Eigen::VectorXd gamma = Eigen::VectorXd::Zero(k);
  if (k > 0) {
    Eigen::MatrixXd g(k, k);
    Eigen::VectorXd rhs(k);
    double trace = 0.0;
    for (int a = 0; a < k; ++a) {
      for (int b = 0; b < k; ++b) g(a, b) = gram_[a * window_ + b];
      trace += g(a, a);
      rhs(a) = rhs_[a];
    }
    g.diagonal().array() += 1e-12 * trace / k + 1e-300;
    gamma = g.ldlt().solve(rhs);
  }
  for (int i = 0; i < n; ++i) x[i] += beta_ * f_[i];
  for (int a = 0; a < k; ++a) {
    const double g = gamma(a);
    const double* cx = dx_[a].data();
    const double* cf = df_[a].data();
    for (int i = 0; i < n; ++i) x[i] -= g * (cx[i] + beta_ * cf[i]);
  }
}

}  // namespace mfswarm
