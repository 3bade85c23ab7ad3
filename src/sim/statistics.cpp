#include "mfswarm/sim/statistics.hpp"

#include <cmath>
#include <limits>

namespace mfswarm {

double student_t975(int dof) {
  // t_{0.975, k} for k = 1 .. 30.
  static constexpr double kTable[30] = {
      12.706204736, 4.302652730, 3.182446305, 2.776445105, 2.570581836, 2.446911851,
      2.364624252,  2.306004135, 2.262157163, 2.228138852, 2.200985160, 2.178812830,
      2.160368656,  2.144786688, 2.131449546, 2.119905299, 2.109815578, 2.100922040,
      2.093024054,  2.085963447, 2.079613845, 2.073873068, 2.068657610, 2.063898562,
      2.059538553,  2.055529439, 2.051830516, 2.048407142, 2.045229642, 2.042272456};
  if (dof < 1) return std::numeric_limits<double>::quiet_NaN();
  if (dof <= 30) return kTable[dof - 1];
  // Cornish–Fisher expansion of the t quantile around the normal one z.
  const double z = 1.959963984540054, z2 = z * z, n = dof;
  const double g1 = (z2 + 1.0) * z / 4.0;
  const double g2 = ((5.0 * z2 + 16.0) * z2 + 3.0) * z / 96.0;
  const double g3 = (((3.0 * z2 + 19.0) * z2 + 17.0) * z2 - 15.0) * z / 384.0;
  const double g4 =
      ((((79.0 * z2 + 776.0) * z2 + 1482.0) * z2 - 1920.0) * z2 - 945.0) * z / 92160.0;
  return z + g1 / n + g2 / (n * n) + g3 / (n * n * n) + g4 / (n * n * n * n);
}

MeanCi mean_ci(const double* v, int count, std::ptrdiff_t stride) {
  MeanCi r;
  double sum = 0.0;
  for (int k = 0; k < count; ++k) {
    const double x = v[k * stride];
    if (std::isnan(x)) continue;
    sum += x;
    ++r.defined;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (r.defined == 0) return {nan, nan, 0};
  r.mean = sum / r.defined;
  if (r.defined < 2) {
    r.ci95 = nan;
    return r;
  }
  double ss = 0.0;
  for (int k = 0; k < count; ++k) {
    const double x = v[k * stride];
    if (!std::isnan(x)) ss += (x - r.mean) * (x - r.mean);
  }
  const double sd = std::sqrt(ss / (r.defined - 1));
  r.ci95 = student_t975(r.defined - 1) * sd / std::sqrt(static_cast<double>(r.defined));
  return r;
}

}  // namespace mfswarm
