#include "mfswarm/policy/storage.hpp"

#include <algorithm>
#include <limits>

#include "mfswarm/core/thread_team.hpp"

namespace mfswarm {
namespace {

// Values per stored time level: three vector fields of `dims` components and three scalars.
std::size_t values_per_level(const PolicyTable& t) {
  return static_cast<std::size_t>(t.cells()) * (3 * static_cast<std::size_t>(t.dims) + 3);
}

std::size_t levels_kept(const PolicyTable& t, int stride) {
  return static_cast<std::size_t>((t.time.size - 1) / stride + 1);
}

}  // namespace

bool fits_float(const std::vector<double>& field, int threads) {
  constexpr double kMax = std::numeric_limits<float>::max();
  return parallel_all_of(field.data(), field.size(), threads,
                         [](double v) { return v >= -kMax && v <= kMax; });
}

std::size_t stored_field_bytes(const PolicyTable& t, const PolicyStorage& s) {
  const std::size_t bytes = s.single_precision ? sizeof(float) : sizeof(double);
  return levels_kept(t, s.time_stride) * values_per_level(t) * bytes;
}

PolicyStorage storage_for(const PolicyTable& t) {
  PolicyStorage s;
  if (t.dims != 2 || t.time.size < 2) return s;
  s.single_precision = true;
  const int gaps = t.time.size - 1;
  for (int k = 1; k <= gaps; ++k) {
    if (gaps % k != 0) continue;
    s.time_stride = k;
    if (stored_field_bytes(t, s) <= kPolicyFieldBudget) return s;
  }
  return s;  // stride nt - 1: the first and last levels only
}

PolicyTable subsample_time(const PolicyTable& t, int stride) {
  if (stride <= 1) return t;
  PolicyTable out;
  out.dims = t.dims;
  out.space = t.space;
  out.time = {t.time.origin, t.time.step * stride, (t.time.size - 1) / stride + 1};
  out.expected_rate = t.expected_rate;
  out.a_m = t.a_m;
  out.w_e = t.w_e;
  out.rate_unit = t.rate_unit;
  out.rate_best = t.rate_best;
  out.energy_floor = t.energy_floor;
  out.hover_floor = t.hover_floor;
  out.loiter_rate_best = t.loiter_rate_best;
  out.loiter_floor = t.loiter_floor;
  out.report = t.report;
  out.config_yaml = t.config_yaml;
  const std::size_t nc = static_cast<std::size_t>(t.cells());
  const std::size_t nt = static_cast<std::size_t>(out.time.size);
  auto take = [&](const std::vector<double>& from, std::vector<double>& to, int comps) {
    const std::size_t level = nc * static_cast<std::size_t>(comps);
    to.resize(nt * level);
    for (std::size_t k = 0; k < nt; ++k) {
      const auto src = from.begin() + static_cast<std::ptrdiff_t>(k * stride * level);
      std::copy(src, src + static_cast<std::ptrdiff_t>(level),
                to.begin() + static_cast<std::ptrdiff_t>(k * level));
    }
  };
  take(t.velocity, out.velocity, t.dims);
  take(t.grad_psi, out.grad_psi, t.dims);
  take(t.flock_q, out.flock_q, t.dims);
  take(t.flock_s, out.flock_s, 1);
  take(t.density, out.density, 1);
  take(t.value, out.value, 1);
  out.collision_fraction.resize(nt);
  for (std::size_t k = 0; k < nt; ++k)
    out.collision_fraction[k] = t.collision_fraction[k * static_cast<std::size_t>(stride)];
  return out;
}

PolicyTable as_stored(const PolicyTable& t, const PolicyStorage& s) {
  PolicyTable out = subsample_time(t, s.time_stride);
  if (!s.single_precision) return out;
  for (std::vector<double>* f :
       {&out.velocity, &out.grad_psi, &out.flock_q, &out.flock_s, &out.density, &out.value})
    if (fits_float(*f))
      for (double& v : *f) v = static_cast<double>(static_cast<float>(v));
  return out;
}

}  // namespace mfswarm
