#pragma once
// Means over replications with a 95% confidence interval from Student's t distribution:
// mean +- t_{0.975, n-1} s / sqrt(n), s the sample standard deviation of the n defined values.
#include <cstddef>

namespace mfswarm {

// The 0.975 quantile of Student's t with `dof` >= 1 degrees of freedom (exact table to 30, then
// the Cornish–Fisher series in 1/dof, accurate to ~1e-6); NaN for dof < 1.
double student_t975(int dof);

struct MeanCi {
  double mean = 0.0;  // NaN when no value is defined
  double ci95 = 0.0;  // half-width; NaN with fewer than 2 defined values
  int defined = 0;    // values that are not NaN
};

// Over values v[0], v[stride], ..., v[(count - 1) stride], skipping NaN.
MeanCi mean_ci(const double* v, int count, std::ptrdiff_t stride = 1);

}  // namespace mfswarm
